# sinew::runtime: the embeddable core. C++20 standard library and GLM only: no GL, no importers,
# no files (tests/runtime/runtime_isolation_test.cmake checks the link line).
add_library(sinew_runtime STATIC
  transform.cpp
  skeleton.cpp
  clip.cpp
  sampler.cpp
  sample_track.cpp
  pose_ops.cpp
  bone_mask.cpp
  layered_blend.cpp
  additive.cpp
  additive_clip.cpp
  two_bone_ik.cpp
  retarget.cpp
  aim.cpp
  foot_placement.cpp
  inertialization.cpp
  mirror.cpp
  skin.cpp
  skin_dqs.cpp
  matrix_kernels.cpp
  mesh.cpp
  mesh_pose.cpp
  clip_error.cpp
  compressed/compressed_clip_reading.cpp
  compressed/compressed_clip_sampler.cpp
  motion_database.cpp
  motion_search.cpp
  trajectory_prediction.cpp
  motion_matcher.cpp)
add_library(sinew::runtime ALIAS sinew_runtime)
target_include_directories(sinew_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(sinew_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_runtime PUBLIC glm::glm)
target_compile_definitions(sinew_runtime PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
sinew_set_warnings(sinew_runtime)
sinew_install_module(sinew_runtime runtime)

# The runtime links GLM and nothing else; keep it that way.
get_target_property(sinew_runtime_links sinew_runtime LINK_LIBRARIES)
if(NOT sinew_runtime_links STREQUAL "glm::glm")
  message(FATAL_ERROR "sinew::runtime may depend on GLM only; it links: ${sinew_runtime_links}")
endif()

# The per-frame kernels are written for the optimiser (callgrind figures in bench/README.md):
# -O3, and on x86-64 the v3 level (AVX2, FMA: every x86-64 CPU since 2015) unless
# SINEW_X86_64_LEVEL says otherwise ("v1" for any x86-64, "v2", "v4", or "" for the compiler's
# default).
target_compile_options(sinew_runtime PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
# The motion search's scalar and vector costs must round alike (docs/motion-matching.md, "Search"):
# no fused multiply-add in either.
set_source_files_properties(motion_search.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The dual-quaternion skinning takes square roots of sums of squares only: no errno path.
set_source_files_properties(skin_dqs.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# The controller's query and the trajectory's closed form likewise, as documented term by term.
set_source_files_properties(motion_matcher.cpp trajectory_prediction.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(SINEW_X86_64_LEVEL "v3" CACHE STRING "x86-64 micro-architecture level of the runtime (v1..v4, empty = compiler default)")
  if(SINEW_X86_64_LEVEL STREQUAL "v1")
    target_compile_options(sinew_runtime PRIVATE -march=x86-64)
  elseif(SINEW_X86_64_LEVEL)
    target_compile_options(sinew_runtime PRIVATE -march=x86-64-${SINEW_X86_64_LEVEL})
  endif()
  # Below v3, the matrix kernels also come compiled for v3 and run on CPUs that have it
  # (matrix_kernels.inl says what keeps the two copies apart; kernel_isa.hpp switches them).
  if(SINEW_X86_64_LEVEL STREQUAL "v1" OR SINEW_X86_64_LEVEL STREQUAL "v2")
    target_sources(sinew_runtime PRIVATE matrix_kernels_v3.cpp)
    set_source_files_properties(matrix_kernels_v3.cpp PROPERTIES COMPILE_OPTIONS -march=x86-64-v3)
    target_compile_definitions(sinew_runtime PRIVATE SINEW_HAVE_V3_KERNELS)
  endif()
endif()
