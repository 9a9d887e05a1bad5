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
#include "sinew/runtime/motion_database.hpp"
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
  // The child's limits grow with the file (docs/import-limits.md, "The child process"):
  //   memory = min(assimp_memory_limit_bytes, max(assimp_memory_floor_bytes, assimp_memory_per_file_byte * size))
  //   time   = min(assimp_time_limit_seconds, max(assimp_time_floor_seconds, assimp_time_seconds_per_mib * size / 2^20))
  // so a hostile 2 MB file costs at most 512 MiB and 10 s, and a real 2 MB one well under both.
  double assimp_time_limit_seconds = 120.0;
  std::uint64_t assimp_memory_limit_bytes = std::uint64_t{8} << 30;
  std::uint64_t assimp_memory_floor_bytes = std::uint64_t{512} << 20;
  std::uint64_t assimp_memory_per_file_byte = 128;
  double assimp_time_floor_seconds = 10.0;
  double assimp_time_seconds_per_mib = 2.0;
};

// The Assimp child's limits for a file of `file_bytes` bytes under `options` (the formulas above).
struct AssimpChildLimits {
  double time_limit_seconds = 0.0;
  std::uint64_t memory_limit_bytes = 0;
};
AssimpChildLimits assimp_child_limits(const ImportOptions& options, std::uint64_t file_bytes);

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
  // Motion-matching databases a graph's "motion_matchers" entries name, loaded or built for this
  // asset by the application that imports a graph's asset (apps/sinew/graph_asset.hpp); empty
  // otherwise. Passed to graph::Binding::bind.
  std::vector<NamedMotionDatabase> motion_databases;

  // The clip the `--clip` contract names: the first clip whose name equals `name`, else "#N" for
  // clip index N. Empty when none matches.
  std::optional<std::size_t> find_clip(std::string_view name) const;
  // The clip's name, or "#N" when it has none.
  std::string clip_label(std::size_t clip) const;
};

// Imports by extension: .sinew natively (import_native, sinew/import/native.hpp), .gltf/.glb
// through tinygltf, everything else through Assimp. Errors name the file and what is wrong with
// it (a folder is "FILE: is a folder, not a model file ...").
Result<Asset> import_asset(const std::filesystem::path& file, const ImportOptions& options = {});
Result<Asset> import_gltf(const std::filesystem::path& file, const ImportOptions& options = {});
Result<Asset> import_with_assimp(const std::filesystem::path& file, const ImportOptions& options = {});

// Clips from another file on the same skeleton (docs/clips-from-files.md): a model file holds the
// mesh, clip files hold animations for a skeleton whose joints have the same names.

// The key two joint names are matched by when they differ: the text after the last ':' (a
// namespace such as "mixamorig:"), without ASCII spaces, '_', '-' and '.', ASCII letters in lower
// case ("Bip01 L Finger0Nub" and "Bip01LFinger0Nub" give "bip01lfinger0nub").
std::string joint_match_key(std::string_view name);

struct RemappedClips {
  // The clip file's clips in its order and with its names, their tracks on the model's joints.
  std::vector<Clip> clips;
  // Per clip-file joint: the model joint it was matched to, or kNoJoint.
  std::vector<JointIndex> model_joint;
  // At most one each: animated joints the model lacks (tracks dropped), joints whose distance
  // from the parent differs at rest, morph-weight tracks dropped. Each names the clip file.
  std::vector<std::string> warnings;
};

// `clip_file`'s clips retargeted by joint name onto `model`'s skeleton. A clip-file joint takes
// the model joint of the same name, else the one model joint with the same joint_match_key
// (none when several share it); a model joint goes to the first clip-file joint that matches it.
// Tracks are copied as authored (times, interpolation, values); where a clip leaves a matched
// joint's property unanimated and the clip file's rest differs from the model's, a one-key track
// holds the clip file's rest, so matched joints pose exactly as in the clip file (proportions are
// not retargeted). Model joints the clip file lacks keep the model's rest. Morph-weight tracks
// follow a mesh of the same name with as many targets. Errors, naming both files: no joint in
// common, or a clip file without clips.
Result<RemappedClips> remap_clips(const Asset& model, const Asset& clip_file);

// remap_clips, then appends the clips to `model.clips` and the warnings to `model.warnings`. A
// clip whose name is already taken is renamed "NAME (FILE)" with FILE the clip file's name
// ("NAME (FILE) 2", " 3", ... if that is taken too), and one warning lists the renames.
std::optional<Error> add_clips_from(Asset& model, const Asset& clip_file);

// Clip files per model (--clips-from, a graph's "clips_from"): at most this many entries.
inline constexpr std::size_t kMaxClipFiles = 64;
// The entries of `files` to load, in order: the first entry of each distinct file (the same
// std::filesystem::weakly_canonical path: "a.fbx", "./a.fbx" and a symbolic link to it are one
// file), so a file listed again is loaded and added once.
std::vector<std::size_t> distinct_files(const std::vector<std::filesystem::path>& files);

}  // namespace sinew
