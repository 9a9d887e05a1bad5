// The mirror's frame correction written again from docs/pose-operations.md ("Mirror"), for the
// runtime and graph mirror tests: of the 24 rotations that map the axes onto the axes, the one
// nearest to q (largest |dot|, the first in this order on a tie), in double precision.
#pragma once

#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

namespace sinew::test {

inline glm::dquat snap_to_axis_rotation(const glm::dquat& q) {
  std::vector<glm::dquat> all;
  all.push_back({1, 0, 0, 0});
  all.push_back({0, 1, 0, 0});
  all.push_back({0, 0, 1, 0});
  all.push_back({0, 0, 0, 1});
  for (const double sx : {1.0, -1.0}) {
    for (const double sy : {1.0, -1.0}) {
      for (const double sz : {1.0, -1.0}) all.push_back({0.5, 0.5 * sx, 0.5 * sy, 0.5 * sz});
    }
  }
  const double h = std::sqrt(0.5);
  for (int a = 0; a < 4; ++a) {
    for (int b = a + 1; b < 4; ++b) {
      for (const double sign : {1.0, -1.0}) {
        double c[4] = {0, 0, 0, 0};
        c[a] = h;
        c[b] = sign * h;
        all.push_back({c[0], c[1], c[2], c[3]});
      }
    }
  }
  glm::dquat best = all.front();
  double best_dot = -1.0;
  for (const glm::dquat& r : all) {
    const double d = std::abs(glm::dot(q, r));
    if (d > best_dot) {
      best_dot = d;
      best = r;
    }
  }
  return best;
}

}  // namespace sinew::test
