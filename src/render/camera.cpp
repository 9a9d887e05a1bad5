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

namespace {

// True when every corner of `bounds` lies in front of the camera and inside `fill` (0..1) of the
// normalised device square.
bool corners_fit(const OrbitCamera& camera, const Bounds& bounds, float aspect, float fill) {
  const glm::mat4 clip_from_world = camera.clip_from_world(aspect);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                      (corner & 4) ? bounds.max.z : bounds.min.z);
    const glm::vec4 clip = clip_from_world * glm::vec4(p, 1.0f);
    if (clip.w <= 0.0f) return false;
    if (std::abs(clip.x / clip.w) > fill || std::abs(clip.y / clip.w) > fill) return false;
  }
  return true;
}

}  // namespace

OrbitCamera frame_bounds(const Bounds& bounds, float aspect_width_over_height, float yaw_deg,
                         float pitch_deg, float margin) {
  OrbitCamera camera;
  camera.yaw_deg = yaw_deg;
  camera.pitch_deg = pitch_deg;
  Bounds framed = bounds;
  if (framed.empty()) {
    framed.extend(glm::vec3(-0.5f));
    framed.extend(glm::vec3(0.5f));
  }
  camera.target_world = framed.center();
  // The bounding sphere always fits at this distance; the box usually fits closer. Bisect for
  // the closest distance at which all eight corners project inside 1/margin of the view.
  const float radius = std::max(framed.radius(), 1e-4f);
  const float half_fov_y = glm::radians(camera.fov_y_deg) * 0.5f;
  const float half_fov_x = std::atan(std::tan(half_fov_y) * aspect_width_over_height);
  const float sphere_distance = margin * radius / std::sin(std::min(half_fov_y, half_fov_x));
  const float fill = 1.0f / margin;
  float near_distance = radius * 0.5f;
  float far_distance = sphere_distance;
  for (int step = 0; step < 32; ++step) {
    camera.distance = 0.5f * (near_distance + far_distance);
    if (corners_fit(camera, framed, aspect_width_over_height, fill)) {
      far_distance = camera.distance;
    } else {
      near_distance = camera.distance;
    }
  }
  camera.distance = far_distance;
  return camera;
}

}  // namespace sinew::render
