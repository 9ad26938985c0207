find_package(benchmark REQUIRED)

add_executable(railvbi_bench pipeline_bench.cc experiment_bench.cc filter_bench.cc)
target_link_libraries(railvbi_bench PRIVATE railvbi benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(railvbi_bench PRIVATE RAILVBI_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RAILVBI_BINARY="$<TARGET_FILE:railvbi_app>")
add_dependencies(railvbi_bench railvbi_app)
