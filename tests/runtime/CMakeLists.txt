# The runtime tests link sinew::runtime alone: they prove the core builds and runs with no GL,
# Assimp, tinygltf or file I/O (see also runtime_isolation.cmake).
sinew_add_test(runtime_test
  SOURCES skeleton_test.cpp clip_test.cpp sampler_test.cpp pose_ops_test.cpp skinning_test.cpp
  LIBS sinew::runtime)
add_test(NAME runtime_isolation
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/runtime_isolation.cmake)
