# Benchmarks: Google Benchmark, medians over repetitions; never run by ctest, never gate CI on time.
find_package(benchmark REQUIRED)
add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE sinew::runtime sinew::import benchmark::benchmark)
target_include_directories(runtime_bench PRIVATE ${PROJECT_SOURCE_DIR}/apps/sinew)
target_compile_definitions(runtime_bench PRIVATE SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
sinew_set_warnings(runtime_bench)
# CPU linear blend against dual-quaternion skinning (bench/README.md, "Dual-quaternion skinning").
add_executable(skinning_bench skinning_bench.cpp)
target_link_libraries(skinning_bench PRIVATE sinew::runtime benchmark::benchmark)
sinew_set_warnings(skinning_bench)
# Raw against compressed clips (docs/clip-formats.md, "Compressed clips").
add_executable(compression_bench compression_bench.cpp)
target_link_libraries(compression_bench PRIVATE sinew::runtime sinew::offline sinew::import benchmark::benchmark)
target_compile_definitions(compression_bench PRIVATE SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
sinew_set_warnings(compression_bench)
# Motion-matching search, boxes beside brute force (bench/README.md, "Motion matching").
add_executable(motion_search_bench motion_search_bench.cpp)
target_link_libraries(motion_search_bench PRIVATE sinew::runtime sinew::import)
sinew_set_warnings(motion_search_bench)
# A crowd of motion-matching controllers against the same crowd on blend spaces, per frame on 1 and
# 2 threads (sinew::parallel; the blend spaces need the graph module).
add_executable(motion_crowd_bench motion_crowd_bench.cpp)
target_link_libraries(motion_crowd_bench PRIVATE sinew::runtime sinew::import sinew::parallel)
if(TARGET sinew::graph)
  target_link_libraries(motion_crowd_bench PRIVATE sinew::graph)
  target_compile_definitions(motion_crowd_bench PRIVATE SINEW_HAVE_GRAPH)
endif()
sinew_set_warnings(motion_crowd_bench)
# A retargeted pose against sampling the source (docs/retargeting.md, "Speed").
add_executable(retarget_bench retarget_bench.cpp)
target_link_libraries(retarget_bench PRIVATE sinew::runtime sinew::offline sinew::import benchmark::benchmark)
target_compile_definitions(retarget_bench PRIVATE SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
sinew_set_warnings(retarget_bench)
# Foot locks (two legs, contacts) against the locomotion machine alone (docs/graph-format.md,
# "Foot locks"); counts allocations per frame.
if(TARGET sinew::graph)
  add_executable(foot_locks_bench foot_locks_bench.cpp)
  target_link_libraries(foot_locks_bench PRIVATE sinew::graph sinew::import benchmark::benchmark)
  target_compile_definitions(foot_locks_bench PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(foot_locks_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  sinew_set_warnings(foot_locks_bench)
endif()
