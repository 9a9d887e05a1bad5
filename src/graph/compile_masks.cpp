// Compiling the parts shared by the kinds that apply a pose over another (layers, additives):
// bone masks (named ones first, in file order, then inline ones in the order the kinds' checks
// meet them) and weights (docs/graph-format.md, "Bone masks").
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>

#include "compiler.hpp"
#include "number_text.hpp"
#include "sinew/graph/curves.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph::detail {
namespace {

void check_mask(Compiler& c, const MaskDesc& mask, const std::string& path) {
  if (mask.branch.empty() && mask.joints.empty() && mask.curves.empty()) {
    fail(path, "a mask needs a 'branch', 'joints', 'curves' or more of them");
  }
  if (mask.curves.size() > kMaxMaskCurves) fail(path + "/curves", "more than " + std::to_string(kMaxMaskCurves) + " curves");
  for (const MaskCurveDesc& curve : mask.curves) {
    const std::string cpath = path + "/curves/" + pointer_token(curve.name);
    if (curve.name.empty()) fail(cpath, "empty curve name");
    if (!std::isfinite(curve.weight) || curve.weight < 0.0 || curve.weight > 1.0) fail(cpath, "mask weight must be a number in [0, 1]");
    c.curve(curve.name, cpath, false);
  }
  if (mask.blend_depth < 0) fail(path + "/blend_depth", "blend depth must be a whole number >= 0");
  if (mask.branch.empty() && mask.blend_depth != 0) fail(path + "/blend_depth", "blend depth applies to a branch");
  if (mask.joints.size() > kMaxMaskJoints) fail(path + "/joints", "more than " + std::to_string(kMaxMaskJoints) + " joints");
  std::unordered_map<std::string_view, std::size_t> seen;
  for (std::size_t j = 0; j < mask.joints.size(); ++j) {
    const std::string jpath = path + "/joints/" + std::to_string(j);
    const MaskJointDesc& joint = mask.joints[j];
    if (joint.joint.empty()) fail(jpath + "/joint", "empty joint name");
    if (!seen.emplace(joint.joint, j).second) fail(jpath + "/joint", "joint " + quoted(joint.joint) + " listed twice");
    if (!std::isfinite(joint.weight) || joint.weight < 0.0 || joint.weight > 1.0) {
      fail(jpath + "/weight", "mask weight must be a number in [0, 1]");
    }
  }
}

}  // namespace

void check_named_masks(Compiler& c) {
  const GraphDesc& desc = c.desc();
  const NameIndex mask_names(desc.masks);
  for (std::size_t m = 0; m < desc.masks.size(); ++m) {
    const MaskDesc& mask = desc.masks[m];
    const std::string path = "/masks/" + std::to_string(m);
    if (mask.name.empty()) fail(path + "/name", "empty mask name");
    if (mask_names.find(mask.name) != m) fail(path + "/name", "duplicate mask " + quoted(mask.name));
    check_mask(c, mask, path);
    c.out().masks_.push_back({path, mask});
  }
}

std::uint32_t resolve_mask(Compiler& c, const MaskRefDesc& ref, const std::string& path) {
  switch (ref.kind) {
    case MaskRefDesc::Kind::kNone: return kNoMask;
    case MaskRefDesc::Kind::kNamed: {
      // Named masks are the first entries of masks_, in file order.
      const auto found = c.find_mask(ref.name);
      if (!found) fail(path, "unknown mask " + quoted(ref.name));
      return *found;
    }
    case MaskRefDesc::Kind::kInline:
      check_mask(c, ref.mask, path);
      c.out().masks_.push_back({path, ref.mask});
      return static_cast<std::uint32_t>(c.out().masks_.size() - 1);
  }
  return kNoMask;
}

NodeWeight check_weight(const GraphDesc& desc, const ParamNames& names, const WeightDesc& weight,
                        const std::string& path, const char* what) {
  if (!weight.parameter.empty()) {
    check_number_parameter(desc, names, weight.parameter, path, what);
    return {*names.find(weight.parameter), 0.0};
  }
  if (!std::isfinite(weight.value)) fail(path, "weight must be finite");
  return {kNoParam, weight.value};
}

}  // namespace sinew::graph::detail
