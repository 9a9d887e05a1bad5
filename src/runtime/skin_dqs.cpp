#include "sinew/runtime/skin_dqs.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "simd4.hpp"

namespace sinew {
namespace {

// The orthogonal polar factor of a non-singular A by Higham's iteration X <- (X + X^-T) / 2, in
// double; it converges quadratically and is unique, so any method gives the same R.
glm::dmat3 orthogonal_polar_factor(const glm::dmat3& a) {
  glm::dmat3 x = a;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const glm::dmat3 next = 0.5 * (x + glm::transpose(glm::inverse(x)));
    double change = 0.0;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) change = std::max(change, std::abs(next[c][r] - x[c][r]));
    x = next;
    if (change < 1e-13) break;
  }
  return x;
}

DualQuatJoint dual_quat_joint(const glm::mat4& m) {
  DualQuatJoint out;
  const glm::dmat3 a{glm::mat3(m)};
  const glm::dvec3 t(m[3]);
  const glm::dmat3 ata = glm::transpose(a) * a;
  double off_identity = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) off_identity = std::max(off_identity, std::abs(ata[c][r] - (c == r ? 1.0 : 0.0)));
  const double det = glm::determinant(a);
  glm::dmat3 rotation(1.0);
  if (off_identity <= static_cast<double>(kDualQuatRigidTolerance) && det > 0.0) {
    rotation = orthogonal_polar_factor(a);  // A itself up to rounding; made exactly orthogonal
    out.rigid = true;
    out.stretch = glm::mat3(1.0f);
  } else {
    out.rigid = false;
    if (std::isfinite(det) && det != 0.0) {
      rotation = orthogonal_polar_factor(a);
      if (det < 0.0) rotation = -rotation;  // a reflection stays in the stretch
    }
    const glm::dmat3 stretch = glm::transpose(rotation) * a;
    out.stretch = glm::mat3(0.5 * (stretch + glm::transpose(stretch)));
  }
  const glm::dquat real = glm::normalize(glm::quat_cast(rotation));
  const glm::dquat dual = 0.5 * (glm::dquat(0.0, t.x, t.y, t.z) * real);
  out.real = glm::quat(real);
  out.dual = glm::quat(dual);
  return out;
}

// The blend (b, c) moves p as its normalisation (b, c) / |b| does (Kavan et al. 2008,
// algorithm 1), written with k = 2 / |b|^2 so that no square root is needed:
// p + k (b.xyz x (b.xyz x p + b.w p) + b.w c.xyz - c.w b.xyz + b.xyz x c.xyz).
struct BlendedMotion {
  glm::vec3 bv;
  float bw;
  float k;  // 2 / |b|^2
  glm::vec3 translation;
};

[[gnu::always_inline]] inline BlendedMotion blended_motion(const glm::vec4& b, const glm::vec4& c, float b_length2) {
  BlendedMotion m;
  m.bv = glm::vec3(b);
  m.bw = b.w;
  m.k = 2.0f / b_length2;
  const glm::vec3 cv(c);
  m.translation = m.k * (m.bw * cv - c.w * m.bv + glm::cross(m.bv, cv));
  return m;
}

[[gnu::always_inline]] inline glm::vec3 rotate(const BlendedMotion& m, const glm::vec3& p) {
  return p + m.k * glm::cross(m.bv, glm::cross(m.bv, p) + m.bw * p);
}

glm::vec4 as_vec4(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

}  // namespace

void compute_dual_quat_palette(std::span<const glm::mat4> palette, std::span<DualQuatJoint> out) {
  assert(out.size() >= palette.size());
  for (std::size_t k = 0; k < palette.size(); ++k) out[k] = dual_quat_joint(palette[k]);
}

