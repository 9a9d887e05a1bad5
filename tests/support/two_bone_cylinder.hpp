// The procedural two-bone cylinder of issue 22's dual-quaternion tests, shared by the runtime and
// render tests: 64 segments x 32 rings along +x, radius 0.25, rings 1/16 apart from x = -1 to
// x = 0.9375, joint 0 at x = -1 (the root) and joint 1 at x = 0 (ring 16). Joint 1's weight rises
// linearly from 0 at x = -0.5 (ring 8) to 1 at x = 0.5 (ring 24): ring 16 is 50/50. Two cap
// centres close the surface (for its volume), weighted as their rings.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "sinew/runtime/mesh.hpp"

namespace sinew::test {

inline constexpr int kCylinderSegments = 64;
inline constexpr int kCylinderRings = 32;
inline constexpr float kCylinderRadius = 0.25f;
inline constexpr float kCylinderRingSpacing = 1.0f / 16.0f;
inline constexpr int kCylinderMidRing = 16;

inline float cylinder_ring_x(int ring) { return -1.0f + kCylinderRingSpacing * static_cast<float>(ring); }

inline float cylinder_joint1_weight(float x) { return std::fmin(1.0f, std::fmax(0.0f, x + 0.5f)); }

// Vertex index of (ring, segment); the two cap centres follow the rings.
inline std::uint32_t cylinder_vertex(int ring, int segment) {
  return static_cast<std::uint32_t>(ring * kCylinderSegments + (segment % kCylinderSegments));
}

inline Mesh two_bone_cylinder() {
  Mesh mesh;
  mesh.name = "two_bone_cylinder";
  mesh.skin = 0;
  InfluenceSet set;
  const auto add = [&](glm::vec3 p, glm::vec3 n) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(n);
    const float w1 = cylinder_joint1_weight(p.x);
    set.joints.push_back(glm::u16vec4(0, 1, 0, 0));
    set.weights.push_back(glm::vec4(1.0f - w1, w1, 0.0f, 0.0f));
  };
  const double two_pi = 6.283185307179586;
  for (int r = 0; r < kCylinderRings; ++r) {
    for (int s = 0; s < kCylinderSegments; ++s) {
      const double a = two_pi * s / kCylinderSegments;
      const float cy = static_cast<float>(std::cos(a)), cz = static_cast<float>(std::sin(a));
      add({cylinder_ring_x(r), kCylinderRadius * cy, kCylinderRadius * cz}, {0.0f, cy, cz});
    }
  }
  const auto first_cap = static_cast<std::uint32_t>(mesh.positions.size());
  add({cylinder_ring_x(0), 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f});
  add({cylinder_ring_x(kCylinderRings - 1), 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
  // Outward-facing triangles (counter-clockwise seen from outside).
  for (int r = 0; r + 1 < kCylinderRings; ++r) {
    for (int s = 0; s < kCylinderSegments; ++s) {
      const std::uint32_t a = cylinder_vertex(r, s), b = cylinder_vertex(r, s + 1);
      const std::uint32_t c = cylinder_vertex(r + 1, s), d = cylinder_vertex(r + 1, s + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  }
  for (int s = 0; s < kCylinderSegments; ++s) {
    mesh.indices.insert(mesh.indices.end(), {first_cap, cylinder_vertex(0, s + 1), cylinder_vertex(0, s)});
    mesh.indices.insert(mesh.indices.end(), {first_cap + 1, cylinder_vertex(kCylinderRings - 1, s),
                                             cylinder_vertex(kCylinderRings - 1, s + 1)});
  }
  mesh.influences.push_back(std::move(set));
  mesh.submeshes.push_back({0, static_cast<std::uint32_t>(mesh.indices.size()), -1});
  return mesh;
}

// The skinning palette with joint 1 turned by `angle_rad` about `axis` through its rest position
// (x = 0), joint 0 at rest: palette[1] = T(0) R T(0)^-1 = R.
inline std::vector<glm::mat4> cylinder_palette(float angle_rad, glm::vec3 axis) {
  return {glm::mat4(1.0f), glm::rotate(glm::mat4(1.0f), angle_rad, axis)};
}

// The volume a closed triangle mesh encloses (divergence theorem; positive for outward faces).
inline double enclosed_volume(const std::vector<glm::vec3>& p, const std::vector<std::uint32_t>& indices) {
  double volume = 0.0;
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::dvec3 a(p[indices[i]]), b(p[indices[i + 1]]), c(p[indices[i + 2]]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

}  // namespace sinew::test
