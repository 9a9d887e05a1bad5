#include "sinew/runtime/layered_blend.hpp"

#include <algorithm>
#include <cassert>

#include "rotation_math.hpp"

namespace sinew {
namespace {

using rotation::inverse;
using rotation::nlerp_short;
using rotation::normalized;

float joint_weight(const PoseLayer& layer, std::size_t i) {
  const float w = layer.mask.empty() ? layer.weight : layer.weight * layer.mask[i];
  return std::clamp(w, 0.0f, 1.0f);
}

void blend_layer_local(const PoseLayer& layer, std::span<Transform> out) {
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float w = joint_weight(layer, i);
    if (w <= 0.0f) continue;
    const Transform& l = layer.local[i];
    Transform& o = out[i];
    o.translation += (l.translation - o.translation) * w;
    o.scale += (l.scale - o.scale) * w;
    o.rotation = nlerp_short(o.rotation, l.rotation, w);
  }
}

// Model-space rotations, rotation only (scale ignored): M[i] = M[parent] * q[i], identity above
// the roots (only relative orientations matter: base and layer share the root frame).
//
// For each joint, in parents-first order:
//   P_new   = new model rotation of the parent (identity for a root)
//   R_keep  = P_new * q_out[i]           (the joint's model rotation if it kept its local one)
//   R_layer = layer model rotation
//   R_new   = nlerp_short(R_keep, R_layer, w)
//   q_out[i] = P_new^-1 * R_new
// A joint with w = 0 keeps its local rotation; with w = 1 it takes R_layer exactly.
void blend_layer_model(std::span<const JointIndex> parents, const PoseLayer& layer, std::span<Transform> out,
                       std::span<glm::quat> layer_model, std::span<glm::quat> out_model) {
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) {
    const JointIndex p = parents[i];
    const glm::quat parent_layer = p == kNoJoint ? rotation::kIdentity : layer_model[static_cast<std::size_t>(p)];
    layer_model[i] = normalized(parent_layer * layer.local[i].rotation);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const JointIndex p = parents[i];
    const glm::quat parent_new = p == kNoJoint ? rotation::kIdentity : out_model[static_cast<std::size_t>(p)];
    const float w = joint_weight(layer, i);
    Transform& o = out[i];
    const glm::quat keep = parent_new * o.rotation;
    if (w <= 0.0f) {
      out_model[i] = keep;
      continue;
    }
    const Transform& l = layer.local[i];
    o.translation += (l.translation - o.translation) * w;
    o.scale += (l.scale - o.scale) * w;
    const glm::quat model_new = nlerp_short(keep, layer_model[i], w);
    out_model[i] = model_new;
    o.rotation = normalized(inverse(parent_new) * model_new);
  }
}

}  // namespace

void layered_blend(std::span<const JointIndex> parents, std::span<const Transform> base,
                   std::span<const PoseLayer> layers, std::span<Transform> out, std::span<glm::quat> scratch) {
  const std::size_t n = out.size();
  assert(base.size() == n && parents.size() == n);
  if (base.data() != out.data()) std::copy(base.begin(), base.end(), out.begin());
  for (const PoseLayer& layer : layers) {
    assert(layer.local.size() == n && (layer.mask.empty() || layer.mask.size() == n));
    if (layer.rotation_space == LayerRotationSpace::kLocal) {
      blend_layer_local(layer, out);
    } else {
      assert(scratch.size() >= layered_blend_scratch_size(n));
      blend_layer_model(parents, layer, out, scratch.first(n), scratch.subspan(n, n));
    }
  }
}

}  // namespace sinew
