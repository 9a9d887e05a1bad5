# sinew::import: files in, Asset out. glTF through tinygltf, other formats through Assimp, images
# through stb_image.
find_package(TinyGLTF REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(sinew_import STATIC
  asset.cpp
  pose_joints.cpp
  gltf_accessor.cpp
  gltf_document.cpp
  gltf_importer.cpp
  gltf_mesh_import.cpp
  assimp_importer.cpp
  assimp_materials.cpp
  assimp_clips.cpp
  assimp_meshes.cpp
  assimp_precheck.cpp
  assimp_precheck_collada.cpp
  assimp_precheck_fbx.cpp
  assimp_precheck_fbx_models.cpp
  assimp_sandbox.cpp
  assimp_scene_check.cpp
  image_decode.cpp
  clip_remap.cpp
  native_container.cpp
  native_reader.cpp
  native_writer.cpp
  native_compressed.cpp)
add_library(sinew::import ALIAS sinew_import)
target_include_directories(sinew_import PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_import PUBLIC sinew::runtime PRIVATE $<BUILD_INTERFACE:sinew_json_guard> $<BUILD_INTERFACE:sinew_text> $<BUILD_INTERFACE:sinew_files> TinyGLTF::TinyGLTF assimp::assimp PkgConfig::STB)
sinew_set_warnings(sinew_import)
sinew_install_module(sinew_import import)
