# The runtime tests link sinew::runtime alone: they prove the core builds and runs with no GL,
# Assimp, tinygltf or file I/O (see also runtime_isolation.cmake).
sinew_add_test(runtime_test
  SOURCES skeleton_test.cpp clip_test.cpp clip_error_test.cpp sampler_test.cpp pose_ops_test.cpp skinning_test.cpp skinning_dqs_test.cpp kernel_isa_test.cpp
          bone_mask_test.cpp layered_blend_test.cpp additive_test.cpp two_bone_ik_test.cpp aim_test.cpp
          foot_placement_test.cpp inertialization_test.cpp additive_clip_test.cpp trajectory_prediction_test.cpp mirror_test.cpp
  LIBS sinew::runtime)
# Replaces global operator new to count allocations: its own binary.
sinew_add_test(runtime_alloc_test SOURCES pose_ops_alloc_test.cpp LIBS sinew::runtime)
add_test(NAME runtime_isolation
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/runtime_isolation.cmake)
# A runtime built below x86-64-v3 carries a second copy of the matrix kernels compiled for v3; its
# object must define nothing the baseline objects could share (matrix_kernels.inl says why).
if(SINEW_X86_64_LEVEL STREQUAL "v1" OR SINEW_X86_64_LEVEL STREQUAL "v2")
  add_test(NAME runtime_kernel_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:sinew_runtime>,|>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/kernel_symbols.cmake)
  # Every runtime test once more with the build's own kernels (the default is the v3 copy where
  # the CPU has it).
  add_test(NAME runtime_test_build_kernels COMMAND runtime_test)
  set_tests_properties(runtime_test_build_kernels PROPERTIES ENVIRONMENT SINEW_KERNEL_ISA=build)
endif()
# Compressed clips: the format, quantisation and sampler on hand cases (the runtime's reader and
# sampler, the offline encoder), and every asset clip compressed and measured (needs the importers).
sinew_add_test(compressed_clip_test SOURCES compressed_clip_test.cpp compressed_clip_from_bytes_test.cpp LIBS sinew::runtime sinew::offline)
sinew_add_test(compressed_clip_assets_test SOURCES compressed_clip_assets_test.cpp LIBS sinew::runtime sinew::offline sinew::import)
# Motion matching: the database's checks and layout, the box search against brute force, no
# allocation per query (its own binary: it counts operator new).
sinew_add_test(motion_search_test SOURCES motion_search_test.cpp LIBS sinew::runtime)
