#include "sinew/runtime/bone_mask.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sinew {

void fill_branch_mask(std::span<const JointIndex> parents, JointIndex branch_root, int blend_depth,
                      std::span<float> out_weights) {
  assert(parents.size() == out_weights.size());
  assert(branch_root >= 0 && static_cast<std::size_t>(branch_root) < parents.size());
  assert(blend_depth >= 0);
  // Parents-first order: one forward pass, each joint's level from its parent's. Levels are kept
  // in the output as (k + 1) until the end; 0 = outside the branch.
  const std::size_t n = parents.size();
  for (std::size_t i = 0; i < n; ++i) {
    const JointIndex p = parents[i];
    if (static_cast<std::ptrdiff_t>(i) == branch_root) {
      out_weights[i] = 1.0f;
    } else if (p != kNoJoint && p >= branch_root && out_weights[static_cast<std::size_t>(p)] > 0.0f) {
      out_weights[i] = out_weights[static_cast<std::size_t>(p)] + 1.0f;
    } else {
      out_weights[i] = 0.0f;
    }
  }
  const float denom = static_cast<float>(blend_depth) + 1.0f;
  for (float& w : out_weights) w = std::min(1.0f, w / denom);
}

void combine_masks(std::span<const float> a, std::span<const float> b, MaskCombine how, std::span<float> out) {
  assert(a.size() == b.size() && a.size() == out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float x = a[i], y = b[i];
    switch (how) {
      case MaskCombine::kUnion: out[i] = std::max(x, y); break;
      case MaskCombine::kIntersection: out[i] = std::min(x, y); break;
      case MaskCombine::kSubtract: out[i] = x * (1.0f - y); break;
      case MaskCombine::kMultiply: out[i] = x * y; break;
    }
  }
}

Result<BoneMask> make_branch_mask(const Skeleton& skeleton, std::string_view branch_root, int blend_depth) {
  const JointIndex root = skeleton.find(branch_root);
  if (root == kNoJoint)
    return Error{"bone mask: branch root joint '" + std::string(branch_root) + "' not found in the skeleton"};
  if (blend_depth < 0)
    return Error{"bone mask: blend_depth of branch '" + std::string(branch_root) + "' is " +
                 std::to_string(blend_depth) + ", must be >= 0"};
  BoneMask mask;
  mask.weights.resize(skeleton.joint_count());
  fill_branch_mask(skeleton.parents(), root, blend_depth, mask.weights);
  return mask;
}

Result<BoneMask> make_weight_list_mask(const Skeleton& skeleton, std::span<const JointWeight> entries,
                                       float default_weight) {
  if (!(default_weight >= 0.0f && default_weight <= 1.0f))
    return Error{"bone mask: default weight " + std::to_string(default_weight) + " outside [0, 1]"};
  BoneMask mask;
  mask.weights.assign(skeleton.joint_count(), default_weight);
  std::vector<bool> listed(skeleton.joint_count(), false);
  for (const JointWeight& e : entries) {
    const JointIndex j = skeleton.find(e.joint);
    if (j == kNoJoint) return Error{"bone mask: joint '" + e.joint + "' not found in the skeleton"};
    if (!(std::isfinite(e.weight) && e.weight >= 0.0f && e.weight <= 1.0f))
      return Error{"bone mask: weight " + std::to_string(e.weight) + " of joint '" + e.joint + "' outside [0, 1]"};
    const auto idx = static_cast<std::size_t>(j);
    if (listed[idx]) return Error{"bone mask: joint '" + e.joint + "' listed twice"};
    listed[idx] = true;
    mask.weights[idx] = e.weight;
  }
  return mask;
}

Result<BoneMask> combine_masks(const BoneMask& a, const BoneMask& b, MaskCombine how) {
  if (a.weights.size() != b.weights.size())
    return Error{"bone mask: cannot combine a mask of " + std::to_string(a.weights.size()) + " joints with one of " +
                 std::to_string(b.weights.size())};
  BoneMask out;
  out.weights.resize(a.weights.size());
  combine_masks(a.weights, b.weights, how, out.weights);
  return out;
}

}  // namespace sinew
