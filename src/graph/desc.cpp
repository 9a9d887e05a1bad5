#include "sinew/graph/desc.hpp"

#include <utility>

namespace sinew::graph {

const char* param_type_name(ParamType type) {
  switch (type) {
    case ParamType::kFloat: return "float";
    case ParamType::kInt: return "int";
    case ParamType::kBool: return "bool";
    case ParamType::kTrigger: return "trigger";
    case ParamType::kVec3: return "vec3";
  }
  return "float";
}

MotionDesc clip_motion(std::string clip, PlayMode mode, double speed, double start_time_s) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kClip;
  m.name = std::move(clip);
  m.mode = mode;
  m.speed = speed;
  m.start_time_s = start_time_s;
  return m;
}

MotionDesc blend_motion(std::string blend) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kBlend;
  m.name = std::move(blend);
  return m;
}

MotionDesc machine_motion(std::string machine) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kMachine;
  m.name = std::move(machine);
  return m;
}

MotionDesc blend_space_motion(std::string blend_space) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kBlendSpace;
  m.name = std::move(blend_space);
  return m;
}

MotionDesc layer_motion(std::string layer) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kLayer;
  m.name = std::move(layer);
  return m;
}

MotionDesc additive_motion(std::string additive) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kAdditive;
  m.name = std::move(additive);
  return m;
}

GraphBuilder& GraphBuilder::parameter(std::string name, ParamType type, double default_value) {
  desc_.parameters.push_back({std::move(name), type, default_value});
  return *this;
}

GraphBuilder& GraphBuilder::asset(std::string path) {
  desc_.asset = std::move(path);
  return *this;
}

GraphBuilder& GraphBuilder::clips_from(std::string path) {
  desc_.clip_files.push_back(std::move(path));
  return *this;
}

GraphBuilder& GraphBuilder::root(MotionDesc motion) {
  desc_.root = std::move(motion);
  return *this;
}

BlendDesc& GraphBuilder::blend(std::string name, std::string parameter, double min, double max,
                               MotionDesc from, MotionDesc to) {
  desc_.blends.push_back(
      {std::move(name), std::move(parameter), min, max, std::move(from), std::move(to)});
  return desc_.blends.back();
}

MachineDesc& GraphBuilder::machine(std::string name) {
  MachineDesc& m = desc_.machines.emplace_back();
  m.name = std::move(name);
  return m;
}

BlendSpaceDesc& GraphBuilder::blend_space(std::string name, std::vector<std::string> parameters) {
  BlendSpaceDesc& b = desc_.blend_spaces.emplace_back();
  b.name = std::move(name);
  b.parameters = std::move(parameters);
  return b;
}

ClipSettingsDesc& GraphBuilder::clip_settings(std::string clip) {
  ClipSettingsDesc& c = desc_.clip_settings.emplace_back();
  c.clip = std::move(clip);
  return c;
}

MaskDesc& GraphBuilder::mask(std::string name, std::string branch, int blend_depth) {
  MaskDesc& m = desc_.masks.emplace_back();
  m.name = std::move(name);
  m.branch = std::move(branch);
  m.blend_depth = blend_depth;
  return m;
}

LayerDesc& GraphBuilder::layer(std::string name, MotionDesc base) {
  LayerDesc& l = desc_.layers.emplace_back();
  l.name = std::move(name);
  l.base = std::move(base);
  return l;
}

AdditiveDesc& GraphBuilder::additive(std::string name, MotionDesc base, MotionDesc clip, WeightDesc weight) {
  AdditiveDesc& a = desc_.additives.emplace_back();
  a.name = std::move(name);
  a.base = std::move(base);
  a.clip = std::move(clip);
  a.weight = std::move(weight);
  return a;
}

LayerEntryDesc& add_layer(LayerDesc& layer, MotionDesc motion, WeightDesc weight, LayerSpace rotation_space) {
  LayerEntryDesc& e = layer.layers.emplace_back();
  e.motion = std::move(motion);
  e.weight = std::move(weight);
  e.rotation_space = rotation_space;
  return e;
}

MaskRefDesc named_mask(std::string name) {
  MaskRefDesc r;
  r.kind = MaskRefDesc::Kind::kNamed;
  r.name = std::move(name);
  return r;
}

MaskRefDesc inline_mask(MaskDesc mask) {
  MaskRefDesc r;
  r.kind = MaskRefDesc::Kind::kInline;
  r.mask = std::move(mask);
  return r;
}

WeightDesc weight_parameter(std::string parameter) { return {std::move(parameter), 0.0}; }
WeightDesc weight_value(double value) { return {{}, value}; }

BlendSampleDesc& add_sample(BlendSpaceDesc& space, MotionDesc clip, std::vector<double> position) {
  BlendSampleDesc& s = space.samples.emplace_back();
  s.motion = std::move(clip);
  for (const double v : position) s.position.push_back({AxisValueDesc::Source::kValue, v});
  return s;
}

StateDesc& add_state(MachineDesc& machine, std::string name, MotionDesc motion) {
  machine.states.push_back({std::move(name), std::move(motion)});
  return machine.states.back();
}

TransitionDesc& add_transition(MachineDesc& machine, std::string from, std::string to,
                               std::string condition, double duration_s) {
  TransitionDesc& t = machine.transitions.emplace_back();
  t.from.push_back(std::move(from));
  t.to = std::move(to);
  t.condition = std::move(condition);
  t.duration_s = duration_s;
  return t;
}

}  // namespace sinew::graph
