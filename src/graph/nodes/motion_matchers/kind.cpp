// The motion-matching kind: "motion_matchers" entries (docs/graph-format.md, "Motion matchers"):
// reading, checks, expansion, binding (the database the application handed over, the asset's
// clips in the database's order, the controller's rig), its per-character state and its trace.
// Its evaluation is node.cpp.
#include <any>
#include <cmath>
#include <string>
#include <vector>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "number_text.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/nodes/motion_matchers.hpp"
#include "sinew/graph/nodes/motion_matchers_state.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph {

using MotionMatchersDescs = std::vector<MotionMatchersDesc>;
using MotionMatchersNodes = std::vector<MotionMatchersNode>;
using MotionMatchersBounds = std::vector<BoundMotionMatchers>;

std::span<const MotionMatchersDesc> motion_matchers(const GraphDesc& desc) {
  const auto* items = std::any_cast<MotionMatchersDescs>(&desc.kind_items[static_cast<std::size_t>(NodeKind::kMotionMatchers)]);
  return items != nullptr ? std::span<const MotionMatchersDesc>(*items) : std::span<const MotionMatchersDesc>();
}

MotionMatchersDesc& add_motion_matchers(GraphDesc& desc, std::string name) {
  std::any& slot = desc.kind_items[static_cast<std::size_t>(NodeKind::kMotionMatchers)];
  if (!slot.has_value()) slot = MotionMatchersDescs{};
  MotionMatchersDesc& m = std::any_cast<MotionMatchersDescs&>(slot).emplace_back();
  m.name = std::move(name);
  return m;
}

MotionDesc motion_matchers_motion(std::string name) {
  MotionDesc m;
  m.kind = NodeKind::kMotionMatchers;
  m.name = std::move(name);
  return m;
}

std::span<const MotionMatchersNode> motion_matchers_nodes(const Definition& definition) {
  const auto* nodes = definition.kind_entries<MotionMatchersNodes>(NodeKind::kMotionMatchers);
  return nodes != nullptr ? std::span<const MotionMatchersNode>(*nodes) : std::span<const MotionMatchersNode>();
}

std::span<const BoundMotionMatchers> motion_matchers_bound(const Binding& binding) {
  const auto* b = binding.kind_bound<MotionMatchersBounds>(NodeKind::kMotionMatchers);
  return b != nullptr ? std::span<const BoundMotionMatchers>(*b) : std::span<const BoundMotionMatchers>();
}

namespace {
constexpr std::size_t kExtraBytes = (sizeof(MotionMatchersExtra) + alignof(std::max_align_t) - 1) / alignof(std::max_align_t) * alignof(std::max_align_t);
}  // namespace

std::size_t motion_matcher_state_bytes(const BoundMotionMatchers& bound) { return kExtraBytes + bound.rig->state_bytes(); }

MotionMatcherView motion_matcher_view(const BoundMotionMatchers& bound, std::span<const std::byte> node_state) {
  if (bound.rig == nullptr || node_state.size() < motion_matcher_state_bytes(bound)) return {};
  return {bound.rig.get(), node_state.subspan(kExtraBytes, bound.rig->state_bytes()),
          reinterpret_cast<const MotionMatchersExtra*>(node_state.data())};
}

namespace load_detail {
namespace {

MotionMatchersDesc read_entry(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "database", "schema", "velocity", "facing", "strafe", "search_interval", "input_change_speed", "input_change_facing",
                  "transition_cost", "same_clip_window", "blend_time", "max_simulation_lead", "velocity_halflife", "facing_halflife",
                  "facing_min_speed"});
  MotionMatchersDesc d;
  d.name = o.string("name");
  if (o.has("database") == o.has("schema")) fail(path, "give exactly one of \"database\" (a .mmdb file) and \"schema\" (built on the graph's clips)");
  const char* key = o.has("database") ? "database" : "schema";
  (o.has("database") ? d.database : d.schema) = o.string(key);
  if ((o.has("database") ? d.database : d.schema).empty()) fail(o.at(key), "empty file name");
  d.velocity = read_vec3_input_or(o, "velocity", {0.0, 0.0, 0.0});
  d.has_facing = o.has("facing");
  d.facing = read_number_input(o, "facing", 0.0);
  d.strafe = read_number_input(o, "strafe", 0.0);
  MotionMatcherFileSettings& s = d.settings;
  s.search_interval_s = o.number_or("search_interval", s.search_interval_s);
  s.input_change_speed_m_s = o.number_or("input_change_speed", s.input_change_speed_m_s);
  s.input_change_facing_deg = o.number_or("input_change_facing", s.input_change_facing_deg);
  s.transition_cost = o.number_or("transition_cost", s.transition_cost);
  s.same_clip_window_s = o.number_or("same_clip_window", s.same_clip_window_s);
  s.blend_time_s = o.number_or("blend_time", s.blend_time_s);
  s.max_simulation_lead_m = o.number_or("max_simulation_lead", s.max_simulation_lead_m);
  s.velocity_halflife_s = o.number_or("velocity_halflife", s.velocity_halflife_s);
  s.facing_halflife_s = o.number_or("facing_halflife", s.facing_halflife_s);
  s.facing_min_speed_m_s = o.number_or("facing_min_speed", s.facing_min_speed_m_s);
  return d;
}

}  // namespace

