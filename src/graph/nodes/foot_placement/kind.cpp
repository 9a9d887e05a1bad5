// The foot placement kind: "foot_placements" entries, legs planted on the ground with the
// pelvis lowered, over one input motion (docs/graph-format.md, "Foot placement"):
// reading, checks, expansion and binding; its evaluation is node.cpp.
#include <cmath>
#include <string>
#include <utility>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph {

FootPlacementDesc& GraphBuilder::foot_placement(std::string name, MotionDesc input) {
  FootPlacementDesc& feet = desc_.foot_placements.emplace_back();
  feet.name = std::move(name);
  feet.input.push_back(std::move(input));
  return feet;
}

namespace load_detail {
namespace {

FootLegDesc read_leg(const json& j, const std::string& path, const std::array<double, 3>& up) {
  const Object o(j, path, {"hip", "knee", "ankle", "ankle_height", "ground_point", "ground_normal", "soft_start"});
  FootLegDesc leg;
  leg.hip = o.string("hip");
  leg.knee = o.string("knee");
  leg.ankle = o.string("ankle");
  leg.ankle_height = o.number_or("ankle_height", 0.0);
  leg.ground_point = read_vec3_input(o, "ground_point");
  leg.ground_normal = read_vec3_input_or(o, "ground_normal", up);
  leg.soft_start = o.number_or("soft_start", 1.0);
  return leg;
}

FootPlacementDesc read_foot_placement(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "input", "pelvis", "legs", "up", "animation_ground_height", "max_pelvis_drop", "max_slope",
                  "align_release_height", "weight"});
  FootPlacementDesc feet;
  feet.name = o.string("name");
  feet.input = read_input(o);
  feet.pelvis = o.string("pelvis");
  feet.up = vec3_or(o, "up", {0.0, 1.0, 0.0});
  const json& legs = o.get("legs");
  if (!legs.is_array()) fail(o.at("legs"), std::string("expected an array of legs, got ") + json_type(legs));
  if (legs.empty() || legs.size() > 4) fail(o.at("legs"), "a foot placement has 1 to 4 legs");
  for (std::size_t i = 0; i < legs.size(); ++i) feet.legs.push_back(read_leg(legs[i], item(o.at("legs"), i), feet.up));
  feet.animation_ground_height = o.number_or("animation_ground_height", 0.0);
  feet.max_pelvis_drop = o.number_or("max_pelvis_drop", 0.5);
  feet.max_slope_deg = o.number_or("max_slope", 40.0);
  feet.align_release_height = o.number_or("align_release_height", 0.0);
  feet.weight = read_number_input(o, "weight", 1.0);
  return feet;
}

}  // namespace

void read_foot_placements(const Object& graph, GraphDesc& out) {
  read_items(graph, "foot_placements", kMaxIkNodes, "entries", out.foot_placements, read_foot_placement);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kFootPlacementOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (desc.foot_placements.size() > kMaxIkNodes) {
    fail("/foot_placements", "the graph declares more than " + std::to_string(kMaxIkNodes) + " foot_placements");
  }
}
std::size_t item_count(const GraphDesc& desc) { return desc.foot_placements.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.foot_placements[i].name; }

