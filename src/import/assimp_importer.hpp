// Internal: the Assimp importer with the knobs its tests turn. Not installed; the public entry
// point is sinew::import_with_assimp in sinew/import/asset.hpp.
#pragma once

#include <filesystem>

#include "sinew/import/asset.hpp"

struct aiScene;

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

}  // namespace sinew::assimp_detail