namespace {

// The blend of one vertex over every influence set, any weights and joints (the general rule).
struct VertexBlend {
  glm::vec4 real{0.0f}, dual{0.0f};
  glm::mat3 stretch{0.0f};
  float weight_sum = 0.0f;
};

VertexBlend blend_any(std::span<const InfluenceSet> sets, std::size_t v, std::span<const DualQuatJoint> palette,
                      bool any_stretch) {
  VertexBlend b;
  glm::vec4 pivot(0.0f);
  bool have_pivot = false;
  for (const InfluenceSet& s : sets) {
    const glm::u16vec4 joints = s.joints[v];
    const glm::vec4 weights = s.weights[v];
    for (int c = 0; c < 4; ++c) {
      const float w = weights[c];
      if (w == 0.0f) continue;
      assert(joints[c] < palette.size());
      const DualQuatJoint& joint = palette[joints[c]];
      const glm::vec4 r = as_vec4(joint.real);
      if (!have_pivot) {
        pivot = r;
        have_pivot = true;
      }
      const float signed_w = glm::dot(pivot, r) < 0.0f ? -w : w;
      b.real += signed_w * r;
      b.dual += signed_w * as_vec4(joint.dual);
      if (any_stretch) {
        b.stretch += w * joint.stretch;
        b.weight_sum += w;
      }
    }
  }
  return b;
}

// -w when d < 0, else w (d = -0 keeps w, as the rule's "dot < 0" says), without a branch: the
// signs of real rigs' quaternion pairs are not predictable.
inline float signed_weight(float w, float d) {
  const std::uint32_t negative = static_cast<std::uint32_t>(d < 0.0f) << 31;
  return std::bit_cast<float>(std::bit_cast<std::uint32_t>(w) ^ negative);
}

}  // namespace

// Moves one vertex by the blend (real, dual) after `stretch` (when given); the rule's steps 5-7.
[[gnu::always_inline]] inline void move_vertex(const glm::vec4& real, const glm::vec4& dual, const glm::mat3* stretch, const glm::vec3& p_bind,
                        const glm::vec3* n_bind, glm::vec3& p_out, glm::vec3* n_out) {
  const float real_length2 = glm::dot(real, real);
  if (!(real_length2 > 0.0f)) {  // no weight, or weights that cancel: the bind pose
    p_out = p_bind;
    if (n_out != nullptr) *n_out = *n_bind;
    return;
  }
  glm::vec3 p = stretch != nullptr ? *stretch * p_bind : p_bind;
  const BlendedMotion motion = blended_motion(real, dual, real_length2);
  p_out = rotate(motion, p) + motion.translation;
  if (n_out != nullptr) {
    const glm::vec3 n = stretch != nullptr ? *stretch * *n_bind : *n_bind;
    const glm::vec3 rotated = rotate(motion, n);
    const float len = glm::length(rotated);
    *n_out = len > 0.0f ? rotated / len : *n_bind;
  }
}