void check_feet(Compiler& c, std::uint32_t i) {
  const GraphDesc& desc = c.desc();
  const ParamNames& params = c.params();
  const FootPlacementDesc& feet = desc.foot_placements[i];
  const std::string path = "/foot_placements/" + std::to_string(i);
  check_entry_name(feet.name, c.find(NodeKind::kFootPlacement, feet.name), i, path, "foot placement");
  if (feet.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
  check_joint_name(feet.pelvis, path + "/pelvis");
  if (feet.legs.empty() || feet.legs.size() > kMaxFeet) fail(path + "/legs", "a foot placement has 1 to 4 legs");
  for (std::size_t l = 0; l < feet.legs.size(); ++l) {
    const FootLegDesc& leg = feet.legs[l];
    const std::string lpath = path + "/legs/" + std::to_string(l);
    check_joint_name(leg.hip, lpath + "/hip");
    check_joint_name(leg.knee, lpath + "/knee");
    check_joint_name(leg.ankle, lpath + "/ankle");
    if (!std::isfinite(leg.ankle_height) || leg.ankle_height < 0.0) fail(lpath + "/ankle_height", "ankle_height must be a number >= 0");
    check_vec3_input(desc, params, leg.ground_point, lpath + "/ground_point");
    check_vec3_input(desc, params, leg.ground_normal, lpath + "/ground_normal");
    if (leg.ground_normal.parameter.empty()) unit(leg.ground_normal.value, lpath + "/ground_normal");
    check_soft_start(leg.soft_start, lpath + "/soft_start");
  }
  unit(feet.up, path + "/up");
  if (!std::isfinite(feet.animation_ground_height)) fail(path + "/animation_ground_height", "expected a finite number");
  if (!std::isfinite(feet.max_pelvis_drop) || feet.max_pelvis_drop < 0.0) fail(path + "/max_pelvis_drop", "max_pelvis_drop must be a number >= 0");
  if (!std::isfinite(feet.max_slope_deg) || feet.max_slope_deg < 0.0 || feet.max_slope_deg > 90.0) {
    fail(path + "/max_slope", "max_slope must be in [0, 90] degrees");
  }
  if (!std::isfinite(feet.align_release_height) || feet.align_release_height < 0.0) {
    fail(path + "/align_release_height", "align_release_height must be a number >= 0");
  }
  check_number_input(desc, params, feet.weight, path + "/weight", "weight");
}

void check_items(Compiler& c) {
  for (std::uint32_t i = 0; i < c.desc().foot_placements.size(); ++i) check_feet(c, i);
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(c.desc().foot_placements[i].input.front(), "/foot_placements/" + std::to_string(i) + "/input");
}

// The compiled entry (its input still unset), appended; returns its index.
std::uint32_t add(Compiler& c, std::uint32_t index) {
  const std::string path = "/foot_placements/" + std::to_string(index);
  const FootPlacementDesc& d = c.desc().foot_placements[index];
  FootPlacementNode n;
  n.name = d.name;
  n.json_path = path;
  n.pelvis = d.pelvis;
  for (const FootLegDesc& leg : d.legs) {
    n.legs.push_back({leg.hip, leg.knee, leg.ankle, leg.ankle_height, vec3_input(c.definition(), leg.ground_point),
                      vec3_input(c.definition(), leg.ground_normal), leg.soft_start});
  }
  n.up = unit(d.up, path + "/up");
  n.animation_ground_height = d.animation_ground_height;
  n.max_pelvis_drop = d.max_pelvis_drop;
  n.max_slope_rad = d.max_slope_deg * kRadiansPerDegree;
  n.align_release_height = d.align_release_height;
  n.weight = number_input(c.definition(), d.weight);
  c.out().foot_placements_.push_back(std::move(n));
  return static_cast<std::uint32_t>(c.out().foot_placements_.size() - 1);
}

// Its compiled struct, then its one input below it.
NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kFootPlacement, m.name);
  const std::uint32_t index = add(c, i);
  const NodeIndex node = c.add_node(NodeKind::kFootPlacement, index, path);
  const NodeIndex input = c.expand(c.desc().foot_placements[i].input.front(), "/foot_placements/" + std::to_string(i) + "/input");
  c.out().foot_placements_[index].input = input;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) {
  const Definition& def = b.definition();
  const Skeleton& skeleton = b.skeleton();
  auto& b_foot_placements_ = BindSteps::foot_placements(b);
  try {
  for (const FootPlacementNode& n : def.foot_placements()) {
    BoundFootPlacement feet;
    feet.pelvis = joint(skeleton, n.pelvis, n.json_path + "/pelvis");
    for (std::size_t l = 0; l < n.legs.size(); ++l) {
      const FootLegNode& leg = n.legs[l];
      const std::string path = n.json_path + "/legs/" + std::to_string(l);
      FootLeg& out = feet.legs[l];
      out.chain = two_bone_chain(skeleton, leg.hip, leg.knee, leg.ankle, path, "hip", "knee", "ankle", "foot placement leg");
      require_below(skeleton, out.chain.root, feet.pelvis, path + "/hip", "foot placement leg");
      for (std::size_t o = 0; o < l; ++o) {
        const TwoBoneChain& other = feet.legs[o].chain;
        if (out.chain.root == other.root || out.chain.mid == other.mid || out.chain.end == other.end) {
          throw BindError{path, "legs " + std::to_string(o) + " and " + std::to_string(l) + " share a joint"};
        }
      }
      out.ankle_height = static_cast<float>(leg.ankle_height);
      out.ik.bend = TwoBoneBend::kPlane;
      out.ik.soft_start = static_cast<float>(leg.soft_start);
    }
    feet.leg_count = n.legs.size();
    b_foot_placements_.push_back(feet);
  }
  } catch (const BindError& e) {
    return Error{def.source() + ": " + e.path + ": " + e.message};
  }
  return std::nullopt;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return def.foot_placements()[index].input; }

}  // namespace

extern const KindRow kFootPlacementKind = {
    NodeKind::kFootPlacement, "foot_placement", "foot placement", "foot_placement", "foot_placements", 2, "'foot_placement' needs \"version\": 2", false,
    &kFootPlacementOps,
    load_detail::read_foot_placements,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, nullptr, nullptr, nullptr, nullptr};

}  // namespace detail
}  // namespace sinew::graph
