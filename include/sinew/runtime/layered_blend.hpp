// Layered blend: a base pose with layers over it, each with a weight and a bone mask; rotations
// blend in local space or, per layer, in model space. Formulas: docs/pose-operations.md,
// "Layered blend".
#pragma once

#include <span>

#include <glm/gtc/quaternion.hpp>

#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

enum class LayerRotationSpace {
  kLocal,  // rotations nlerp in parent space, like translations and scales
  kModel,  // rotations nlerp in model space: a fully weighted joint keeps the layer's model-space
           // orientation whatever its base-pose parents do (Unreal's mesh-space rotation blend)
};

// One layer: a local pose (parent space, skeleton order), its weight, and an optional per-joint
// mask (empty = 1 for every joint). The joint's weight is clamp(weight * mask[i], 0, 1).
struct PoseLayer {
  std::span<const Transform> local;
  float weight = 1.0f;
  std::span<const float> mask = {};
  LayerRotationSpace rotation_space = LayerRotationSpace::kLocal;
};

// Scratch quaternions layered_blend needs: 2 per joint when any layer blends in model space,
// else none.
inline std::size_t layered_blend_scratch_size(std::size_t joint_count) { return 2 * joint_count; }

// out = base, then each layer in order over the result so far. Translations and scales lerp in
// parent space; rotations nlerp (short way) in the layer's rotation space. `out` may alias `base`
// (not a layer). `scratch` holds layered_blend_scratch_size(n) quaternions (may be empty when no
// layer is kModel). Allocation-free.
void layered_blend(std::span<const JointIndex> parents, std::span<const Transform> base,
                   std::span<const PoseLayer> layers, std::span<Transform> out, std::span<glm::quat> scratch);

}  // namespace sinew
