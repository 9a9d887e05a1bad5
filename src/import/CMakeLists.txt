# sinew::import: files in, Asset out. glTF through tinygltf, other formats through Assimp, images
# through stb_image.
find_package(TinyGLTF REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(sinew_import STATIC
  asset.cpp
  pose_joints.cpp
  gltf/gltf_accessor.cpp
  gltf/gltf_document.cpp
  gltf/gltf_importer.cpp
  gltf/gltf_mesh_import.cpp
  gltf/gltf_writer.cpp
  assimp/assimp_importer.cpp
  assimp/assimp_materials.cpp
  assimp/assimp_clips.cpp
  assimp/assimp_meshes.cpp
  assimp/assimp_precheck.cpp
  assimp/assimp_precheck_collada.cpp
  assimp/assimp_precheck_fbx.cpp
  assimp/assimp_precheck_fbx_models.cpp
  assimp/assimp_sandbox.cpp
  assimp/assimp_scene_check.cpp
  image_decode.cpp
  clip_remap.cpp
  native/native_container.cpp
  native/native_reader.cpp
  native/native_writer.cpp
  native/native_compressed.cpp
  native/motion_database_file.cpp
  motion_schema_file.cpp)
add_library(sinew::import ALIAS sinew_import)
target_include_directories(sinew_import PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Shared by the format folders (gltf/, assimp/, native/): image_decode.hpp.
target_include_directories(sinew_import PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_import PUBLIC sinew::runtime PRIVATE $<BUILD_INTERFACE:sinew_json_guard> $<BUILD_INTERFACE:sinew_text> $<BUILD_INTERFACE:sinew_files> TinyGLTF::TinyGLTF assimp::assimp PkgConfig::STB)
sinew_set_warnings(sinew_import)
sinew_install_module(sinew_import import)
