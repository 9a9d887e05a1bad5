# sinew::import: files in, Asset out. glTF through tinygltf, other formats through Assimp, images
# through stb_image.
find_package(TinyGLTF REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(sinew_import STATIC
  asset.cpp
  gltf_accessor.cpp
  gltf_importer.cpp
  assimp_importer.cpp
  assimp_precheck.cpp
  assimp_precheck_collada.cpp
  assimp_precheck_fbx.cpp
  assimp_precheck_fbx_models.cpp
  assimp_sandbox.cpp
  assimp_scene_check.cpp
  image_decode.cpp)
add_library(sinew::import ALIAS sinew_import)
target_include_directories(sinew_import PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(sinew_import PUBLIC sinew::runtime PRIVATE sinew_json_guard TinyGLTF::TinyGLTF assimp::assimp PkgConfig::STB)
sinew_set_warnings(sinew_import)