void read_motion_matchers(const Object& graph, GraphDesc& out) {
  if (!graph.has("motion_matchers")) return;
  MotionMatchersDescs items;
  read_items(graph, "motion_matchers", kMaxMotionMatchers, "motion_matchers", items, read_entry);
  out.kind_items[static_cast<std::size_t>(NodeKind::kMotionMatchers)] = std::move(items);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kMotionMatchersOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (motion_matchers(desc).size() > kMaxMotionMatchers) {
    fail("/motion_matchers", "the graph declares more than " + std::to_string(kMaxMotionMatchers) + " motion_matchers");
  }
}
std::size_t item_count(const GraphDesc& desc) { return motion_matchers(desc).size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return motion_matchers(desc)[i].name; }

void check_in(double v, double lo, double hi, bool lo_open, const std::string& path, const char* unit) {
  if (std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi) return;
  fail(path, "expected a number in " + std::string(lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + "]" + unit);
}

void check_items(Compiler& c) {
  const auto items = motion_matchers(c.desc());
  for (std::uint32_t i = 0; i < items.size(); ++i) {
    const MotionMatchersDesc& d = items[i];
    const std::string path = "/motion_matchers/" + std::to_string(i);
    check_entry_name(d.name, c.find(NodeKind::kMotionMatchers, d.name), i, path, "motion matcher");
    check_vec3_input(c.desc(), c.params(), d.velocity, path + "/velocity");
    if (d.has_facing) check_number_input(c.desc(), c.params(), d.facing, path + "/facing", "facing");
    check_number_input(c.desc(), c.params(), d.strafe, path + "/strafe", "strafe");
    const MotionMatcherFileSettings& s = d.settings;
    check_in(s.search_interval_s, 0.0, 60.0, true, path + "/search_interval", " s");
    check_in(s.input_change_speed_m_s, 0.0, 1e6, false, path + "/input_change_speed", " m/s");
    check_in(s.input_change_facing_deg, 0.0, 360.0, false, path + "/input_change_facing", " degrees");
    check_in(s.transition_cost, 0.0, 1e30, false, path + "/transition_cost", "");
    check_in(s.same_clip_window_s, 0.0, 60.0, false, path + "/same_clip_window", " s");
    check_in(s.blend_time_s, 0.0, 10.0, true, path + "/blend_time", " s");
    check_in(s.max_simulation_lead_m, 0.0, 1e6, true, path + "/max_simulation_lead", " m");
    check_in(s.velocity_halflife_s, 0.001, 1000.0, false, path + "/velocity_halflife", " s");
    check_in(s.facing_halflife_s, 0.001, 1000.0, false, path + "/facing_halflife", " s");
    check_in(s.facing_min_speed_m_s, 0.0, 1e6, false, path + "/facing_min_speed", " m/s");
  }
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  const std::uint32_t i = *c.find(NodeKind::kMotionMatchers, m.name);
  const MotionMatchersDesc& d = motion_matchers(c.desc())[i];
  std::any& slot = c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kMotionMatchers)];
  if (!slot.has_value()) slot = MotionMatchersNodes{};
  MotionMatchersNode n;
  n.name = d.name;
  n.json_path = "/motion_matchers/" + std::to_string(i);
  n.source = d.database.empty() ? d.schema : d.database;
  n.from_database = !d.database.empty();
  n.velocity = vec3_input(c.definition(), d.velocity);
  n.has_facing = d.has_facing;
  n.facing = number_input(c.definition(), d.facing);
  n.strafe = number_input(c.definition(), d.strafe);
  n.settings = d.settings;
  auto& nodes = std::any_cast<MotionMatchersNodes&>(slot);
  const auto index = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back(std::move(n));
  const NodeIndex node = c.add_node(NodeKind::kMotionMatchers, index, path);
  std::any_cast<MotionMatchersNodes&>(c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kMotionMatchers)])[index].node = node;
  return node;
}

