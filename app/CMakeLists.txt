# The headless command-line tool. Its helpers (CSV, atomic files, argument
# parsing) form a small library that the tests link as well.
add_library(lksim_app_common STATIC
  atomic_file.cpp
  cli_args.cpp
  csv_writer.cpp
  summary_json.cpp)
target_include_directories(lksim_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lksim_app_common PUBLIC lksim_sim)

# The headless binary links OSMesa and never libGL (architecture.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(lksim lksim_main.cpp cmd_run.cpp cmd_tyre.cpp cmd_bench.cpp cmd_sweep.cpp
  cmd_render.cpp cmd_imgdiff.cpp osmesa_context.cpp video_writer.cpp)
target_link_libraries(lksim PRIVATE lksim_app_common lksim_render PkgConfig::OSMESA Threads::Threads)
