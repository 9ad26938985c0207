# libFuzzer targets for the readers of user files (docs/fuzzing.md). The library is built with
# coverage and sanitizers by the top-level RAILVBI_BUILD_FUZZERS block; these link libFuzzer.
foreach(fuzzer crossing_csv_fuzzer config_yaml_fuzzer sweep_fuzzer)
  add_executable(${fuzzer} ${fuzzer}.cc)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-omit-frame-pointer -g)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${fuzzer} PRIVATE railvbi)
endforeach()
