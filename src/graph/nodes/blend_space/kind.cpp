// The blend space kind: "blend_spaces" entries, N clip samples over one or two parameters
// (docs/graph-format.md, "Blend spaces"): reading, checks, expansion, binding (bind.cpp), the
// trace's "blend_spaces" and the diagram's plot.
#include <utility>
#include <cmath>
#include <string>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph {

// The C++ builder's functions for the kind (sinew/graph/desc.hpp).
MotionDesc blend_space_motion(std::string blend_space) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kBlendSpace;
  m.name = std::move(blend_space);
  return m;
}

BlendSpaceDesc& GraphBuilder::blend_space(std::string name, std::vector<std::string> parameters) {
  BlendSpaceDesc& b = desc_.blend_spaces.emplace_back();
  b.name = std::move(name);
  b.parameters = std::move(parameters);
  return b;
}

BlendSampleDesc& add_sample(BlendSpaceDesc& space, MotionDesc clip, std::vector<double> position) {
  BlendSampleDesc& s = space.samples.emplace_back();
  s.motion = std::move(clip);
  for (const double v : position) s.position.push_back({AxisValueDesc::Source::kValue, v});
  return s;
}

namespace load_detail {
namespace {

AxisValueDesc read_axis_value(const json& v, const std::string& path) {
  if (v.is_number()) return {AxisValueDesc::Source::kValue, v.get<double>()};
  if (v.is_string()) {
    const std::string name = v.get<std::string>();
    for (const auto& [spelling, source] :
         {std::pair{"speed", AxisValueDesc::Source::kSpeed}, std::pair{"velocity_x", AxisValueDesc::Source::kVelocityX},
          std::pair{"velocity_z", AxisValueDesc::Source::kVelocityZ},
          std::pair{"turn_rate", AxisValueDesc::Source::kTurnRate}}) {
      if (name == spelling) return {source, 0.0};
    }
    fail(path, "unknown value '" + name + "' (expected a number, 'speed', 'velocity_x', 'velocity_z' or 'turn_rate')");
  }
  fail(path, std::string("expected a number or 'speed', 'velocity_x', 'velocity_z', 'turn_rate', got ") + json_type(v));
}

BlendSampleDesc read_sample(const json& j, const std::string& path) {
  const Object o(j, path, {"clip", "mode", "speed", "start_time", "position"});
  BlendSampleDesc sample;
  if (!o.has("clip")) fail(path, "missing key 'clip' (a blend space sample plays a clip)");
  sample.motion = read_motion(o);
  const json& position = o.get("position");
  if (position.is_array()) {
    if (position.size() > 2) fail(o.at("position"), "expected one value per parameter (at most two)");
    for (std::size_t a = 0; a < position.size(); ++a) {
      sample.position.push_back(read_axis_value(position[a], o.at("position") + "/" + std::to_string(a)));
    }
  } else {
    sample.position.push_back(read_axis_value(position, o.at("position")));
  }
  return sample;
}

BlendSpaceDesc read_blend_space(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "parameters", "samples", "sync", "smoothing", "speed"});
  BlendSpaceDesc b;
  b.name = o.string("name");
  const json& params = o.get("parameters");
  if (!params.is_array()) fail(o.at("parameters"), std::string("expected an array of parameter names, got ") + json_type(params));
  if (params.size() > 2) fail(o.at("parameters"), "a blend space has one parameter (1D) or two (2D)");
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (!params[i].is_string()) fail(o.at("parameters") + "/" + std::to_string(i), "expected a parameter name");
    b.parameters.push_back(params[i].get<std::string>());
  }
  const json& samples = o.array_or_empty("samples");
  if (samples.size() > kMaxBlendSpaceSamples) {
    fail(o.at("samples"), "more than " + std::to_string(kMaxBlendSpaceSamples) + " samples");
  }
  for (std::size_t i = 0; i < samples.size(); ++i) b.samples.push_back(read_sample(samples[i], o.at("samples") + "/" + std::to_string(i)));
  b.sync = o.boolean_or("sync", true);
  b.smoothing_s = o.number_or("smoothing", 0.0);
  b.speed = o.number_or("speed", 1.0);
  return b;
}

}  // namespace

void read_blend_spaces(const Object& graph, GraphDesc& out) {
  read_items(graph, "blend_spaces", kMaxBlendSpaces, "blend spaces", out.blend_spaces, read_blend_space);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kBlendSpaceOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (desc.blend_spaces.size() > kMaxBlendSpaces) {
    fail("/blend_spaces", "the graph declares more than " + std::to_string(kMaxBlendSpaces) + " blend spaces");
  }
}
std::size_t item_count(const GraphDesc& desc) { return desc.blend_spaces.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.blend_spaces[i].name; }

