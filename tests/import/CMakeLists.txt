sinew_add_test(gltf_import_test SOURCES gltf_import_test.cpp LIBS sinew::import)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/assimp_import_test.cpp)
  sinew_add_test(assimp_import_test SOURCES assimp_import_test.cpp LIBS sinew::import)
endif()
