#include "cli_util.hpp"

#include "retarget_clips.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include "common/utf8.hpp"
#include "sinew/import/pose_joints.hpp"
#include "sinew/runtime/mesh_pose.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::cli {

Result<std::vector<double>> parse_time_list(std::string_view option, std::string_view text, std::size_t max_count) {
  std::vector<double> times;
  std::size_t start = 0;
  while (true) {
    if (times.size() == max_count) {
      return Error{std::string(option) + ": more than " + std::to_string(max_count) + " times (the limit)"};
    }
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    double value = 0.0;
    const char* end = item.data() + item.size();
    auto [ptr, ec] = std::from_chars(item.data(), end, value);
    if (item.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
      const std::string shown = text.size() > 200 ? std::string(text.substr(0, 200)) + "..." : std::string(text);
      return Error{std::string(option) + ": '" + std::string(item.substr(0, 64)) + "' is not a finite decimal number (in '" +
                   shown + "')"};
    }
    times.push_back(value);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return times;
}

std::optional<long long> parse_integer(std::string_view text, long long min, long long max) {
  if (text.empty() || text.front() == '+') return std::nullopt;
  if (min >= 0 && text.front() == '-') return std::nullopt;
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || value < min || value > max) return std::nullopt;
  return value;
}

Result<std::pair<int, int>> parse_size(std::string_view option, std::string_view text, int max_px) {
  const std::size_t x = text.find('x');
  const auto width = x == std::string_view::npos ? std::nullopt : parse_integer(text.substr(0, x), 1, max_px);
  const auto height = x == std::string_view::npos ? std::nullopt : parse_integer(text.substr(x + 1), 1, max_px);
  if (!width || !height) {
    return Error{std::string(option) + " wants WxH, two whole numbers of pixels in 1.." + std::to_string(max_px) +
                 ", got '" + std::string(text.substr(0, 64)) + "'"};
  }
  return std::pair{static_cast<int>(*width), static_cast<int>(*height)};
}

ReportedJoints reported_joints(const Asset& asset, bool all_nodes) {
  const Skeleton& s = asset.skeleton;
  ReportedJoints r;
  r.joints = pose_joints(asset, all_nodes);
  std::vector<int> report_index(s.joint_count(), -1);
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    const auto j = static_cast<std::size_t>(r.joints[i]);
    int parent = -1;
    for (JointIndex p = s.parents()[j]; p != kNoJoint; p = s.parents()[static_cast<std::size_t>(p)]) {
      if (report_index[static_cast<std::size_t>(p)] >= 0) {
        parent = report_index[static_cast<std::size_t>(p)];
        break;
      }
    }
    report_index[j] = static_cast<int>(i);
    r.parents.push_back(parent);
  }
  return r;
}

nlohmann::json joints_json(const Asset& asset, const ReportedJoints& reported) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < reported.joints.size(); ++i) {
    const auto j = static_cast<std::size_t>(reported.joints[i]);
    const int node = asset.joint_node.empty() ? -1 : asset.joint_node[j];
    out.push_back({{"name", asset.skeleton.names()[j]},
                   {"parent", reported.parents[i]},
                   {"node", node >= 0 ? nlohmann::json(node) : nlohmann::json(nullptr)}});
  }
  return out;
}

nlohmann::json model_json(std::span<const glm::mat4> model, const ReportedJoints& reported) {
  nlohmann::json out = nlohmann::json::array();
  for (JointIndex j : reported.joints) {
    const glm::mat4& m = model[static_cast<std::size_t>(j)];
    nlohmann::json values = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) values.push_back(m[c][r]);
    }
    out.push_back(std::move(values));
  }
  return out;
}

nlohmann::json skinned_vertices_json(const Asset& asset, std::span<const glm::mat4> model, const Clip* morph_clip,
                                     float time_s, SkinningMethod method) {
  nlohmann::json out = nlohmann::json::array();
  MeshPoseScratch scratch;
  std::vector<glm::vec3> skinned;
  for (const Mesh& mesh : asset.meshes) {
    // The contract's vertices are the skinned meshes'; with morph targets, rigid meshes too (a
    // face on its head joint), placed by their joint.
    if (mesh.skin < 0 && morph_clip == nullptr) continue;
    skinned.resize(mesh.positions.size());
    const Skin* skin = mesh.skin >= 0 ? &asset.skins[static_cast<std::size_t>(mesh.skin)] : nullptr;
    mesh_vertices_at(mesh, skin, model, morph_clip, time_s, scratch, skinned, method);
    for (const glm::vec3& v : skinned) out.push_back({v.x, v.y, v.z});
  }
  return out;
}

