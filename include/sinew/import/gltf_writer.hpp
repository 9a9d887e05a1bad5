// An Asset written as binary glTF 2.0 (.glb) through tinygltf's writer: the skeleton as nodes, the
// skins, the meshes (one primitive per submesh, morph targets), materials with their images (PNG)
// and every clip as an animation, so that the result opens in Blender or three.js and reads back
// through import_gltf with the same joints, skins, meshes and poses. The layout and what cannot be
// written exactly: docs/retargeting.md, "glTF output".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew {

struct GltfWriteResult {
  std::size_t bytes = 0;
  // Things the file says differently from the Asset, each naming the item (a clip whose duration
  // runs past its last key, joints kept through the extra skin).
  std::vector<std::string> notes;
};

// Writes `asset` to `file` (.glb). Errors name the file.
Result<GltfWriteResult> write_glb(const std::filesystem::path& file, const Asset& asset);

}  // namespace sinew
