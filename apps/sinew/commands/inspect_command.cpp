// sinew inspect FILE [--json] [--humanoid]: skeleton tree, clips, meshes, materials, textures; or
// the humanoid auto map of the skeleton (docs/retargeting.md).
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/offline/retarget_profile.hpp"

namespace sinew::cli {
namespace {

struct InspectArgs {
  std::string file;
  bool json = false;
  bool all_nodes = false;
  bool humanoid = false;
  std::vector<std::string> clip_files;
  std::string retarget;  // --retarget with --clips-from (docs/retargeting.md)
};

std::size_t vertex_count(const Asset& a) {
  std::size_t n = 0;
  for (const Mesh& m : a.meshes) n += m.positions.size();
  return n;
}

nlohmann::json inspect_json(const Asset& a, const std::vector<std::string>& clip_files) {
  const Skeleton& s = a.skeleton;
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < s.joint_count(); ++j) {
    const int node = a.joint_node.empty() ? -1 : a.joint_node[j];
    joints.push_back({{"index", j}, {"name", s.names()[j]}, {"parent", s.parents()[j]},
                      {"node", node >= 0 ? nlohmann::json(node) : nlohmann::json(nullptr)},
                      {"skin_joint", static_cast<bool>(a.is_skin_joint[j])}});
  }
  nlohmann::json clips = nlohmann::json::array();
  for (std::size_t c = 0; c < a.clips.size(); ++c) {
    const Clip& clip = a.clips[c];
    clips.push_back({{"name", a.clip_label(c)}, {"duration", clip.duration_s()},
                     {"joint_tracks", clip.joint_tracks().size()},
                     {"weights_tracks", clip.weights_tracks().size()}, {"keys", clip.key_count()}});
  }
  nlohmann::json meshes = nlohmann::json::array();
  for (const Mesh& m : a.meshes) {
    std::size_t max_influences = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      std::size_t n = 0;
      for (const InfluenceSet& set : m.influences) {
        for (int c = 0; c < 4; ++c) n += set.weights[v][c] > 0.0f ? 1 : 0;
      }
      max_influences = std::max(max_influences, n);
    }
    nlohmann::json subs = nlohmann::json::array();
    for (const Submesh& sm : m.submeshes) subs.push_back({{"triangles", sm.index_count / 3}, {"material", sm.material}});
    meshes.push_back({{"name", m.name}, {"vertices", m.positions.size()}, {"triangles", m.indices.size() / 3},
                      {"skin", m.skin}, {"influence_sets", m.influences.size()},
                      {"max_influences_per_vertex", max_influences}, {"submeshes", subs}});
  }
  nlohmann::json skins = nlohmann::json::array();
  for (const Skin& sk : a.skins) skins.push_back({{"name", sk.name}, {"joints", sk.joints.size()}});
  nlohmann::json materials = nlohmann::json::array();
  for (const Material& m : a.materials) {
    const auto& f = m.base_color_factor;
    materials.push_back({{"name", m.name}, {"base_color_factor", {f.x, f.y, f.z, f.w}},
                         {"base_color_texture", m.base_color_texture}});
  }
  nlohmann::json images = nlohmann::json::array();
  for (const Image& im : a.images) images.push_back({{"name", im.name}, {"width", im.width}, {"height", im.height}});
  return {{"version", SINEW_VERSION}, {"file", a.source.string()}, {"clips_from", clip_files}, {"joints", joints}, {"skins", skins}, {"clips", clips},
          {"meshes", meshes}, {"vertices", vertex_count(a)}, {"materials", materials},
          {"textures", images}, {"warnings", a.warnings}};
}

// The joint tree, depth-first with an explicit stack (a hostile file's chain can be as deep as
// the joint limit).
void print_tree(const Asset& a) {
  const Skeleton& s = a.skeleton;
  std::vector<std::pair<JointIndex, std::size_t>> stack;  // joint, depth
  for (auto r = s.roots().rbegin(); r != s.roots().rend(); ++r) stack.emplace_back(*r, 0);
  while (!stack.empty()) {
    const auto [j, depth] = stack.back();
    stack.pop_back();
    const std::string& name = s.names()[static_cast<std::size_t>(j)];
    std::cout << "  " << std::string(depth * 2, ' ') << "[" << j << "] " << (name.empty() ? "(unnamed)" : name)
              << (a.is_skin_joint[static_cast<std::size_t>(j)] ? "" : "  (not a skin joint)") << "\n";
    const auto children = s.children(j);
    for (auto c = children.rbegin(); c != children.rend(); ++c) stack.emplace_back(*c, depth + 1);
  }
}

