// Helpers shared by the subcommands: argument parsing and the `sinew pose` JSON shape.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/skin_dqs.hpp"

namespace sinew::cli {

// "0,0.5,1.25" -> {0, 0.5, 1.25}. Every element must be a finite decimal number, and there may be
// at most `max_count` of them; errors start with `option` ("--pose-times: 'nan' is not ...").
Result<std::vector<double>> parse_time_list(std::string_view option, std::string_view text,
                                            std::size_t max_count = static_cast<std::size_t>(-1));

// The one integer parser of the command line's own formats: all of `text` a decimal integer in
// [min, max] (no sign for an unsigned range, no spaces, no '+'), checked without overflow
// (std::from_chars into 64 bits, then the range). nullopt otherwise.
std::optional<long long> parse_integer(std::string_view text, long long min, long long max);

// "WxH" in pixels, each a whole number in [1, max_px] (parse_integer): "4294967297x1" is an error
// naming `option`, not a 1x1 picture.
Result<std::pair<int, int>> parse_size(std::string_view option, std::string_view text, int max_px);
// The largest side of a picture or window (--size of render, view, graph run --render).
inline constexpr int kMaxRenderSide_px = 8192;

// The first number in `doc` (json or ordered_json) that is not finite (nlohmann would print it as
// null), as the JSON pointer to it, or nullopt. The CLI refuses to print such a document (exit 1,
// naming the item).
template <class Json>
std::optional<std::string> first_non_finite(const Json& doc, const std::string& at = "") {
  if (doc.is_number_float()) {
    if (!std::isfinite(doc.template get<double>())) return at.empty() ? std::string("/") : at;
  } else if (doc.is_array()) {
    for (std::size_t i = 0; i < doc.size(); ++i) {
      if (auto found = first_non_finite(doc[i], at + "/" + std::to_string(i))) return found;
    }
  } else if (doc.is_object()) {
    for (const auto& [key, value] : doc.items()) {
      if (auto found = first_non_finite(value, at + "/" + key)) return found;
    }
  }
  return std::nullopt;
}

// The joints `sinew pose` reports (pose_joints.hpp): the skins' joints, or every joint
// with --all-nodes or when the file has no skin; parent = nearest reported ancestor or -1.
struct ReportedJoints {
  std::vector<JointIndex> joints;  // skeleton joint per reported joint
  std::vector<int> parents;        // index into `joints`, or -1
};
ReportedJoints reported_joints(const Asset& asset, bool all_nodes);

// [{"name","parent","node"}...] for the reported joints.
nlohmann::json joints_json(const Asset& asset, const ReportedJoints& reported);
// [[16 column-major numbers] ...] of the reported joints' model matrices.
nlohmann::json model_json(std::span<const glm::mat4> model, const ReportedJoints& reported);
// [[x,y,z] ...] every vertex of every skinned mesh, skinned on the CPU over all influence sets by
// `method` (linear blend or dual quaternion).
// With `morph_clip`, each mesh's morph targets are applied first, with the weights that clip gives
// at `time_s` (Mesh's defaults where it animates none), and rigid meshes are included too, placed
// by their joint; without, morph targets are ignored (the contract).
nlohmann::json skinned_vertices_json(const Asset& asset, std::span<const glm::mat4> model,
                                     const Clip* morph_clip = nullptr, float time_s = 0.0f,
                                     SkinningMethod method = SkinningMethod::kLinear);

// Imports `file`, then adds the clips of each of `clip_files` in order (add_clips_from: joints
// matched by name, taken names renamed "NAME (FILE)"). Errors name the file at fault.
// With `retarget` ("humanoid" or a profile file; docs/retargeting.md) the clips are retargeted
// onto the model's skeleton instead (add_retargeted_clips).
Result<Asset> import_with_clips(const std::string& file, const ImportOptions& options,
                                const std::vector<std::string>& clip_files, const std::string& retarget = {});

// An --out for frames (render --out, view --fallback-out): PATH.png (one frame), PATH.gif, PATH.mp4
// (extensions in lower or upper case), or a folder for numbered PNGs asked for with a trailing
// '/'. Anything else, an existing folder without the '/' included, is an error naming the option,
// the path and the accepted forms.
std::optional<Error> check_frames_out(std::string_view option, const std::string& out);

// Adds `--clips-from FILE` (repeatable) to `command`, filling `clip_files`.
// With `retarget`, also `--retarget humanoid|PROFILE` (only with --clips-from).
void add_clips_from_option(CLI::App& command, std::vector<std::string>& clip_files, std::string* retarget = nullptr);

// The clip `name` names (Asset::find_clip: exact name, else "#N"), or an error naming the file,
// the name asked for and the clips there are.
Result<std::size_t> find_clip_or_error(const Asset& asset, std::string_view name);

// doc.dump(indent), with every string and key that is not valid UTF-8 (a joint name from a file in
// a legacy code page) written with its invalid bytes as \xNN (common/utf8.hpp) instead of
// nlohmann's type_error. The importer warns once per file about such names.
std::string dump_json(const nlohmann::json& doc, int indent = -1);

// Prints `message` to stderr prefixed with "sinew <command>: " and returns 1.
int fail(std::string_view command, std::string_view message);

// --camera yaw,pitch[,distance] of `sinew render` and `sinew graph run --render`: degrees,
// degrees, world units; empty text gives the defaults.
struct CameraSpec {
  float yaw_deg = 30.0f;
  float pitch_deg = 15.0f;
  std::optional<float> distance;
};
Result<CameraSpec> parse_camera(const std::string& text);

}  // namespace sinew::cli
