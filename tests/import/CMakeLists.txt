sinew_add_test(gltf_import_test SOURCES gltf_import_test.cpp LIBS sinew::import)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/assimp_import_test.cpp)
  sinew_add_test(assimp_import_test SOURCES assimp_import_test.cpp LIBS sinew::import)
endif()
sinew_add_test(gltf_hostile_test SOURCES gltf_hostile_test.cpp LIBS sinew::import)
sinew_add_test(utf8_test SOURCES utf8_test.cpp LIBS sinew_text)
# Hostile files on the Assimp path and the child-process sandbox (calls Assimp directly too).
find_package(assimp REQUIRED)
sinew_add_test(assimp_hostile_test SOURCES assimp_hostile_test.cpp LIBS sinew::import assimp::assimp)
