# Dear ImGui's backend sources (imgui_impl_opengl3.cpp, imgui_impl_glfw.cpp)
# and headers. Distributions ship them in different places (Debian 12's
# libimgui-dev: the sources as examples under /usr/share/doc, the headers
# under /usr/include/imgui/backends); a packager can point
# LKSIM_IMGUI_BACKENDS_SRC / LKSIM_IMGUI_BACKENDS_INCLUDE at their own.
# Needs IMGUI_INCLUDE_DIRS (pkg_check_modules(IMGUI ...)) first.
set(_imgui_roots ${IMGUI_INCLUDE_DIRS})
foreach(dir ${IMGUI_INCLUDE_DIRS})
  get_filename_component(_parent ${dir} DIRECTORY)
  list(APPEND _imgui_roots ${_parent})
endforeach()
find_path(LKSIM_IMGUI_BACKENDS_SRC imgui_impl_opengl3.cpp
  HINTS ${_imgui_roots}
  PATH_SUFFIXES backends imgui/backends
  PATHS /usr/share/doc/libimgui-dev/examples/backends /usr/share/imgui/backends /usr/src/imgui/backends
        /usr/local/share/imgui/backends
  DOC "folder with Dear ImGui's backend sources (imgui_impl_opengl3.cpp, imgui_impl_glfw.cpp)")
find_path(LKSIM_IMGUI_BACKENDS_INCLUDE imgui_impl_opengl3.h
  HINTS ${_imgui_roots} ${LKSIM_IMGUI_BACKENDS_SRC}
  PATH_SUFFIXES backends imgui/backends
  DOC "folder with Dear ImGui's backend headers")
if(NOT LKSIM_IMGUI_BACKENDS_SRC OR NOT LKSIM_IMGUI_BACKENDS_INCLUDE)
  message(FATAL_ERROR "Dear ImGui's backends not found (imgui_impl_opengl3.cpp and .h): install libimgui-dev "
                      "(tools/setup), or set LKSIM_IMGUI_BACKENDS_SRC and LKSIM_IMGUI_BACKENDS_INCLUDE")
endif()
message(STATUS "lksim: ImGui backends from ${LKSIM_IMGUI_BACKENDS_SRC} (headers ${LKSIM_IMGUI_BACKENDS_INCLUDE})")