MotionMatcherSettings controller_settings(const MotionMatcherFileSettings& f, double units_per_meter) {
  MotionMatcherSettings s;
  s.search_interval_s = static_cast<float>(f.search_interval_s);
  s.input_change_speed = static_cast<float>(f.input_change_speed_m_s * units_per_meter);
  s.input_change_facing_rad = static_cast<float>(f.input_change_facing_deg * 3.14159265358979323846 / 180.0);
  s.transition_cost = static_cast<float>(f.transition_cost);
  s.same_clip_window_s = static_cast<float>(f.same_clip_window_s);
  s.blend_time_s = static_cast<float>(f.blend_time_s);
  s.max_simulation_lead = static_cast<float>(f.max_simulation_lead_m * units_per_meter);
  s.springs.velocity_halflife_s = static_cast<float>(f.velocity_halflife_s);
  s.springs.facing_halflife_s = static_cast<float>(f.facing_halflife_s);
  return s;
}

std::optional<Error> bind(Binding& b) {
  const auto nodes = motion_matchers_nodes(b.definition());
  if (nodes.empty()) return std::nullopt;
  const std::string& graph = b.definition().source();
  const std::span<const Clip> clips = BindSteps::asset_clips(b);
  const double units_per_meter = 1.0 / b.definition().meters_per_unit();
  MotionMatchersBounds out;
  for (const MotionMatchersNode& n : nodes) {
    const std::string at = graph + ": " + n.json_path + "/" + (n.from_database ? "database" : "schema") + ": " + quoted(n.source) + ": ";
    BoundMotionMatchers bound;
    for (const NamedMotionDatabase& named : BindSteps::motion_databases(b)) {
      if (named.source == n.source && named.database != nullptr) bound.database = named.database;
    }
    if (bound.database == nullptr) {
      return Error{at + "no motion database was loaded for it (the application loads the graph's databases with its asset: "
                        "sinew graph, view and Python do; an embedder passes them to Binding::bind)"};
    }
    std::vector<const Clip*> db_clips;
    bound.contact_feet = b.definition().contacts().feet.size();
    std::vector<std::vector<std::array<float, 2>>> per_foot;
    for (const MotionClipInfo& info : bound.database->desc().clips) {
      const long c = find_clip_index(clips, info.name);
      if (c < 0) return Error{at + "the database's clip " + quoted(info.name) + " is not among the asset's " + std::to_string(clips.size()) + " clips"};
      db_clips.push_back(&clips[static_cast<std::size_t>(c)]);
      if (auto error = BindSteps::asset_clip_contacts(b, static_cast<std::size_t>(c), per_foot)) return error;
      for (auto& ranges : per_foot) bound.contact_ranges.push_back(std::move(ranges));
    }
    auto rig = MotionMatcherRig::create(*bound.database, b.skeleton(), db_clips, controller_settings(n.settings, units_per_meter));
    if (!rig) return Error{at + rig.error().message};
    bound.rig = std::make_shared<const MotionMatcherRig>(std::move(rig).value());
    bound.units_per_meter = units_per_meter;
    out.push_back(std::move(bound));
  }
  BindSteps::kind_bound(b, NodeKind::kMotionMatchers) = std::move(out);
  BindSteps::extracts_root_motion(b) = true;
  return std::nullopt;
}

nlohmann::ordered_json search_json(const MotionDatabase& db, const MotionSearchRecord& r) {
  nlohmann::ordered_json s;
  s["reason"] = motion_search_reason_name(r.reason);
  if (r.frame == kNoMotionFrame) {
    s["frame"] = nullptr;
  } else {
    s["frame"] = r.frame;
    s["clip"] = db.desc().clips[r.clip].name;
    s["clip_time_s"] = shortest_double(r.clip_time_s);
    s["cost"] = shortest_double(r.cost);
    nlohmann::ordered_json parts = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < db.channels().size(); ++c) parts[db.channels()[c].name] = shortest_double(r.channel_costs[c]);
    s["channel_costs"] = std::move(parts);
  }
  s["continuing_frame"] = r.continuing_frame == kNoMotionFrame ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.continuing_frame);
  s["continuing_cost"] = shortest_double(r.continuing_cost);
  s["switched"] = r.switched;
  s["search_us"] = std::round(r.search_us * 10.0) / 10.0;
  return s;
}

