# libFuzzer harnesses (clang): ./tools/test --fuzz builds and runs them.
set(LKSIM_FUZZERS fuzz_scenario fuzz_tir fuzz_parameter_files fuzz_png fuzz_model fuzz_cli fuzz_opendrive)
foreach(f ${LKSIM_FUZZERS})
  add_executable(${f} ${f}.cpp)
  target_compile_options(${f} PRIVATE -fsanitize=fuzzer)
  target_link_options(${f} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${f} PRIVATE lksim_app_common lksim_scene)
endforeach()
target_link_libraries(fuzz_model PRIVATE lksim_render)
