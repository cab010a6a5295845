# The Python package: lksim/ (pure Python) and its extension lksim._core
# (pybind11), assembled in build/python/ so that PYTHONPATH=build/python
# finds it. The render module sits beside the extension (a symlink here, a
# copy when installed), where gfx_loader.cpp looks for it.
# tools/setup picks the interpreter (-DPython3_EXECUTABLE); without it,
# Debian's, the one python3-dev matches.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)
message(STATUS "lksim: the Python module is built for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(LKSIM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
set(pkg ${CMAKE_BINARY_DIR}/python/lksim)
# Which interpreter this is for, so that another one gets a clear message.
file(WRITE ${pkg}/_build.py "# Written by python/CMakeLists.txt.\npython = '${Python3_EXECUTABLE}'\nversion = '${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}'\n")
pybind11_add_module(lksim_python MODULE src/module.cpp)
target_link_libraries(lksim_python PRIVATE lksim_app_common)
target_compile_definitions(lksim_python PRIVATE LKSIM_VERSION="${PROJECT_VERSION}" LKSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(lksim_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${pkg})
if(TARGET lksim_gfx)
  add_dependencies(lksim_python lksim_gfx)
endif()
file(GLOB py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lksim/*.py)
add_custom_command(TARGET lksim_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${py_sources} ${pkg}/
  DEPENDS ${py_sources})
if(TARGET lksim_gfx)  # in the build tree the render module sits beside the extension (a symlink)
  add_custom_command(TARGET lksim_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:lksim_gfx> ${pkg}/lksim_gfx.so)
endif()
# Rebuild the package folder when a .py file changes.
add_custom_target(lksim_python_sources ALL DEPENDS ${py_sources}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${py_sources} ${pkg}/)

# The package goes where this interpreter looks for packages (its
# sysconfig platlib: Debian's python3 gives /usr/local/lib/python3.X/dist-packages,
# a venv or pyenv its own site-packages); a packager sets LKSIM_PYTHON_INSTALL_DIR.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_paths()['platlib'])"
                OUTPUT_VARIABLE _platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _platlib_rc)
if(NOT _platlib_rc EQUAL 0 OR _platlib STREQUAL "")
  set(_platlib ${Python3_SITEARCH})
endif()
set(LKSIM_PYTHON_INSTALL_DIR ${_platlib} CACHE PATH "where cmake --install puts the lksim package")
# The render module is installed once, in lib/lksim (app/CMakeLists.txt); the
# extension finds it there by its configured path.
install(TARGETS lksim_python LIBRARY DESTINATION ${LKSIM_PYTHON_INSTALL_DIR}/lksim)
install(FILES ${py_sources} ${pkg}/_build.py DESTINATION ${LKSIM_PYTHON_INSTALL_DIR}/lksim)
