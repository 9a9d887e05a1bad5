// The GraphBuilder and helpers for what every kind shares (parameters, the asset, clip settings,
// masks, weights); each kind's own builder functions are in its folder, src/graph/nodes/<kind>/.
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

GraphBuilder& GraphBuilder::parameter(std::string name, ParamType type, double default_value) {
  desc_.parameters.push_back({std::move(name), type, default_value});
  return *this;
}

GraphBuilder& GraphBuilder::asset(std::string path) {
  desc_.asset = std::move(path);
  return *this;
}

GraphBuilder& GraphBuilder::clips_from(std::string path, std::string retarget) {
  desc_.clip_files.push_back({std::move(path), std::move(retarget), {}});
  return *this;
}

GraphBuilder& GraphBuilder::root(MotionDesc motion) {
  desc_.root = std::move(motion);
  return *this;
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

}  // namespace sinew::graph
