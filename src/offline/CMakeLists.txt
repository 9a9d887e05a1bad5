# sinew::offline: what a build tool or an exporter runs on runtime data, never a game at run time:
# key reduction, the clip compressor's encoder (resampling, ranges, bit rates, the error
# descent, the blob writer) and motion-matching database builds. It allocates freely and needs nothing but the runtime (and GLM); the
# runtime links nothing of it. The encoder shares the compressed format's one definition of the
# byte layout with the runtime's reader (src/runtime/compressed/compressed_clip_layout.hpp), so
# that what it measures is what the sampler produces: those two private folders are on its
# include path.
add_library(sinew_offline STATIC
  key_reduction.cpp
  compressed_clip_compressor.cpp
  compressed_clip_ranges.cpp
  compressed_clip_bit_rates.cpp
  compressed_clip_descent.cpp
  compressed_clip_writer.cpp
  motion_database_build.cpp

  humanoid_map.cpp
  retarget_profile.cpp
  retarget_reference.cpp
  retarget_clip.cpp)
add_library(sinew::offline ALIAS sinew_offline)
target_include_directories(sinew_offline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(sinew_offline PRIVATE ${PROJECT_SOURCE_DIR}/src/runtime/compressed ${PROJECT_SOURCE_DIR}/src/runtime)
find_package(nlohmann_json REQUIRED)
target_link_libraries(sinew_offline PUBLIC sinew::runtime nlohmann_json::nlohmann_json)
sinew_set_warnings(sinew_offline)
sinew_install_module(sinew_offline offline)

# Compiled as the runtime is (-O3, the runtime's x86-64 level): the encoder measures each
# candidate with the compressed format's inline decoding (compressed_clip_layout.hpp), and with
# other flags (no FMA contraction) its measurement rounds differently from the sampler's, so the
# bits it chose for a clip no longer hold at the runtime's own sampling (the Fox's Run sampled
# every 1/240 s reached 1.0503x the tolerance with offline at -O2; within 1.05x at these flags,
# as before the encoder left the runtime).
target_compile_options(sinew_offline PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(SINEW_X86_64_LEVEL STREQUAL "v1")
    target_compile_options(sinew_offline PRIVATE -march=x86-64)
  elseif(SINEW_X86_64_LEVEL)
    target_compile_options(sinew_offline PRIVATE -march=x86-64-${SINEW_X86_64_LEVEL})
  endif()
endif()
# Motion-matching features are documented product by product (docs/motion-matching.md): no fused
# multiply-add, so that an independent implementation computes the same floats.
set_source_files_properties(motion_database_build.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
