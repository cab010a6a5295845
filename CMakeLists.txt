cmake_minimum_required(VERSION 3.22)
project(lksim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries also go into shared modules (lksim_gfx.so, the Python module).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Bit-identical output across runs needs no fast-math and no FMA contraction
# differences between translation units: keep IEEE semantics everywhere.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off)

# Hardening builds (docs/reliability.md). LKSIM_SANITIZE: the whole suite
# under AddressSanitizer + UndefinedBehaviorSanitizer. LKSIM_FUZZ (clang): the
# libraries instrumented for libFuzzer, and only the fuzz harnesses built.
# What a packager can leave out: the window, the Python module, the tests,
# and the render module (OSMesa, assimp, ImGui). With all four off the core
# CLI `lksim` builds alone (its render commands then say the module is missing).
option(LKSIM_RENDER "Build lksim_gfx.so (lksim render, figure, ncap sheets, maps)" ON)
option(LKSIM_GUI "Build the window app lksim-gui (GLFW, libGL)" ON)
option(LKSIM_PYTHON "Build the Python module (pybind11)" ON)
option(LKSIM_TESTS "Build the test suite (GoogleTest; needs LKSIM_RENDER)" ON)
if(LKSIM_TESTS AND NOT LKSIM_RENDER)
  message(FATAL_ERROR "LKSIM_TESTS needs LKSIM_RENDER (the suite checks the frames): -DLKSIM_TESTS=OFF too")
endif()
option(LKSIM_SANITIZE "Build with ASan + UBSan" OFF)
option(LKSIM_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
if(LKSIM_SANITIZE OR LKSIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LKSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/EmbedAssets.cmake)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)
# The Python module (docs/python.md); not in the sanitizer and fuzz builds,
# whose runtimes a stock interpreter does not load.
if(LKSIM_PYTHON AND NOT LKSIM_SANITIZE AND NOT LKSIM_FUZZ)
  add_subdirectory(python)
endif()

enable_testing()
if(LKSIM_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(LKSIM_TESTS)
  add_subdirectory(tests)
endif()
