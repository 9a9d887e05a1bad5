#include "sinew/runtime/skin_dqs.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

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

// Moves p by the blended dual quaternion (r, d) whose real part has length `len` > 0 (Kavan et
// al. 2008, algorithm 1: the blend divided by |r|, then p + 2 r.xyz x (r.xyz x p + r.w p)
// + 2 (r.w d.xyz - d.w r.xyz + r.xyz x d.xyz)).
struct BlendedMotion {
  glm::vec3 rv;
  float rw;
  glm::vec3 translation;
};

BlendedMotion normalised_motion(const glm::vec4& r, const glm::vec4& d) {
  const float inv_len = 1.0f / std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
  BlendedMotion m;
  m.rv = glm::vec3(r) * inv_len;
  m.rw = r.w * inv_len;
  const glm::vec3 dv = glm::vec3(d) * inv_len;
  const float dw = d.w * inv_len;
  m.translation = 2.0f * (m.rw * dv - dw * m.rv + glm::cross(m.rv, dv));
  return m;
}

glm::vec3 rotate(const BlendedMotion& m, const glm::vec3& p) {
  return p + 2.0f * glm::cross(m.rv, glm::cross(m.rv, p) + m.rw * p);
}

glm::vec4 as_vec4(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

}  // namespace

void compute_dual_quat_palette(std::span<const glm::mat4> palette, std::span<DualQuatJoint> out) {
  assert(out.size() >= palette.size());
  for (std::size_t k = 0; k < palette.size(); ++k) out[k] = dual_quat_joint(palette[k]);
}

void skin_vertices_dqs(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                       std::span<const InfluenceSet> sets, std::span<const DualQuatJoint> palette,
                       std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
  assert(out_positions.size() == positions.size());
  const bool with_normals = !out_normals.empty() && normals.size() == positions.size();
  const bool any_stretch = std::any_of(palette.begin(), palette.end(), [](const DualQuatJoint& j) { return !j.rigid; });
  for (std::size_t v = 0; v < positions.size(); ++v) {
    glm::vec4 real(0.0f), dual(0.0f), pivot(0.0f);
    glm::mat3 stretch(0.0f);
    float weight_sum = 0.0f;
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
        real += signed_w * r;
        dual += signed_w * as_vec4(joint.dual);
        if (any_stretch) {
          stretch += w * joint.stretch;
          weight_sum += w;
        }
      }
    }
    const float real_length2 = glm::dot(real, real);
    if (!(real_length2 > 0.0f)) {  // no weight, or weights that cancel: the bind pose
      out_positions[v] = positions[v];
      if (with_normals) out_normals[v] = normals[v];
      continue;
    }
    glm::vec3 p = positions[v];
    glm::vec3 n = with_normals ? normals[v] : glm::vec3(0.0f);
    if (any_stretch && weight_sum != 0.0f) {
      const glm::mat3 blended = stretch * (1.0f / weight_sum);
      p = blended * p;
      n = blended * n;
    }
    const BlendedMotion motion = normalised_motion(real, dual);
    out_positions[v] = rotate(motion, p) + motion.translation;
    if (with_normals) {
      const glm::vec3 rotated = rotate(motion, n);
      const float len = glm::length(rotated);
      out_normals[v] = len > 0.0f ? rotated / len : normals[v];
    }
  }
}

}  // namespace sinew
