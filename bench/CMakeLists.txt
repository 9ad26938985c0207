find_package(benchmark REQUIRED)

add_executable(railvbi_bench bench_main.cc pipeline_bench.cc experiment_bench.cc filter_bench.cc
                             ${CMAKE_SOURCE_DIR}/apps/huge_pages.cc)
target_include_directories(railvbi_bench PRIVATE ${CMAKE_SOURCE_DIR}/apps)
target_link_libraries(railvbi_bench PRIVATE railvbi benchmark::benchmark)
target_compile_definitions(railvbi_bench PRIVATE RAILVBI_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RAILVBI_BINARY="$<TARGET_FILE:railvbi_app>")
add_dependencies(railvbi_bench railvbi_app)
