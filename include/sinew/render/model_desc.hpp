// ModelDesc: the runtime data a character is drawn from, borrowed (the importer's Asset or data
// built in code). The renderer copies what it needs when it uploads.
#pragma once

#include <span>

#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::render {

struct ModelDesc {
  const Skeleton* skeleton = nullptr;  // joints that skins and rigid meshes refer to
  std::span<const Skin> skins;
  std::span<const Mesh> meshes;          // positions in bind (model) space
  std::span<const Material> materials;  // Submesh::material indexes these
  std::span<const Image> images;        // Material::base_color_texture indexes these
};

// False for a skeleton without any mesh vertices (a BVH file, a skeleton-only FBX): drawn as its
// skeleton only.
bool has_vertices(const ModelDesc& model);

}  // namespace sinew::render
