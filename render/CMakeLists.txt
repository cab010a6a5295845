# The one renderer: scene building (pure), the GL 3.3 renderer, the ImGui HUD.
# It links no GL library: executables link exactly one (OSMesa or libGL).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Debian's prebuilt OpenGL3 backend inside libimgui.a loads libGL.so.1 itself,
# which fails under OSMesa; compile the backend here with our GL prototypes.
set(IMGUI_BACKEND_SRC /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${IMGUI_BACKEND_SRC})
  message(FATAL_ERROR "${IMGUI_BACKEND_SRC} missing: install libimgui-dev (tools/setup)")
endif()
add_library(lksim_imgui_gl3 STATIC ${IMGUI_BACKEND_SRC})
target_include_directories(lksim_imgui_gl3 PUBLIC /usr/include/imgui /usr/include/imgui/backends ${CMAKE_SOURCE_DIR})
target_compile_definitions(lksim_imgui_gl3 PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(lksim_imgui_gl3 PRIVATE -include ${CMAKE_SOURCE_DIR}/render/imgui_gl_forced_include.h -w)

add_library(lksim_scene STATIC scene.cpp ground_detail.cpp image.cpp)
target_include_directories(lksim_scene PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(lksim_scene PUBLIC lksim_sim)

add_library(lksim_render STATIC renderer.cpp vehicle_model.cpp plot.cpp hud.cpp ncap_sheet.cpp road_map.cpp imgui_layer.cpp frame.cpp)
# Our backend object comes before -limgui, so the archive's own copy (which
# loads libGL.so.1 itself) is never linked.
target_link_libraries(lksim_render PUBLIC lksim_scene lksim_imgui_gl3 PkgConfig::IMGUI PkgConfig::ASSIMP)
