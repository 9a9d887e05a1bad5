// Internal: checks of the scene Assimp returns, before the conversion indexes into it.
#pragma once

#include <optional>
#include <string>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

struct aiScene;

namespace sinew::assimp_detail {

// Every array Assimp hands over is present where its count says so, and no key list is longer
// than limits.max_keys. After this, the conversion only checks indices (vertex ids, face
// indices, mesh and material numbers) against the counts.
std::optional<Error> check_scene(const aiScene& scene, const std::string& path, const ImportLimits& limits);

}  // namespace sinew::assimp_detail
