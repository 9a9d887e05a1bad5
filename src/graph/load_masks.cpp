// JSON readers shared by the kinds that apply a pose over another (layers, additives): bone masks
// ("masks" and inline ones), weights, rotation spaces (docs/graph-format.md, "Bone masks").
#include <string>

#include "load_json_support.hpp"

namespace sinew::graph::load_detail {

namespace {

void read_mask_keys(const Object& o, MaskDesc& mask) {
  mask.branch = o.string_or("branch", "");
  mask.blend_depth = o.integer_or("blend_depth", 0);
  const json& joints = o.array_or_empty("joints");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Object entry(joints[i], o.at("joints") + "/" + std::to_string(i), {"joint", "weight"});
    mask.joints.push_back({entry.string("joint"), entry.number_or("weight", 1.0)});
  }
  if (!o.has("curves")) return;
  const json& curves = o.get("curves");
  if (!curves.is_object()) fail(o.at("curves"), std::string("expected an object of curve weights, {\"Angry\": 1}, got ") + json_type(curves));
  if (curves.size() > kMaxMaskCurves) fail(o.at("curves"), "more than " + std::to_string(kMaxMaskCurves) + " curves");
  for (const auto& [name, weight] : curves.items()) {
    if (!weight.is_number()) fail(o.at("curves") + "/" + detail::pointer_token(name), std::string("expected a weight in [0, 1], got ") + json_type(weight));
    mask.curves.push_back({name, weight.get<double>()});
  }
}

}  // namespace

// A mask's name, or a mask given inline (an object without a name).
MaskRefDesc read_mask_ref(const Object& o) {
  MaskRefDesc ref;
  if (!o.has("mask")) return ref;
  const json& v = o.get("mask");
  if (v.is_string()) {
    ref.kind = MaskRefDesc::Kind::kNamed;
    ref.name = v.get<std::string>();
    return ref;
  }
  if (!v.is_object()) fail(o.at("mask"), std::string("expected a mask name or a mask object, got ") + json_type(v));
  ref.kind = MaskRefDesc::Kind::kInline;
  read_mask_keys(Object(v, o.at("mask"), {"branch", "blend_depth", "joints", "curves"}), ref.mask);
  return ref;
}

// A number, or the name of a float/int parameter; 1 when absent.
WeightDesc read_weight(const Object& o) {
  WeightDesc w;
  if (!o.has("weight")) return w;
  const json& v = o.get("weight");
  if (v.is_number()) {
    w.value = v.get<double>();
  } else if (v.is_string()) {
    w.parameter = v.get<std::string>();
    if (w.parameter.empty()) fail(o.at("weight"), "empty parameter name");
  } else {
    fail(o.at("weight"), std::string("expected a number or a parameter name, got ") + json_type(v));
  }
  return w;
}

LayerSpace read_space(const Object& o, const char* key) {
  return o.choice<LayerSpace>(key, {{"local", LayerSpace::kLocal}, {"model", LayerSpace::kModel}}, LayerSpace::kLocal);
}

MaskDesc read_mask(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "branch", "blend_depth", "joints", "curves"});
  MaskDesc mask;
  mask.name = o.string("name");
  read_mask_keys(o, mask);
  return mask;
}

}  // namespace sinew::graph::load_detail
