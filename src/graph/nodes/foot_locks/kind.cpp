// The foot lock kind: "foot_locks" entries (docs/graph-format.md, "Foot locks"): reading, checks,
// expansion, binding, its per-character state and its trace. Its evaluation is node.cpp.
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
#include "sinew/graph/nodes/foot_locks.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph {

using FootLocksDescs = std::vector<FootLocksDesc>;
using FootLocksNodes = std::vector<FootLocksNode>;
using FootLocksBounds = std::vector<BoundFootLocks>;

const char* foot_lock_phase_name(FootLockPhase phase) {
  switch (phase) {
    case FootLockPhase::kFree: return "free";
    case FootLockPhase::kLocked: return "locked";
    case FootLockPhase::kReleasing: return "releasing";
  }
  return "free";
}

std::span<const FootLocksDesc> foot_locks(const GraphDesc& desc) { return detail::kind_items<FootLocksDesc>(desc, NodeKind::kFootLocks); }
FootLocksDesc& add_foot_locks(GraphDesc& desc, std::string name, MotionDesc input) {
  return detail::add_kind_item<FootLocksDesc>(desc, NodeKind::kFootLocks, std::move(name), std::move(input));
}
MotionDesc foot_locks_motion(std::string name) { return detail::kind_motion(NodeKind::kFootLocks, std::move(name)); }
std::span<const FootLocksNode> foot_locks_nodes(const Definition& definition) {
  return detail::kind_nodes<FootLocksNode>(definition, NodeKind::kFootLocks);
}
std::span<const BoundFootLocks> foot_locks_bound(const Binding& binding) {
  return detail::kind_bounds<BoundFootLocks>(binding, NodeKind::kFootLocks);
}

namespace load_detail {
namespace {

FootLocksDesc read_entry(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "input", "pelvis", "legs", "release_time", "release_radius", "max_extension", "max_pelvis_drop", "weight"});
  FootLocksDesc d;
  d.name = o.string("name");
  d.input = read_input(o);
  d.pelvis = o.string("pelvis");
  const json& legs = o.get("legs");
  if (!legs.is_array()) fail(o.at("legs"), std::string("expected an array of legs, got ") + json_type(legs));
  if (legs.empty() || legs.size() > kMaxFootLockLegs) fail(o.at("legs"), "foot locks have 1 to 4 legs");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Object l(legs[i], item(o.at("legs"), i), {"contact", "hip", "knee", "ankle"});
    d.legs.push_back({l.string("contact"), l.string("hip"), l.string("knee"), l.string("ankle")});
  }
  d.release_time_s = o.number_or("release_time", d.release_time_s);
  d.release_radius = o.number_or("release_radius", d.release_radius);
  d.max_extension = o.number_or("max_extension", d.max_extension);
  d.max_pelvis_drop = o.number_or("max_pelvis_drop", d.max_pelvis_drop);
  d.weight = read_number_input(o, "weight", 1.0);
  return d;
}

}  // namespace

void read_foot_locks(const Object& graph, GraphDesc& out) {
  if (!graph.has("foot_locks")) return;
  FootLocksDescs items;
  read_items(graph, "foot_locks", kMaxFootLocks, "foot locks", items, read_entry);
  out.kind_items[static_cast<std::size_t>(NodeKind::kFootLocks)] = std::move(items);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kFootLocksOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (foot_locks(desc).size() > kMaxFootLocks) {
    fail("/foot_locks", "the graph declares more than " + std::to_string(kMaxFootLocks) + " foot_locks");
  }
}
std::size_t item_count(const GraphDesc& desc) { return foot_locks(desc).size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return foot_locks(desc)[i].name; }

std::uint32_t contact_index(const GraphDesc& desc, const std::string& name) {
  for (std::size_t f = 0; f < desc.contacts.feet.size(); ++f) {
    if (desc.contacts.feet[f].name == name) return static_cast<std::uint32_t>(f);
  }
  return kNoIndex;
}

