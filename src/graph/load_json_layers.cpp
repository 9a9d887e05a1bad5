// JSON -> GraphDesc, version 2 layer parts: "masks", "layers", "additives" (docs/graph-format.md,
// "Layers", "Bone masks", "Additive"). Shape errors only; meaning is compile()'s.
#include <string>

#include "load_json_support.hpp"
#include "sinew/graph/limits.hpp"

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
}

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
  read_mask_keys(Object(v, o.at("mask"), {"branch", "blend_depth", "joints"}), ref.mask);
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

LayerEntryDesc read_layer_entry(const json& j, const std::string& path) {
  const Object o(j, path, {"motion", "weight", "mask", "rotation_space", "root_motion"});
  LayerEntryDesc e;
  e.motion = read_motion_object(o.get("motion"), o.at("motion"));
  e.weight = read_weight(o);
  e.mask = read_mask_ref(o);
  e.rotation_space = read_space(o, "rotation_space");
  e.root_motion = o.boolean_or("root_motion", false);
  return e;
}

AdditiveReferenceDesc read_reference(const Object& o) {
  AdditiveReferenceDesc r;
  if (!o.has("reference")) return r;
  const json& v = o.get("reference");
  if (v.is_object()) {
    const Object ref(v, o.at("reference"), {"clip", "time"});
    r.kind = AdditiveReferenceDesc::Kind::kClipFrame;
    r.clip = ref.string("clip");
    r.time_s = ref.number_or("time", 0.0);
    return r;
  }
  r.kind = o.choice<AdditiveReferenceDesc::Kind>(
      "reference", {{"first_frame", AdditiveReferenceDesc::Kind::kFirstFrame}, {"rest", AdditiveReferenceDesc::Kind::kRest}},
      AdditiveReferenceDesc::Kind::kFirstFrame);
  return r;
}

}  // namespace

MaskDesc read_mask(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "branch", "blend_depth", "joints"});
  MaskDesc mask;
  mask.name = o.string("name");
  read_mask_keys(o, mask);
  return mask;
}

LayerDesc read_layer(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "base", "layers"});
  LayerDesc layer;
  layer.name = o.string("name");
  layer.base = read_motion_object(o.get("base"), o.at("base"));
  const json& entries = o.array_or_empty("layers");
  if (entries.size() > kMaxLayersPerNode) {
    fail(o.at("layers"), "more than " + std::to_string(kMaxLayersPerNode) + " layers");
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    layer.layers.push_back(read_layer_entry(entries[i], o.at("layers") + "/" + std::to_string(i)));
  }
  return layer;
}

AdditiveDesc read_additive(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "base", "clip", "mode", "speed", "start_time", "reference", "rotation_space", "weight", "mask"});
  AdditiveDesc add;
  add.name = o.string("name");
  add.base = read_motion_object(o.get("base"), o.at("base"));
  if (!o.has("clip")) fail(path, "missing key 'clip' (an additive plays a clip)");
  add.clip = read_motion(o);
  add.reference = read_reference(o);
  add.rotation_space = read_space(o, "rotation_space");
  add.weight = read_weight(o);
  add.mask = read_mask_ref(o);
  return add;
}

}  // namespace sinew::graph::load_detail
