// SceneComponent: where an actor is (its transform), optionally attached to another scene
// component, and the motion that moves it each frame.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/transform.hpp"
#include "sinew/scene/component.hpp"

namespace sinew::scene {

// Directions in actor space. glTF characters face +Z with +Y up, the defaults.
struct SceneAxes {
  glm::vec3 forward{0.0f, 0.0f, 1.0f};  // unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};       // unit; yaw turns about it
};

// Ticks in TickPhase::kTransform: rotates the transform by yaw_rate * dt about the up axis, then
// moves it forward_speed * dt along the (rotated) forward axis. Translation in metres.
class SceneComponent final : public Component {
 public:
  explicit SceneComponent(const Transform& transform = {}, const SceneAxes& axes = {});
  ~SceneComponent() override;

  const char* kind_name() const override { return "scene"; }
  void tick(TickPhase phase, double dt_s) override;

  // The actor's transform: parent_from_actor when attached, world_from_actor otherwise.
  const Transform& transform() const { return transform_; }
  void set_transform(const Transform& transform) { transform_ = transform; }
  const SceneAxes& axes() const { return axes_; }

  // Attaches to `parent` (usually another actor's scene component): transform() is then relative
  // to it. nullptr detaches. The transform is kept as it is (the actor moves with the parent).
  // Returns false, changing nothing, when `parent` is this component or attached below it.
  bool attach_to(SceneComponent* parent);
  SceneComponent* parent() const { return parent_; }

  // world_from_actor: the parents' transforms times this one (walks the chain; chains are short).
  glm::mat4 world_from_actor() const;

  // The motion integrated by the next kTransform ticks, in the parent's (or world) space:
  // metres per second along the forward axis and radians per second about the up axis.
  // InputComponent sets it each frame; it stays until changed.
  void set_motion(double forward_speed_mps, double yaw_rate_rad_per_s);
  double forward_speed_mps() const { return forward_speed_mps_; }
  // Motion given in actor space for the next kTransform tick (root motion: AnimationComponent adds
  // its graph's delta after each update): the translation is scaled and rotated by the actor's
  // transform, then the actor turns by yaw_rad about its own up axis. Accumulates until applied.
  void add_actor_space_motion(const glm::vec3& translation, float yaw_rad);
  double yaw_rate_rad_per_s() const { return yaw_rate_rad_per_s_; }

 private:
  Transform transform_;
  SceneAxes axes_;
  SceneComponent* parent_ = nullptr;
  double forward_speed_mps_ = 0.0;
  double yaw_rate_rad_per_s_ = 0.0;
  glm::vec3 pending_translation_{0.0f};
  float pending_yaw_rad_ = 0.0f;
};

}  // namespace sinew::scene
