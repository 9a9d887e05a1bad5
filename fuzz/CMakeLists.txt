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
