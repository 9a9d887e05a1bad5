sinew_add_test(gltf_import_test SOURCES gltf_import_test.cpp LIBS sinew::import)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/assimp_import_errors_test.cpp)
  sinew_add_test(assimp_import_test
    SOURCES assimp_import_errors_test.cpp assimp_import_fbx_test.cpp assimp_import_crosscheck_test.cpp assimp_morph_test.cpp
    LIBS sinew::import)
endif()
sinew_add_test(gltf_hostile_test SOURCES gltf_hostile_test.cpp LIBS sinew::import)
sinew_add_test(utf8_test SOURCES utf8_test.cpp LIBS sinew_text)
# Hostile files on the Assimp path and the child-process sandbox (calls Assimp directly too).
find_package(assimp REQUIRED)
sinew_add_test(assimp_hostile_test SOURCES assimp_hostile_test.cpp LIBS sinew::import assimp::assimp)
sinew_add_test(assimp_sandbox_test SOURCES assimp_sandbox_test.cpp LIBS sinew::import assimp::assimp)
sinew_add_test(gltf_morph_test SOURCES gltf_morph_test.cpp LIBS sinew::import sinew_test_run)
add_dependencies(gltf_morph_test sinew)
sinew_add_test(clips_from_test SOURCES clips_from_test.cpp LIBS sinew::import)
# The native .sinew format: every asset round trip, damaged files.
sinew_add_test(native_roundtrip_test SOURCES native_roundtrip_test.cpp LIBS sinew::import sinew::runtime)
sinew_add_test(native_corruption_test SOURCES native_corruption_test.cpp LIBS sinew::import)
# The glTF writer: assets written as .glb read back the same; the file checked with tinygltf.
find_package(TinyGLTF REQUIRED)
sinew_add_test(gltf_writer_test SOURCES gltf_writer_test.cpp LIBS sinew::import TinyGLTF::TinyGLTF)
