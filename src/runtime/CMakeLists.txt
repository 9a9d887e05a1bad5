# sinew::runtime: the embeddable core. C++20 standard library and GLM only: no GL, no importers,
# no files (tests/runtime/runtime_isolation_test.cmake checks the link line).
add_library(sinew_runtime STATIC
  transform.cpp
  skeleton.cpp
  clip.cpp
  sampler.cpp
  pose_ops.cpp
  skin.cpp
  mesh.cpp)
add_library(sinew::runtime ALIAS sinew_runtime)
target_include_directories(sinew_runtime PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(sinew_runtime PUBLIC glm::glm)
target_compile_definitions(sinew_runtime PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
sinew_set_warnings(sinew_runtime)

# The runtime links GLM and nothing else; keep it that way.
get_target_property(sinew_runtime_links sinew_runtime LINK_LIBRARIES)
if(NOT sinew_runtime_links STREQUAL "glm::glm")
  message(FATAL_ERROR "sinew::runtime may depend on GLM only; it links: ${sinew_runtime_links}")
endif()

# The per-frame kernels are written for the optimiser: -O3 lets GCC vectorise the 4-wide column
# arithmetic of local_to_model and the palette (callgrind figures in bench/README.md).
target_compile_options(sinew_runtime PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
