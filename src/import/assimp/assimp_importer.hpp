// Internal: the Assimp importer with the knobs its tests turn. Not installed; the public entry
// point is sinew::import_with_assimp in sinew/import/asset.hpp.
#pragma once

#include <filesystem>
#include <string>

#include "sinew/import/asset.hpp"

struct aiScene;
struct aiString;

namespace sinew::assimp_detail {

struct Settings {
  // AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS. false (the default): Assimp bakes FBX pivots, offsets and
  // pre/post rotations into one node and one channel. true: Assimp makes `Name_$AssimpFbx$_*` helper
  // nodes, which the importer folds back into the real node (tests compare the two).
  bool preserve_fbx_pivots = false;
};

Result<Asset> import_with_assimp(const std::filesystem::path& file, const ImportOptions& options,
                                 const Settings& settings);

// The conversion alone, of a scene Assimp (or a test) made; `file` names it in messages and is
// where texture files are looked for. Checks the scene's arrays and ImportLimits first.
Result<Asset> convert_scene(const aiScene& scene, const std::filesystem::path& file, const ImportOptions& options);

// "'name'" for messages.
std::string quoted(const aiString& s);

// The scene's materials and their images (embedded, or files found next to the model; a missing
// or broken one is a warning), appended to `asset` (assimp_materials.cpp).
void import_materials(const aiScene& scene, const std::filesystem::path& file, Asset& asset);

}  // namespace sinew::assimp_detail
