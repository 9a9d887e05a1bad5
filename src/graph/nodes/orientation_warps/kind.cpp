// The orientation warp kind: "orientation_warps" entries (docs/graph-format.md, "Orientation
// warps"): reading, checks, expansion, binding, its per-character state and its trace. Its
// evaluation is node.cpp.
#include <any>
#include <cmath>
#include <string>
#include <vector>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "leg_reach.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_storage.hpp"
#include "nodes/kind_table.hpp"
#include "number_text.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/nodes/orientation_warps.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph {

using OrientationWarpsDescs = std::vector<OrientationWarpsDesc>;
using OrientationWarpsNodes = std::vector<OrientationWarpsNode>;
using OrientationWarpsBounds = std::vector<BoundOrientationWarps>;

std::span<const OrientationWarpsDesc> orientation_warps(const GraphDesc& desc) { return detail::kind_items<OrientationWarpsDesc>(desc, NodeKind::kOrientationWarps); }
OrientationWarpsDesc& add_orientation_warps(GraphDesc& desc, std::string name, MotionDesc input) {
  return detail::add_kind_item<OrientationWarpsDesc>(desc, NodeKind::kOrientationWarps, std::move(name), std::move(input));
}
MotionDesc orientation_warps_motion(std::string name) { return detail::kind_motion(NodeKind::kOrientationWarps, std::move(name)); }
std::span<const OrientationWarpsNode> orientation_warps_nodes(const Definition& definition) {
  return detail::kind_nodes<OrientationWarpsNode>(definition, NodeKind::kOrientationWarps);
}
std::span<const BoundOrientationWarps> orientation_warps_bound(const Binding& binding) {
  return detail::kind_bounds<BoundOrientationWarps>(binding, NodeKind::kOrientationWarps);
}

namespace load_detail {
namespace {

OrientationWarpsDesc read_entry(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "input", "angle", "pelvis", "spine", "max_angle", "smoothing", "weight"});
  OrientationWarpsDesc d;
  d.name = o.string("name");
  d.input = read_input(o);
  if (!o.has("angle")) fail(path, "missing key 'angle'");
  d.angle = read_number_input(o, "angle", 0.0);
  d.pelvis = o.string("pelvis");
  const json& spine = o.get("spine");
  if (!spine.is_array()) fail(o.at("spine"), std::string("expected an array of spine joints, got ") + json_type(spine));
  if (spine.empty() || spine.size() > kMaxOrientationWarpSpine) fail(o.at("spine"), "orientation warps have 1 to 16 spine joints");
  bool any_share = false;
  for (std::size_t i = 0; i < spine.size(); ++i) {
    if (spine[i].is_string()) {
      d.spine.push_back({spine[i].get<std::string>(), 0.0});
      continue;
    }
    const Object s(spine[i], item(o.at("spine"), i), {"joint", "share"});
    d.spine.push_back({s.string("joint"), s.number("share")});
    any_share = true;
  }
  if (!any_share) {
    for (OrientationSpineDesc& s : d.spine) s.share = 1.0 / static_cast<double>(d.spine.size());
  } else {
    for (std::size_t i = 0; i < spine.size(); ++i) {
      if (spine[i].is_string()) fail(item(o.at("spine"), i), "give every spine joint a share, or none (equal shares)");
    }
  }
  d.max_angle = o.number_or("max_angle", d.max_angle);
  d.smoothing = o.number_or("smoothing", d.smoothing);
  d.weight = read_number_input(o, "weight", 1.0);
  return d;
}

}  // namespace

void read_orientation_warps(const Object& graph, GraphDesc& out) {
  if (!graph.has("orientation_warps")) return;
  OrientationWarpsDescs items;
  read_items(graph, "orientation_warps", kMaxOrientationWarps, "orientation warps", items, read_entry);
  out.kind_items[static_cast<std::size_t>(NodeKind::kOrientationWarps)] = std::move(items);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kOrientationWarpsOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (orientation_warps(desc).size() > kMaxOrientationWarps) {
    fail("/orientation_warps", "the graph declares more than " + std::to_string(kMaxOrientationWarps) + " orientation_warps");
  }
}
std::size_t item_count(const GraphDesc& desc) { return orientation_warps(desc).size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return orientation_warps(desc)[i].name; }

