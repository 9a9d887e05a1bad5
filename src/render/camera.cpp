#include "sinew/render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace sinew::render {

glm::vec3 OrbitCamera::eye_world() const {
  const float yaw = glm::radians(yaw_deg);
  const float pitch = glm::radians(pitch_deg);
  const glm::vec3 from_target(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                              std::cos(pitch) * std::cos(yaw));
  return target_world + distance * from_target;
}

glm::mat4 OrbitCamera::view_from_world() const {
  // Near the poles the up vector would be parallel to the view direction: tilt it with the yaw.
  const float pitch = std::clamp(pitch_deg, -89.9f, 89.9f);
  OrbitCamera clamped = *this;
  clamped.pitch_deg = pitch;
  return glm::lookAt(clamped.eye_world(), target_world, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::clip_from_view(float aspect_width_over_height) const {
  const float near_plane = std::max(distance * 0.01f, 1e-4f);
  const float far_plane = distance * 100.0f + 1.0f;
  return glm::perspective(glm::radians(fov_y_deg), aspect_width_over_height, near_plane, far_plane);
}

OrbitCamera frame_bounds(const Bounds& bounds, float aspect_width_over_height, float yaw_deg,
                         float pitch_deg, float margin) {
  OrbitCamera camera;
  camera.yaw_deg = yaw_deg;
  camera.pitch_deg = pitch_deg;
  const bool empty = bounds.empty();
  camera.target_world = empty ? glm::vec3(0.0f) : bounds.center();
  const float radius = std::max(empty ? 0.866f : bounds.radius(), 1e-4f);
  // The sphere fits when its tangent cone's half angle is the narrower half field of view.
  const float half_fov_y = glm::radians(camera.fov_y_deg) * 0.5f;
  const float half_fov_x = std::atan(std::tan(half_fov_y) * aspect_width_over_height);
  const float half_fov = std::min(half_fov_y, half_fov_x);
  camera.distance = margin * radius / std::sin(half_fov);
  return camera;
}

}  // namespace sinew::render
