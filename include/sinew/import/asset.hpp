// Asset: everything imported from one file, in Sinew's conventions (seconds, parents-first
// joints, unit quaternions), whichever importer produced it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew {

// What an untrusted file may declare. Each is checked before anything is allocated for it, and
// exceeding one is an error naming the file, the item and the limit (docs/import-limits.md).
struct ImportLimits {
  std::uint64_t max_file_bytes = std::uint64_t{1} << 31;  // the model file and each buffer / image file it names
  std::size_t max_json_depth = 128;                       // glTF JSON nesting (arrays and objects)
  std::size_t max_hierarchy_depth = 1024;                 // node nesting: glTF nodes, BVH joints, COLLADA / FBX nodes
  std::size_t max_nodes = 1'000'000;                      // nodes in one file
  std::size_t max_joints = kMaxJoints;                    // joints of the skeleton made from it
  std::size_t max_keys = 10'000'000;                      // keys of one animation track
  std::size_t max_elements_without_data = 1 << 24;        // glTF accessor without a bufferView (zeros / sparse)
  std::uint64_t max_decoded_bytes = std::uint64_t{1} << 31;  // all glTF accessor data decoded by one import
  std::uint64_t max_image_pixels = std::uint64_t{1} << 26;  // width x height of one decoded image (8192 x 8192)
};

struct ImportOptions {
  // glTF: make every node of the file a skeleton joint (for files that animate plain nodes).
  // Otherwise the skeleton holds the skins' joints, their ancestors, and the ancestors of meshes.
  bool all_nodes = false;
  ImportLimits limits;
  // Assimp formats (FBX, COLLADA, BVH, OBJ): parse the file first in a child process with the
  // limits below, so that a crash, an abort or runaway memory inside Assimp becomes an error
  // naming the file instead of ending this process. Off only for callers that sandbox themselves.
  bool assimp_in_child_process = true;
  double assimp_time_limit_seconds = 120.0;
  std::uint64_t assimp_memory_limit_bytes = std::uint64_t{8} << 30;
};

struct Asset {
  std::filesystem::path source;  // the file it came from
  Skeleton skeleton;
  // Per skeleton joint: the glTF node it stands for, or -1 (non-glTF formats).
  std::vector<int> joint_node;
  // Per skeleton joint: true when some skin lists it (false for non-joint ancestors kept so that
  // their transforms count).
  std::vector<bool> is_skin_joint;
  std::vector<Skin> skins;
  std::vector<Clip> clips;  // names as in the file; empty when unnamed (shown as "#N")
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<std::string> warnings;  // things skipped or repaired, each naming the item

  // The clip the `--clip` contract names: the first clip whose name equals `name`, else "#N" for
  // clip index N. Empty when none matches.
  std::optional<std::size_t> find_clip(std::string_view name) const;
  // The clip's name, or "#N" when it has none.
  std::string clip_label(std::size_t clip) const;
};

// Imports by extension: .sinew natively (import_native, sinew/import/native.hpp), .gltf/.glb
// through tinygltf, everything else through Assimp. Errors name
// the file and what is wrong with it.
Result<Asset> import_asset(const std::filesystem::path& file, const ImportOptions& options = {});
Result<Asset> import_gltf(const std::filesystem::path& file, const ImportOptions& options = {});
Result<Asset> import_with_assimp(const std::filesystem::path& file, const ImportOptions& options = {});

}  // namespace sinew