void check_space(Compiler& c, std::size_t b) {
  const GraphDesc& desc = c.desc();
  const ParamNames& names = c.params();
  const BlendSpaceDesc& space = desc.blend_spaces[b];
  const std::string path = "/blend_spaces/" + std::to_string(b);
  if (space.name.empty()) fail(path + "/name", "empty blend space name");
  if (c.find(NodeKind::kBlendSpace, space.name) != b) fail(path + "/name", "duplicate blend space " + quoted(space.name));
  if (space.parameters.empty() || space.parameters.size() > 2) {
    fail(path + "/parameters", "a blend space has one parameter (1D) or two (2D)");
  }
  for (std::size_t p = 0; p < space.parameters.size(); ++p) {
    check_number_parameter(desc, names, space.parameters[p], path + "/parameters/" + std::to_string(p), "blend space");
  }
  if (!std::isfinite(space.smoothing_s) || space.smoothing_s < 0.0) {
    fail(path + "/smoothing", "smoothing must be a number >= 0 (seconds)");
  }
  if (!(std::fabs(space.speed) <= kMaxPlaybackSpeed)) fail(path + "/speed", kPlaybackSpeedRange);
  const std::size_t minimum = space.parameters.size() == 2 ? 3 : 2;
  if (space.samples.size() < minimum) {
    fail(path + "/samples", "a " + std::to_string(space.parameters.size()) + "D blend space needs at least " +
                                std::to_string(minimum) + " samples");
  }
  if (space.samples.size() > kMaxBlendSpaceSamples) {
    fail(path + "/samples", "more than " + std::to_string(kMaxBlendSpaceSamples) + " samples");
  }
  for (std::size_t s = 0; s < space.samples.size(); ++s) {
    const BlendSampleDesc& sample = space.samples[s];
    const std::string spath = path + "/samples/" + std::to_string(s);
    if (sample.motion.kind != MotionDesc::Kind::kClip) fail(spath, "a blend space sample plays a clip");
    if (sample.motion.name.empty()) fail(spath + "/clip", "empty name");
    if (!sample.motion.sync_group.empty()) {
      fail(spath + "/sync_group", "blend space samples sync within their space, not in a named sync group");
    }
    check_clip_playback(sample.motion, spath);
    if (space.sync && sample.motion.mode != PlayMode::kLoop) {
      fail(spath + "/mode", "samples of a synced blend space loop (set \"sync\": false to play them otherwise)");
    }
    if (space.sync && !(sample.motion.speed > 0.0)) {
      fail(spath + "/speed", "samples of a synced blend space need a speed > 0 (the space's own speed may be negative)");
    }
    if (sample.position.size() != space.parameters.size()) {
      fail(spath + "/position", "expected " + std::to_string(space.parameters.size()) + " value(s), one per parameter");
    }
    for (std::size_t a = 0; a < sample.position.size(); ++a) {
      if (sample.position[a].source == AxisValueDesc::Source::kValue && !std::isfinite(sample.position[a].value)) {
        fail(spath + "/position/" + std::to_string(a), "position must be finite");
      }
    }
  }
}

void check_items(Compiler& c) {
  for (std::size_t b = 0; b < c.desc().blend_spaces.size(); ++b) check_space(c, b);
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t b = *c.find(NodeKind::kBlendSpace, m.name);
  const BlendSpaceDesc& desc = c.desc().blend_spaces[b];
  const std::string base = "/blend_spaces/" + std::to_string(b);
  BlendSpaceNode space;
  space.name = desc.name;
  space.json_path = base;
  space.axis_count = static_cast<std::uint32_t>(desc.parameters.size());
  for (std::size_t a = 0; a < desc.parameters.size(); ++a) space.parameters[a] = *c.definition().find_parameter(desc.parameters[a]);
  space.first_sample = static_cast<std::uint32_t>(c.out().blend_space_samples_.size());
  space.sample_count = static_cast<std::uint32_t>(desc.samples.size());
  space.sync = desc.sync;
  space.smoothing_s = desc.smoothing_s;
  space.speed = desc.speed;
  const auto space_index = static_cast<std::uint32_t>(c.out().blend_spaces_.size());
  c.out().blend_spaces_.push_back(std::move(space));
  const NodeIndex node = c.add_node(NodeKind::kBlendSpace, space_index, path);
  c.out().blend_space_samples_.resize(c.out().blend_space_samples_.size() + desc.samples.size());
  for (std::size_t s = 0; s < desc.samples.size(); ++s) {
    const std::string spath = base + "/samples/" + std::to_string(s);
    BlendSampleNode sample;
    sample.clip_node = c.expand(desc.samples[s].motion, spath);
    sample.position = desc.samples[s].position;
    sample.json_path = spath;
    c.out().blend_space_samples_[c.out().blend_spaces_[space_index].first_sample + s] = std::move(sample);
  }
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) { return BindSteps::blend_spaces(b); }

void trace(const Instance& instance, nlohmann::ordered_json& line) {
  const Definition& def = instance.definition();
  if (!def.blend_spaces().empty()) {
    nlohmann::ordered_json spaces = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < def.blend_spaces().size(); ++i) {
      const BlendSpaceNode& space = def.blend_spaces()[i];
      nlohmann::ordered_json entry;
      entry["name"] = space.name;
      nlohmann::ordered_json input = nlohmann::ordered_json::array();
      for (std::uint32_t a = 0; a < space.axis_count; ++a) input.push_back(instance.blend_space(i).input[a]);
      entry["input"] = std::move(input);
      nlohmann::ordered_json weights = nlohmann::ordered_json::array();
      for (const float w : instance.blend_space_weights(i)) weights.push_back(shortest_double(w));
      entry["weights"] = std::move(weights);
      if (space.sync) entry["phase"] = instance.blend_space(i).phase;
      spaces.push_back(std::move(entry));
    }
    line["blend_spaces"] = std::move(spaces);
  }
}

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  const BlendSpaceNode& space = def.blend_spaces()[index];
  out.shape = space.axis_count == 2 ? NodeSketch::Shape::kPlot2D : NodeSketch::Shape::kPlot1D;
  out.label = "blend space '" + space.name + "'";
}

}  // namespace

extern const KindRow kBlendSpaceKind = {
    NodeKind::kBlendSpace, "blend_space", "blend space", "blend space", "blend_spaces", 2,
    "blend spaces need \"version\": 2", false, &kBlendSpaceOps,
    load_detail::read_blend_spaces,
    check_counts, item_count, item_name, check_items, nullptr, nullptr, expand,
    bind, nullptr, trace, sketch, nullptr, nullptr};

}  // namespace detail
}  // namespace sinew::graph