void print_text(const Asset& a, const std::vector<std::string>& clip_files) {
  std::cout << a.source.string() << "\n";
  for (const std::string& f : clip_files) std::cout << "clips from: " << f << "\n";
  std::cout << "skeleton: " << a.skeleton.joint_count() << " joints, " << a.skins.size() << " skin(s)\n";
  print_tree(a);
  std::cout << "clips: " << a.clips.size() << "\n";
  for (std::size_t c = 0; c < a.clips.size(); ++c) {
    std::cout << "  " << a.clip_label(c) << ": " << a.clips[c].duration_s() << " s, "
              << a.clips[c].joint_tracks().size() << " joint tracks, " << a.clips[c].weights_tracks().size()
              << " weights tracks, " << a.clips[c].key_count() << " keys\n";
  }
  std::cout << "meshes: " << a.meshes.size() << " (" << vertex_count(a) << " vertices)\n";
  for (const Mesh& m : a.meshes) {
    std::cout << "  " << (m.name.empty() ? "(unnamed)" : m.name) << ": " << m.positions.size() << " vertices, "
              << m.indices.size() / 3 << " triangles, " << m.submeshes.size() << " submesh(es), "
              << (m.skin >= 0 ? "skin " + std::to_string(m.skin) + ", " + std::to_string(m.influences.size()) + " influence set(s)"
                              : std::string("rigid")) << "\n";
  }
  std::cout << "materials: " << a.materials.size() << "\n";
  for (const Material& m : a.materials) {
    std::cout << "  " << (m.name.empty() ? "(unnamed)" : m.name) << ": base colour (" << m.base_color_factor.x << ", "
              << m.base_color_factor.y << ", " << m.base_color_factor.z << ", " << m.base_color_factor.w << ")"
              << (m.base_color_texture >= 0 ? ", texture " + std::to_string(m.base_color_texture) : std::string()) << "\n";
  }
  std::cout << "textures: " << a.images.size() << "\n";
  for (const Image& im : a.images) std::cout << "  " << im.name << ": " << im.width << "x" << im.height << "\n";
  for (const std::string& w : a.warnings) std::cout << "warning: " << w << "\n";
}

// The humanoid auto map: the profile it builds (the JSON a profile file holds), the chains mapped
// and the joints left out.
int run_humanoid(const Asset& a, bool json) {
  auto map = offline::map_humanoid(a.skeleton, a.source.string());
  if (!map) return fail("inspect", map.error().message);
  if (json) {
    nlohmann::ordered_json out = {{"file", a.source.string()},
                                  {"profile", offline::profile_to_json(map->profile)},
                                  {"mapped", map->mapped},
                                  {"left_out", map->left_out}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << a.source.string() << ": humanoid map\n  root (pelvis): " << map->profile.root << "\n";
  for (const std::string& m : map->mapped) std::cout << "  " << m << "\n";
  std::cout << "  left out (" << map->left_out.size() << "):";
  for (const std::string& j : map->left_out) std::cout << " " << (j.empty() ? "(unnamed)" : j) << ",";
  std::cout << "\n  profile: " << offline::profile_to_json(map->profile).dump() << "\n";
  return 0;
}

int run_inspect(const InspectArgs& args) {
  ImportOptions options;
  options.all_nodes = args.all_nodes;
  auto asset = import_with_clips(args.file, options, args.clip_files, args.retarget);
  if (!asset) return fail("inspect", asset.error().message);
  if (args.humanoid) return run_humanoid(*asset, args.json);
  if (args.json) {
    const auto doc = inspect_json(*asset, args.clip_files);
    if (auto at = first_non_finite(doc)) return fail("inspect", args.file + ": a number that is not finite (at " + *at + ")");
    std::cout << dump_json(doc, 2) << "\n";
  } else {
    print_text(*asset, args.clip_files);
  }
  return 0;
}

}  // namespace

void register_inspect(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand("inspect", "Describe a model: skeleton tree, clips, meshes, materials, textures");
  cmd->add_option("FILE", args->file, "Model file (.glb, .gltf, .fbx, .dae, .bvh, ...)")->required();
  cmd->add_flag("--json", args->json, "Print JSON instead of text");
  cmd->add_flag("--all-nodes", args->all_nodes, "glTF: make every node a joint");
  cmd->add_flag("--humanoid", args->humanoid,
                "Print the humanoid auto map (retarget chains from joint names) instead; an error if the skeleton is not a humanoid");
  add_clips_from_option(*cmd, args->clip_files, &args->retarget);
  cmd->footer(
      "Examples:\n"
      "  sinew inspect assets/Fox/Fox.glb\n"
      "  sinew inspect assets/Fox/Fox.glb --json\n"
      "  sinew inspect assets/CMU_01_01/01_01.bvh --humanoid [--json]\n"
      "  sinew inspect assets/PabLocomotion/skeleton.fbx --clips-from assets/PabLocomotion/locomotions.fbx");
  cmd->callback([args, &exit_code] { exit_code = run_inspect(*args); });
}

}  // namespace sinew::cli
