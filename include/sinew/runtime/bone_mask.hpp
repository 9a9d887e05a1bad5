// Bone masks: one weight in [0, 1] per joint, saying how much a layer (or any masked operation)
// acts on that joint. The rules are written in docs/pose-operations.md, "Bone masks".
#pragma once

#include <span>
#include <string>
#include <vector>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew {

// A mask built at bind time: joint_count weights, each in [0, 1], indexed like the skeleton.
struct BoneMask {
  std::vector<float> weights;
};

// One entry of an explicit mask: a joint by name and its weight in [0, 1].
struct JointWeight {
  std::string joint;
  float weight = 1.0f;
};

// How two masks combine, per joint (a, b the two weights).
enum class MaskCombine {
  kUnion,         // max(a, b)
  kIntersection,  // min(a, b)
  kSubtract,      // a * (1 - b)
  kMultiply,      // a * b
};

// Allocation-free forms on caller-owned spans (out.size() == parents.size()).
//
// Branch: joints in the subtree of `branch_root` (itself included) get
//   w(k) = min(1, (k + 1) / (blend_depth + 1)),  k = levels below branch_root (0 for the root),
// every other joint 0. blend_depth = 0 gives 1 on the whole branch; blend_depth = 2 gives 1/3 at
// the root, 2/3 at its children and 1 from the grandchildren on. Expects parents-first order.
void fill_branch_mask(std::span<const JointIndex> parents, JointIndex branch_root, int blend_depth,
                      std::span<float> out_weights);
// out[i] = combine(a[i], b[i]). `out` may alias `a` or `b`.
void combine_masks(std::span<const float> a, std::span<const float> b, MaskCombine how, std::span<float> out);

// Builders with validation; errors name the joint and the field ("bone mask: ..."):
// the branch root must exist, blend_depth must be >= 0.
Result<BoneMask> make_branch_mask(const Skeleton& skeleton, std::string_view branch_root, int blend_depth);
// Unlisted joints get `default_weight`. Each listed joint must exist, appear once, and have a
// finite weight in [0, 1].
Result<BoneMask> make_weight_list_mask(const Skeleton& skeleton, std::span<const JointWeight> entries,
                                       float default_weight = 0.0f);
// Both masks must have the skeleton's joint count (the error says which does not).
Result<BoneMask> combine_masks(const BoneMask& a, const BoneMask& b, MaskCombine how);

}  // namespace sinew
