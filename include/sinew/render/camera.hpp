// OrbitCamera: yaw/pitch/distance around a target point, and framing a model by its bounds.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/render/bounds.hpp"

namespace sinew::render {

// World space is right-handed with +Y up (glTF). Yaw 0 looks at the target from +Z, positive yaw
// moves the eye towards +X; positive pitch lifts the eye above the target.
struct OrbitCamera {
  glm::vec3 target_world{0.0f};
  float yaw_deg = 30.0f;
  float pitch_deg = 15.0f;
  float distance = 5.0f;  // eye to target, world units
  float fov_y_deg = 40.0f;

  glm::vec3 eye_world() const;
  glm::mat4 view_from_world() const;
  // Perspective projection with near/far planes scaled to `distance`.
  glm::mat4 clip_from_view(float aspect_width_over_height) const;
  glm::mat4 clip_from_world(float aspect_width_over_height) const {
    return clip_from_view(aspect_width_over_height) * view_from_world();
  }
};

// A camera at `yaw_deg`/`pitch_deg` aimed at the centre of `bounds`, as close as it can be with
// every corner of the box inside 1/`margin` of the view (1 = touching the edges). Empty bounds
// frame a unit box at the origin.
OrbitCamera frame_bounds(const Bounds& bounds, float aspect_width_over_height,
                         float yaw_deg = 30.0f, float pitch_deg = 15.0f, float margin = 1.15f);

}  // namespace sinew::render