void check_items(Compiler& c) {
  const auto items = foot_locks(c.desc());
  for (std::uint32_t i = 0; i < items.size(); ++i) {
    const FootLocksDesc& d = items[i];
    const std::string path = "/foot_locks/" + std::to_string(i);
    check_entry_name(d.name, c.find(NodeKind::kFootLocks, d.name), i, path, "foot locks");
    if (d.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
    check_joint_name(d.pelvis, path + "/pelvis");
    if (d.legs.empty() || d.legs.size() > kMaxFootLockLegs) fail(path + "/legs", "foot locks have 1 to 4 legs");
    for (std::size_t l = 0; l < d.legs.size(); ++l) {
      const FootLockLegDesc& leg = d.legs[l];
      const std::string lpath = path + "/legs/" + std::to_string(l);
      if (contact_index(c.desc(), leg.contact) == kNoIndex) {
        fail(lpath + "/contact", "unknown contact foot " + quoted(leg.contact) + " (declare it in /contacts/feet)");
      }
      check_joint_name(leg.hip, lpath + "/hip");
      check_joint_name(leg.knee, lpath + "/knee");
      check_joint_name(leg.ankle, lpath + "/ankle");
    }
    if (!std::isfinite(d.release_time_s) || d.release_time_s < 0.0 || d.release_time_s > 60.0) {
      fail(path + "/release_time", "release_time must be in [0, 60] s");
    }
    if (std::isnan(d.release_radius) || d.release_radius <= 0.0) fail(path + "/release_radius", "release_radius must be a number > 0");
    if (!std::isfinite(d.max_extension) || d.max_extension <= 0.0 || d.max_extension > 1.0) {
      fail(path + "/max_extension", "max_extension must be in (0, 1] (of the leg's length)");
    }
    if (!std::isfinite(d.max_pelvis_drop) || d.max_pelvis_drop < 0.0) fail(path + "/max_pelvis_drop", "max_pelvis_drop must be a number >= 0");
    check_number_input(c.desc(), c.params(), d.weight, path + "/weight", "weight");
    c.check_motion(d.input.front(), path + "/input");
  }
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(foot_locks(c.desc())[i].input.front(), "/foot_locks/" + std::to_string(i) + "/input");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kFootLocks, m.name);
  const FootLocksDesc& d = foot_locks(c.desc())[i];
  std::any& slot = c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kFootLocks)];
  if (!slot.has_value()) slot = FootLocksNodes{};
  FootLocksNode n;
  n.name = d.name;
  n.json_path = "/foot_locks/" + std::to_string(i);
  n.pelvis = d.pelvis;
  for (const FootLockLegDesc& leg : d.legs) n.legs.push_back({contact_index(c.desc(), leg.contact), leg.hip, leg.knee, leg.ankle});
  n.release_time_s = d.release_time_s;
  n.release_radius = d.release_radius;
  n.max_extension = d.max_extension;
  n.max_pelvis_drop = d.max_pelvis_drop;
  n.weight = number_input(c.definition(), d.weight);
  auto& nodes = std::any_cast<FootLocksNodes&>(slot);
  const auto index = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back(std::move(n));
  c.out().needs_model_ = true;
  const NodeIndex node = c.add_node(NodeKind::kFootLocks, index, path);
  const NodeIndex input = c.expand(d.input.front(), "/foot_locks/" + std::to_string(i) + "/input");
  auto& after = std::any_cast<FootLocksNodes&>(c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kFootLocks)]);
  after[index].node = node;
  after[index].input = input;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) {
  const auto nodes = foot_locks_nodes(b.definition());
  if (nodes.empty()) return std::nullopt;
  const Skeleton& skeleton = b.skeleton();
  FootLocksBounds out;
  try {
    for (const FootLocksNode& n : nodes) {
      BoundFootLocks bound;
      bound.pelvis = joint(skeleton, n.pelvis, n.json_path + "/pelvis");
      for (std::size_t l = 0; l < n.legs.size(); ++l) {
        const FootLockLegNode& leg = n.legs[l];
        const std::string path = n.json_path + "/legs/" + std::to_string(l);
        bound.legs[l] = two_bone_chain(skeleton, leg.hip, leg.knee, leg.ankle, path, "hip", "knee", "ankle", "foot lock leg");
        require_below(skeleton, bound.legs[l].root, bound.pelvis, path + "/hip", "foot lock leg");
        const ContactFootDesc& foot = b.definition().contacts().feet[leg.contact];
        bound.feet[l] = skeleton.find(foot.joint);
        if (bound.feet[l] == kNoJoint) throw BindError{path + "/contact", "unknown joint " + quoted(foot.joint)};
        if (bound.feet[l] != bound.legs[l].end) {
          require_below(skeleton, bound.feet[l], bound.legs[l].end, path + "/contact", "foot lock leg's contact joint");
        }
        for (std::size_t o = 0; o < l; ++o) {
          const TwoBoneChain& other = bound.legs[o];
          if (bound.legs[l].root == other.root || bound.legs[l].mid == other.mid || bound.legs[l].end == other.end) {
            throw BindError{path, "legs " + std::to_string(o) + " and " + std::to_string(l) + " share a joint"};
          }
        }
      }
      bound.leg_count = n.legs.size();
      list_leg_joints(skeleton.parents(), bound.pelvis, std::span(bound.legs).first(bound.leg_count),
                      std::span(bound.feet).first(bound.leg_count), bound.model_joints, bound.below_pelvis);
      out.push_back(std::move(bound));
    }
  } catch (const BindError& e) {
    return Error{b.definition().source() + ": " + e.path + ": " + e.message};
  }
  BindSteps::kind_bound(b, NodeKind::kFootLocks) = std::move(out);
  return std::nullopt;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return foot_locks_nodes(def)[index].input; }

