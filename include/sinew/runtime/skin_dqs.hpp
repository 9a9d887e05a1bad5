// Dual-quaternion skinning (Kavan, Collins, Zara, O'Sullivan 2008): the rigid part of each
// skinning matrix as a unit dual quaternion, blended per vertex, so a twist or a bend keeps the
// limb's volume where linear blend skinning collapses it. The rule, term by term, is in
// docs/render.md, "Dual-quaternion skinning".
#pragma once

#include <cstdint>
#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/mesh.hpp"

namespace sinew {

// How a skinned mesh's vertices follow the palette.
enum class SkinningMethod : std::uint8_t {
  kLinear,          // linear blend skinning: the weighted sum of the palette matrices
  kDualQuaternion,  // the weighted, sign-aligned, normalised sum of their rigid parts
};

// One skinning matrix M = [A | t] split as M v = R (S v) + t: `real` + eps `dual` is the unit dual
// quaternion of the rigid motion (R, t) (dual = 0.5 * (0, t) * real), `stretch` = S = R^T A the
// joint's scale and shear in bind space (symmetric; exactly the identity when `rigid`). R is the
// orthogonal polar factor of A, negated when det A < 0 (S then carries the reflection).
struct DualQuatJoint {
  glm::quat real{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat dual{0.0f, 0.0f, 0.0f, 0.0f};
  glm::mat3 stretch{1.0f};
  bool rigid = true;  // A^T A equals the identity within kRigidTolerance: S is not applied
};

// The largest |(A^T A - I)_ij| for which a skinning matrix counts as rigid (no scale or shear).
inline constexpr float kDualQuatRigidTolerance = 1e-4f;

// out[k] from palette[k] for every k (out.size() >= palette.size()). O(joints); no allocation.
void compute_dual_quat_palette(std::span<const glm::mat4> palette, std::span<DualQuatJoint> out);

// Dual-quaternion skinning on the CPU over any number of influence sets (docs/render.md):
// weights as stored, the dual quaternions sign-aligned to the vertex's first influence of
// non-zero weight, blended, normalised by the real part's length; scaled joints' stretch applied
// first as in linear skinning (weights divided by their sum). A vertex without weight keeps its
// bind position and normal. `out_normals` may be empty; normals are renormalised.
void skin_vertices_dqs(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                       std::span<const InfluenceSet> sets, std::span<const DualQuatJoint> palette,
                       std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals);

}  // namespace sinew