void check_items(Compiler& c) {
  const auto items = orientation_warps(c.desc());
  for (std::uint32_t i = 0; i < items.size(); ++i) {
    const OrientationWarpsDesc& d = items[i];
    const std::string path = "/orientation_warps/" + std::to_string(i);
    check_entry_name(d.name, c.find(NodeKind::kOrientationWarps, d.name), i, path, "orientation warps");
    if (d.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
    check_number_input(c.desc(), c.params(), d.angle, path + "/angle", "angle");
    check_joint_name(d.pelvis, path + "/pelvis");
    if (d.spine.empty() || d.spine.size() > kMaxOrientationWarpSpine) fail(path + "/spine", "orientation warps have 1 to 16 spine joints");
    double sum = 0.0;
    for (std::size_t k = 0; k < d.spine.size(); ++k) {
      const std::string kpath = path + "/spine/" + std::to_string(k);
      check_joint_name(d.spine[k].joint, kpath);
      if (!std::isfinite(d.spine[k].share) || d.spine[k].share < 0.0 || d.spine[k].share > 1.0) {
        fail(kpath + "/share", "share must be in [0, 1]");
      }
      sum += d.spine[k].share;
    }
    if (std::fabs(sum - 1.0) > 1e-6) fail(path + "/spine", "the spine shares sum to " + number_text(sum) + ", not 1");
    if (!std::isfinite(d.max_angle) || d.max_angle < 0.0 || d.max_angle > 180.0) {
      fail(path + "/max_angle", "max_angle must be in [0, 180] degrees");
    }
    if (!std::isfinite(d.smoothing) || d.smoothing < 0.0 || d.smoothing > 60.0) {
      fail(path + "/smoothing", "smoothing must be in [0, 60] s");
    }
    check_number_input(c.desc(), c.params(), d.weight, path + "/weight", "weight");
    c.check_motion(d.input.front(), path + "/input");
  }
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(orientation_warps(c.desc())[i].input.front(), "/orientation_warps/" + std::to_string(i) + "/input");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kOrientationWarps, m.name);
  const OrientationWarpsDesc& d = orientation_warps(c.desc())[i];
  std::any& slot = c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kOrientationWarps)];
  if (!slot.has_value()) slot = OrientationWarpsNodes{};
  OrientationWarpsNode n;
  n.name = d.name;
  n.json_path = "/orientation_warps/" + std::to_string(i);
  n.angle = number_input(c.definition(), d.angle);
  n.pelvis = d.pelvis;
  n.spine = d.spine;
  n.max_angle = d.max_angle;
  n.smoothing = d.smoothing;
  n.weight = number_input(c.definition(), d.weight);
  auto& nodes = std::any_cast<OrientationWarpsNodes&>(slot);
  const auto index = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back(std::move(n));
  c.out().needs_model_ = true;
  const NodeIndex node = c.add_node(NodeKind::kOrientationWarps, index, path);
  const NodeIndex input = c.expand(d.input.front(), "/orientation_warps/" + std::to_string(i) + "/input");
  auto& after = std::any_cast<OrientationWarpsNodes&>(c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kOrientationWarps)]);
  after[index].node = node;
  after[index].input = input;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) {
  const auto nodes = orientation_warps_nodes(b.definition());
  if (nodes.empty()) return std::nullopt;
  const Skeleton& skeleton = b.skeleton();
  OrientationWarpsBounds out;
  try {
    for (const OrientationWarpsNode& n : nodes) {
      BoundOrientationWarps bound;
      bound.pelvis = joint(skeleton, n.pelvis, n.json_path + "/pelvis");
      JointIndex above = bound.pelvis;
      for (std::size_t k = 0; k < n.spine.size(); ++k) {
        const std::string path = n.json_path + "/spine/" + std::to_string(k);
        bound.spine[k] = joint(skeleton, n.spine[k].joint, path);
        require_below(skeleton, bound.spine[k], above, path, k == 0 ? "orientation warp spine (below the pelvis)"
                                                                     : "orientation warp spine (each below the one before)");
        bound.share[k] = static_cast<float>(n.spine[k].share);
        above = bound.spine[k];
      }
      bound.spine_count = n.spine.size();
      const auto parents = skeleton.parents();
      std::vector<JointIndex> read{parents[static_cast<std::size_t>(bound.pelvis)]};
      for (std::size_t k = 0; k < bound.spine_count; ++k) read.push_back(parents[static_cast<std::size_t>(bound.spine[k])]);
      bound.model_joints = with_ancestors(parents, read);
      out.push_back(std::move(bound));
    }
  } catch (const BindError& e) {
    return Error{b.definition().source() + ": " + e.path + ": " + e.message};
  }
  BindSteps::kind_bound(b, NodeKind::kOrientationWarps) = std::move(out);
  return std::nullopt;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return orientation_warps_nodes(def)[index].input; }

// "orientation_warps": {"<name>": {"angle": smoothed degrees, "applied": weight * angle, degrees}}.
void trace(const Instance& instance, nlohmann::ordered_json& line) {
  const auto nodes = orientation_warps_nodes(instance.definition());
  if (nodes.empty()) return;
  nlohmann::ordered_json all = nlohmann::ordered_json::object();
  for (const OrientationWarpsNode& n : nodes) {
    const auto bytes = instance.node_state(n.node);
    if (bytes.size() < sizeof(OrientationWarpsState)) continue;
    const auto& st = *reinterpret_cast<const OrientationWarpsState*>(bytes.data());
    nlohmann::ordered_json entry;
    entry["angle"] = shortest_double(static_cast<float>(st.angle_deg));
    entry["applied"] = shortest_double(static_cast<float>(static_cast<double>(st.applied_rad) * 57.29577951308232));
    all[n.name] = std::move(entry);
  }
  line["orientation_warps"] = std::move(all);
}

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kBox;
  out.label = "orientation warp " + quoted(orientation_warps_nodes(def)[index].name);
}

std::size_t state_bytes(const Binding&, std::uint32_t) { return sizeof(OrientationWarpsState); }

}  // namespace

extern const KindRow kOrientationWarpsKind = {
    NodeKind::kOrientationWarps, "orientation_warps", "orientation warps", "orientation_warps", "orientation_warps", 2,
    "'orientation_warps' needs \"version\": 2", false, &kOrientationWarpsOps,
    load_detail::read_orientation_warps,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, trace, sketch, nullptr, state_bytes};

}  // namespace detail
}  // namespace sinew::graph