void skin_vertices_dqs(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                       std::span<const InfluenceSet> sets, std::span<const DualQuatJoint> palette,
                       std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
  assert(out_positions.size() == positions.size());
  const bool with_normals = !out_normals.empty() && normals.size() == positions.size();
  const bool any_stretch = std::any_of(palette.begin(), palette.end(), [](const DualQuatJoint& j) { return !j.rigid; });
  const std::size_t joint_count = palette.size();
  const DualQuatJoint* joints_data = palette.data();
  const std::size_t vertex_count = positions.size();
  if (sets.size() == 1 && !any_stretch) {
    // The common case, one set of four and rigid joints: the first weight non-zero and every joint
    // in the palette take a path without branches on the data (the sign selects are bit masks).
    const glm::u16vec4* set_joints = sets[0].joints.data();
    const glm::vec4* set_weights = sets[0].weights.data();
    for (std::size_t v = 0; v < vertex_count; ++v) {
      const glm::u16vec4 j = set_joints[v];
      const glm::vec4 w = set_weights[v];
      glm::vec4 real, dual;
      if (w.x != 0.0f && j.x < joint_count && j.y < joint_count && j.z < joint_count && j.w < joint_count) {
        // Four lanes at a time: (x, y, z, w) of each real and dual part (GLM stores quaternions
        // x, y, z, w), the dot products summed across lanes.
        const simd::f4 q0 = simd::load(&joints_data[j.x].real.x);
        const simd::f4 q1 = simd::load(&joints_data[j.y].real.x);
        const simd::f4 q2 = simd::load(&joints_data[j.z].real.x);
        const simd::f4 q3 = simd::load(&joints_data[j.w].real.x);
        const simd::f4 d1 = q0 * q1, d2 = q0 * q2, d3 = q0 * q3;
        const float w1 = signed_weight(w.y, (d1[0] + d1[1]) + (d1[2] + d1[3]));
        const float w2 = signed_weight(w.z, (d2[0] + d2[1]) + (d2[2] + d2[3]));
        const float w3 = signed_weight(w.w, (d3[0] + d3[1]) + (d3[2] + d3[3]));
        const simd::f4 r = simd::splat(w.x) * q0 + simd::splat(w1) * q1 + simd::splat(w2) * q2 + simd::splat(w3) * q3;
        const simd::f4 d = simd::splat(w.x) * simd::load(&joints_data[j.x].dual.x) +
                           simd::splat(w1) * simd::load(&joints_data[j.y].dual.x) +
                           simd::splat(w2) * simd::load(&joints_data[j.z].dual.x) +
                           simd::splat(w3) * simd::load(&joints_data[j.w].dual.x);
        const float length2 = (r[0] * r[0] + r[1] * r[1]) + (r[2] * r[2] + r[3] * r[3]);
        if (length2 > 0.0f) {
          // The move of docs/render.md step 7 (k = 2 / |b|^2), lanes x, y, z (w unused).
          const simd::f4 k = simd::splat(2.0f / length2);
          const simd::f4 bw = simd::splat(r[3]);
          const auto cross = [](simd::f4 a, simd::f4 b) {
            return simd::shuffle<1, 2, 0, 3>(a) * simd::shuffle<2, 0, 1, 3>(b) -
                   simd::shuffle<2, 0, 1, 3>(a) * simd::shuffle<1, 2, 0, 3>(b);
          };
          const simd::f4 t = k * (bw * d - simd::splat(d[3]) * r + cross(r, d));
          const glm::vec3& pb = positions[v];
          const simd::f4 p{pb.x, pb.y, pb.z, 0.0f};
          const simd::f4 moved = p + k * cross(r, cross(r, p) + bw * p) + t;
          out_positions[v] = glm::vec3(moved[0], moved[1], moved[2]);
          if (with_normals) {
            const glm::vec3& nb = normals[v];
            const simd::f4 n{nb.x, nb.y, nb.z, 0.0f};
            const simd::f4 turned = n + k * cross(r, cross(r, n) + bw * n);
            const glm::vec3 rotated(turned[0], turned[1], turned[2]);
            const float len = glm::length(rotated);
            out_normals[v] = len > 0.0f ? rotated / len : nb;
          }
          continue;
        }
        real = glm::vec4(r[0], r[1], r[2], r[3]);
        dual = glm::vec4(d[0], d[1], d[2], d[3]);
      } else {
        const VertexBlend b = blend_any(sets, v, palette, false);
        real = b.real;
        dual = b.dual;
      }
      move_vertex(real, dual, nullptr, positions[v], with_normals ? &normals[v] : nullptr, out_positions[v],
                  with_normals ? &out_normals[v] : nullptr);
    }
    return;
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const VertexBlend b = blend_any(sets, v, palette, any_stretch);
    glm::mat3 blended;
    const bool stretched = any_stretch && b.weight_sum != 0.0f;
    if (stretched) blended = b.stretch * (1.0f / b.weight_sum);
    move_vertex(b.real, b.dual, stretched ? &blended : nullptr, positions[v], with_normals ? &normals[v] : nullptr,
                out_positions[v], with_normals ? &out_normals[v] : nullptr);
  }
}

}  // namespace sinew