Result<Asset> import_with_clips(const std::string& file, const ImportOptions& options,
                                const std::vector<std::string>& clip_files, const std::string& retarget) {
  if (clip_files.size() > kMaxClipFiles) {
    return Error{"--clips-from: " + std::to_string(clip_files.size()) + " files, more than the limit of " +
                 std::to_string(kMaxClipFiles)};
  }
  auto asset = import_asset(file, options);
  if (!asset) return asset.error();
  const std::vector<std::filesystem::path> paths(clip_files.begin(), clip_files.end());
  for (const std::size_t i : distinct_files(paths)) {
    const std::string& clip_file = clip_files[i];
    auto clips = import_asset(clip_file, options);
    if (!clips) return Error{"--clips-from: " + clips.error().message};
    if (!retarget.empty()) {
      if (auto error = add_retargeted_clips(*asset, file, *clips, clip_file, retarget)) return *error;
    } else if (auto error = add_clips_from(*asset, *clips)) {
      return Error{"--clips-from: " + error->message};
    }
  }
  return asset;
}

std::optional<Error> check_frames_out(std::string_view option, const std::string& out) {
  const std::string accepted = "PATH.png (one frame), PATH.gif, PATH.mp4, or FOLDER/ (a trailing '/') for numbered PNGs";
  if (out.empty()) return Error{std::string(option) + ": empty; give " + accepted};
  if (out.back() == '/') return std::nullopt;
  std::error_code ec;
  if (std::filesystem::is_directory(out, ec)) {
    return Error{std::string(option) + " '" + out + "' is a folder; write '" + out + "/' for numbered PNGs in it"};
  }
  const std::string ext = std::filesystem::path(out).extension().string();
  for (const char* known : {".png", ".PNG", ".gif", ".GIF", ".mp4", ".MP4"}) {
    if (ext == known) return std::nullopt;
  }
  return Error{std::string(option) + " '" + out + "': " +
               (ext.empty() ? std::string("no extension") : "unknown extension '" + ext + "'") + "; give " + accepted};
}

void add_clips_from_option(CLI::App& command, std::vector<std::string>& clip_files, std::string* retarget) {
  CLI::Option* from = command.add_option("--clips-from", clip_files,
                                         "add the clips of another file on the same skeleton (joints matched by name; "
                                         "repeatable; docs/clips-from-files.md)")
                          ->expected(1)
                          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
                          ->allow_extra_args(false);
  if (retarget != nullptr) {
    command.add_option("--retarget", *retarget,
                       "with --clips-from: retarget those clips onto this skeleton, by the humanoid auto map (humanoid) "
                       "or this skeleton's profile file (docs/retargeting.md)")
        ->needs(from);
  }
}

Result<std::size_t> find_clip_or_error(const Asset& asset, std::string_view name) {
  if (const auto index = asset.find_clip(name)) return *index;
  std::string known;
  for (std::size_t i = 0; i < asset.clips.size(); ++i) known += (i ? ", " : "") + asset.clip_label(i);
  return Error{asset.source.string() + ": no clip named '" + std::string(name) + "' (clips: " +
               (known.empty() ? "none" : known) + ")"};
}

int fail(std::string_view command, std::string_view message) {
  std::cerr << "sinew " << command << ": " << message << "\n";
  return 1;
}

namespace {

nlohmann::json escaped_copy(const nlohmann::json& j) {
  if (j.is_string()) return utf8::escape_invalid(j.get_ref<const std::string&>());
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : j) out.push_back(escaped_copy(e));
    return out;
  }
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : j.items()) out[utf8::escape_invalid(key)] = escaped_copy(value);
    return out;
  }
  return j;
}

}  // namespace

std::string dump_json(const nlohmann::json& doc, int indent) {
  try {
    return doc.dump(indent);
  } catch (const nlohmann::json::type_error&) {  // 316: invalid UTF-8 somewhere
    return escaped_copy(doc).dump(indent);
  }
}

Result<CameraSpec> parse_camera(const std::string& text) {
  CameraSpec spec;
  if (text.empty()) return spec;
  auto values = parse_time_list("--camera", text, 3);  // any comma-separated finite decimals
  if (!values || values->size() < 2 || values->size() > 3) {
    return Error{"--camera wants yaw,pitch or yaw,pitch,distance (degrees, degrees, world units), got '" + text + "'"};
  }
  spec.yaw_deg = static_cast<float>((*values)[0]);
  spec.pitch_deg = static_cast<float>((*values)[1]);
  if (values->size() == 3) {
    if ((*values)[2] <= 0.0) return Error{"--camera distance must be positive"};
    spec.distance = static_cast<float>((*values)[2]);
  }
  return spec;
}

}  // namespace sinew::cli
