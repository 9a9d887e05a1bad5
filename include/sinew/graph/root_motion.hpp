// Root motion: the motion of a clip's root joint on the ground, taken out of the pose and handed to
// whoever moves the character (docs/graph-format.md, "Root motion").
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

namespace sinew::graph {

// One update's motion of the character, in its own space at the start of the update (model space
// of the skeleton, +Y up): move by `translation`, then turn by `yaw_rad` about +Y. Blends are
// weighted sums of both (translation and yaw separately).
struct RootMotion {
  glm::vec3 translation{0.0f};
  float yaw_rad = 0.0f;
};

// A rigid motion on the ground: a turn by `yaw` radians about +Y, then a translation by (x, y, z).
// Applied to a point p: R_y(yaw) p + (x, y, z), with R_y(a) = [[cos a, 0, sin a], [0, 1, 0],
// [-sin a, 0, cos a]]. Double precision: frames are composed over many loop cycles.
struct GroundFrame {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yaw = 0.0;
};

// a then b, in a's space: the frame that maps p to a(b(p)).
GroundFrame compose(const GroundFrame& a, const GroundFrame& b);
GroundFrame inverse(const GroundFrame& f);
// f composed with itself n times (n < 0: the inverse's), by squaring.
GroundFrame power(const GroundFrame& f, std::int64_t n);
// An angle wrapped to (-pi, pi].
double wrap_angle(double radians);

// The actor's accumulated placement: position in world units, yaw in radians, both from its start.
struct ActorMotion {
  glm::dvec3 position{0.0};
  double yaw_rad = 0.0;
  // Moves by `delta` (given in the actor's space): position += R_y(yaw) delta.translation, then
  // yaw += delta.yaw_rad.
  void apply(const RootMotion& delta);
};

}  // namespace sinew::graph
