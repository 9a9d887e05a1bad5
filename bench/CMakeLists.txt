# Benchmarks: Google Benchmark, medians over repetitions; never run by ctest, never gate CI on time.
find_package(benchmark REQUIRED)
add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE sinew::runtime sinew::import benchmark::benchmark)
target_include_directories(runtime_bench PRIVATE ${PROJECT_SOURCE_DIR}/apps/sinew)
target_compile_definitions(runtime_bench PRIVATE SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
sinew_set_warnings(runtime_bench)
# Raw against compressed clips (docs/clip-formats.md, "Compressed clips").
add_executable(compression_bench compression_bench.cpp)
target_link_libraries(compression_bench PRIVATE sinew::runtime sinew::offline sinew::import benchmark::benchmark)
target_compile_definitions(compression_bench PRIVATE SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
sinew_set_warnings(compression_bench)
