# libFuzzer targets (the fuzz preset: clang, ASan + UBSan, -fsanitize=fuzzer-no-link on all code).
# Each links -fsanitize=fuzzer (libFuzzer's main). Seed corpora: fuzz/fuzz_corpus.py; runs:
# `./run fuzz [SECONDS]` (fuzz/fuzz.sh).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SINEW_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

add_library(sinew_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(sinew_fuzz_support PUBLIC sinew::runtime sinew::import)
target_include_directories(sinew_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
sinew_set_warnings(sinew_fuzz_support)

function(sinew_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sinew_fuzz_support)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE
    SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  sinew_set_warnings(${name})
endfunction()

foreach(format gltf glb fbx collada bvh obj)
  sinew_add_fuzzer(fuzz_${format} fuzz_${format}.cpp)
endforeach()
# The native .sinew reader (bytes decoded in memory, no file).
sinew_add_fuzzer(fuzz_native fuzz_native.cpp)

if(TARGET sinew::graph)
  add_library(sinew_fuzz_graph_rig STATIC graph_rig.cpp)
  target_link_libraries(sinew_fuzz_graph_rig PUBLIC sinew_fuzz_support sinew::graph)
  target_compile_definitions(sinew_fuzz_graph_rig PRIVATE SINEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  sinew_set_warnings(sinew_fuzz_graph_rig)
  foreach(target graph script expression)
    sinew_add_fuzzer(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE sinew_fuzz_graph_rig)
  endforeach()
endif()

# Issue 25's surfaces: images in bufferViews, the .sinew reader's numbers, graph numbers at their
# extremes, and the command line's number formats (cli_util.cpp compiled in: the parsers the
# `sinew` program uses).
sinew_add_fuzzer(fuzz_gltf_images fuzz_gltf_images.cpp)
sinew_add_fuzzer(fuzz_native_numbers fuzz_native_numbers.cpp)
find_package(CLI11 REQUIRED)
# cli_util.cpp's --clips-from ... --retarget path calls retarget_clips.cpp (sinew_clip_loading).
sinew_add_fuzzer(fuzz_cli_options fuzz_cli_options.cpp ${PROJECT_SOURCE_DIR}/apps/sinew/cli_util.cpp)
target_include_directories(fuzz_cli_options PRIVATE ${PROJECT_SOURCE_DIR}/apps/sinew ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_cli_options PRIVATE CLI11::CLI11 sinew_text sinew_clip_loading)
if(TARGET sinew::graph)
  sinew_add_fuzzer(fuzz_graph_numbers fuzz_graph_numbers.cpp)
  target_link_libraries(fuzz_graph_numbers PRIVATE sinew_fuzz_graph_rig)
endif()