// "foot_locks": {"<name>": {"pelvis_drop": d, "legs": [{"contact", "phase", "alpha", "input_contact",
// "extension", "planted": [x, y, z]}]}} (planted: world, asset units; while not free).
void trace(const Instance& instance, nlohmann::ordered_json& line) {
  const auto nodes = foot_locks_nodes(instance.definition());
  if (nodes.empty()) return;
  nlohmann::ordered_json all = nlohmann::ordered_json::object();
  for (const FootLocksNode& n : nodes) {
    const auto bytes = instance.node_state(n.node);
    if (bytes.size() < sizeof(FootLocksState)) continue;
    const auto& st = *reinterpret_cast<const FootLocksState*>(bytes.data());
    nlohmann::ordered_json entry;
    entry["pelvis_drop"] = shortest_double(st.pelvis_drop);
    nlohmann::ordered_json legs = nlohmann::ordered_json::array();
    for (std::size_t l = 0; l < n.legs.size(); ++l) {
      const FootLockLegState& leg = st.legs[l];
      nlohmann::ordered_json j;
      j["contact"] = instance.definition().curve_names()[n.legs[l].contact];
      j["phase"] = foot_lock_phase_name(leg.phase);
      j["alpha"] = shortest_double(leg.alpha);
      j["input_contact"] = shortest_double(leg.contact);
      j["extension"] = shortest_double(leg.extension);
      static const char* const kCauses[] = {nullptr, "contact", "extension", "radius"};
      if (leg.phase == FootLockPhase::kReleasing && leg.release_cause != 0 && leg.release_cause < 4) j["released_by"] = kCauses[leg.release_cause];
      if (leg.phase != FootLockPhase::kFree) j["planted"] = {leg.planted_world.x, leg.planted_world.y, leg.planted_world.z};
      legs.push_back(std::move(j));
    }
    entry["legs"] = std::move(legs);
    all[n.name] = std::move(entry);
  }
  line["foot_locks"] = std::move(all);
}

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kBox;
  out.label = "foot locks " + quoted(foot_locks_nodes(def)[index].name);
}

std::size_t state_bytes(const Binding&, std::uint32_t) { return sizeof(FootLocksState); }

}  // namespace

extern const KindRow kFootLocksKind = {
    NodeKind::kFootLocks, "foot_locks", "foot locks", "foot_locks", "foot_locks", 2, "'foot_locks' needs \"version\": 2", false,
    &kFootLocksOps,
    load_detail::read_foot_locks,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, trace, sketch, nullptr, state_bytes};

}  // namespace detail
}  // namespace sinew::graph
