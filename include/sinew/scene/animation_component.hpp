// AnimationComponent: an actor's animation graph. Holds a shared, bound graph (Definition + the
// asset's skeleton and clips) and its own graph Instance, and the poses it produces each frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"
#include "sinew/scene/component.hpp"
#include "sinew/scene/ground_follower.hpp"

namespace sinew::scene {

class SceneComponent;
class AnimationComponent;

// Receives the events (notifies) of an AnimationComponent's graph (docs/graph-format.md,
// "Events"): called in kAnimationUpdate, right after the instance's update, once per fired event
// in firing order. Another component of the actor (footstep sounds, dust) typically implements it.
class AnimationEventListener {
 public:
  virtual ~AnimationEventListener() = default;
  // `name` points into the Definition; `event` is the instance's record (its weight, clip time,
  // offset into the update).
  virtual void on_animation_event(const AnimationComponent& source, std::string_view name,
                                  const graph::FiredEvent& event) = 0;
};

// One state machine's live state, for tools (names point into the Definition).
struct MachineView {
  std::string_view machine;  // the machine's name
  std::string_view state;    // current state (the target while fading)
  std::string_view from;     // while transitioning: the state the fade leaves; empty otherwise
  graph::MachineStatus status = graph::MachineStatus::kNormal;
  float weight = 1.0f;        // weight of `state` in the machine's output
  double state_time_s = 0.0;  // graph seconds since `state` was entered
  double fade_elapsed_s = 0.0;
  double fade_duration_s = 0.0;
};

// Ticks in kAnimationUpdate (Instance::update(dt_s * time_scale), then the update's root motion,
// if the graph extracts any, handed to the actor's SceneComponent) and kAnimationEvaluate
// (Instance::evaluate, then local_to_model). Before the first tick the poses are the rest pose.
class AnimationComponent final : public Component {
 public:
  explicit AnimationComponent(std::shared_ptr<const graph::Binding> binding);
  ~AnimationComponent() override;

  const char* kind_name() const override { return "animation"; }
  void tick(TickPhase phase, double dt_s) override;

  // Parameters are set through the instance (set_number, set_bool, fire) before the world ticks,
  // or by an InputComponent in kInput.
  graph::Instance& instance() { return instance_; }
  const graph::Instance& instance() const { return instance_; }
  const graph::Definition& definition() const { return instance_.definition(); }
  const Skeleton& skeleton() const { return instance_.binding().skeleton(); }

  // The pose of the last kAnimationEvaluate: joint_count transforms in parent space, and
  // model_from_joint matrices (model space: the skeleton root's, before the actor's transform).
  std::span<const Transform> local_pose() const { return local_; }
  std::span<const glm::mat4> model_pose() const { return model_; }

  // Graph seconds per world second: 1 = real time, 0 = paused. >= 0.
  double time_scale() const { return time_scale_; }
  void set_time_scale(double time_scale) { time_scale_ = time_scale; }

  // Listeners of the graph's events, called in the order added. Not owned: a listener must outlive
  // the component or be removed first. Adding the same listener twice calls it twice.
  void add_event_listener(AnimationEventListener& listener) { listeners_.push_back(&listener); }
  void remove_event_listener(const AnimationEventListener& listener);

  // Live state of machine `machine_index` (index into Definition::machines()).
  MachineView machine_view(std::size_t machine_index) const;
  // The machine the graph's root plays, or none when the root is a clip or a blend.
  const graph::MachineNode* root_machine() const;
  std::size_t root_machine_index() const;  // valid when root_machine() != nullptr

  // Foot placement legs whose ground_point is a vec3 parameter: when the World has a ground, each
  // kAnimationUpdate first samples it under the leg's ankle (its world position in the last
  // evaluated pose) and writes the point, and the normal if ground_normal is a parameter, to
  // those parameters in model space (docs/scene.md, "Ground"), smoothed as set_ground_following says.
  using GroundLeg = scene::GroundLeg;
  std::span<const GroundLeg> ground_legs() const { return ground_.legs(); }
  // How the legs' ground is smoothed, and whether the actor's height follows the ground under its
  // origin (before each update; its vertical root motion is then not used). Default: no
  // smoothing, the height left alone.
  void set_ground_following(GroundSmoothing smoothing, bool actor_height);

 private:
  void sample_ground(double dt_s);

  graph::Instance instance_;
  std::vector<Transform> local_;
  std::vector<glm::mat4> model_;
  GroundFollower ground_;
  bool follow_ground_height_ = false;
  double time_scale_ = 1.0;
  SceneComponent* scene_ = nullptr;  // the owner's, found on the first root motion
  std::vector<AnimationEventListener*> listeners_;
};

}  // namespace sinew::scene