// One node's entry: the trace's fields; `state` adds the counts and the last search whenever
// there was one (motion_matchers_state_json), the trace only the search of this update.
nlohmann::ordered_json entry_json(const MotionMatcherView& v, bool state) {
  const MotionMatcherStatus& st = v.rig->status(v.state);
  const MotionDatabase& db = v.rig->database();
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  nlohmann::ordered_json e;
  e["clip"] = db.desc().clips[st.clip].name;
  e["clip_time_s"] = shortest_double(st.clip_time_s);
  const std::uint32_t frame = v.rig->playing_frame(v.state);
  e["frame"] = frame == kNoMotionFrame ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(frame);
  e["placement"] = {shortest_double(st.placement.position.x), shortest_double(st.placement.position.y),
                    shortest_double(static_cast<float>(static_cast<double>(st.placement.facing_rad) * kDeg))};
  e["goal"] = {shortest_double(st.goal.velocity.x), shortest_double(st.goal.velocity.y),
               shortest_double(static_cast<float>(static_cast<double>(st.goal.facing_rad) * kDeg))};
  const GroundPlacement ahead = v.rig->trajectory_at(v.state, 1.0f);
  e["predicted_1s"] = {shortest_double(ahead.position.x), shortest_double(ahead.position.y),
                       shortest_double(static_cast<float>(static_cast<double>(ahead.facing_rad) * kDeg))};
  if (state) {
    e["rejected_goals"] = v.extra->rejected_goals;
    e["time_s"] = st.now_s;
    e["searches"] = st.searches;
    e["transitions"] = st.transitions;
    e["searched"] = st.searched && v.extra->stepped;
    e["updates_since_search"] = v.extra->updates_since_search;
    if (st.searches > 0) {
      const MotionSearchRecord r = v.rig->last_search(v.state);
      e["since_search_s"] = st.now_s - r.time_s;
      nlohmann::ordered_json s = search_json(db, r);
      s["time_s"] = r.time_s;
      e["last_search"] = std::move(s);
    } else {
      e["since_search_s"] = nullptr;
      e["last_search"] = nullptr;
    }
    return e;
  }
  if (v.extra->rejected_goals != 0) e["rejected_goals"] = v.extra->rejected_goals;
  if (st.searched && v.extra->stepped) e["search"] = search_json(db, v.rig->last_search(v.state));
  return e;
}

nlohmann::ordered_json all_json(const Instance& instance, bool state) {
  const auto nodes = motion_matchers_nodes(instance.definition());
  const auto bounds = motion_matchers_bound(instance.binding());
  nlohmann::ordered_json all = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const MotionMatcherView v = motion_matcher_view(bounds[i], instance.node_state(nodes[i].node));
    if (v.rig != nullptr) all[nodes[i].name] = entry_json(v, state);
  }
  return all;
}

// "motion_matchers": {"<name>": {"clip", "clip_time_s", "frame", "placement": [x, z, facing_deg],
// "goal": [vx, vz, facing_deg], "predicted_1s": [x, z, facing_deg], "rejected_goals", "search":
// {...} when it searched in this update}}
// (positions in asset units; the search's fields as `sinew mm run --trace`).
void trace(const Instance& instance, nlohmann::ordered_json& line) {
  if (motion_matchers_nodes(instance.definition()).empty()) return;
  line["motion_matchers"] = all_json(instance, false);
}

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kBox;
  out.label = "motion matcher " + quoted(motion_matchers_nodes(def)[index].name);
}

std::size_t state_bytes(const Binding& binding, std::uint32_t index) {
  return motion_matcher_state_bytes(motion_matchers_bound(binding)[index]);
}

}  // namespace

extern const KindRow kMotionMatchersKind = {
    NodeKind::kMotionMatchers, "motion_matchers", "motion matcher", "motion_matchers", "motion_matchers", 2,
    "'motion_matchers' needs \"version\": 2", false,
    &kMotionMatchersOps,
    load_detail::read_motion_matchers,
    check_counts, item_count, item_name, check_items, nullptr, nullptr, expand,
    bind, nullptr, trace, sketch, nullptr, state_bytes};

}  // namespace detail

nlohmann::ordered_json motion_matchers_state_json(const Instance& instance) { return detail::all_json(instance, true); }

}  // namespace sinew::graph
