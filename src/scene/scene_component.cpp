#include "sinew/scene/scene_component.hpp"

#include <glm/gtc/quaternion.hpp>

namespace sinew::scene {

SceneComponent::SceneComponent(const Transform& transform, const SceneAxes& axes)
    : Component(phase_bit(TickPhase::kTransform)), transform_(transform), axes_(axes) {}

SceneComponent::~SceneComponent() = default;

bool SceneComponent::attach_to(SceneComponent* parent) {
  for (const SceneComponent* p = parent; p != nullptr; p = p->parent_) {
    if (p == this) return false;
  }
  parent_ = parent;
  return true;
}

glm::mat4 SceneComponent::world_from_actor() const {
  glm::mat4 m = matrix_from_transform(transform_);
  for (const SceneComponent* p = parent_; p != nullptr; p = p->parent_) {
    m = matrix_from_transform(p->transform_) * m;
  }
  return m;
}

void SceneComponent::set_motion(double forward_speed_mps, double yaw_rate_rad_per_s) {
  forward_speed_mps_ = forward_speed_mps;
  yaw_rate_rad_per_s_ = yaw_rate_rad_per_s;
}

void SceneComponent::add_actor_space_motion(const glm::vec3& translation, float yaw_rad) {
  pending_translation_ += translation;
  pending_yaw_rad_ += yaw_rad;
}

void SceneComponent::tick(TickPhase phase, double dt_s) {
  if (phase != TickPhase::kTransform) return;
  if (pending_translation_ != glm::vec3(0.0f) || pending_yaw_rad_ != 0.0f) {
    transform_.translation += transform_.rotation * (transform_.scale * pending_translation_);
    transform_.rotation = glm::normalize(transform_.rotation * glm::angleAxis(pending_yaw_rad_, axes_.up));
    pending_translation_ = glm::vec3(0.0f);
    pending_yaw_rad_ = 0.0f;
  }
  if (yaw_rate_rad_per_s_ != 0.0) {
    const glm::quat turn = glm::angleAxis(static_cast<float>(yaw_rate_rad_per_s_ * dt_s), axes_.up);
    transform_.rotation = glm::normalize(turn * transform_.rotation);
  }
  if (forward_speed_mps_ != 0.0) {
    const glm::vec3 forward = transform_.rotation * axes_.forward;
    transform_.translation += forward * static_cast<float>(forward_speed_mps_ * dt_s);
  }
}

}  // namespace sinew::scene
