#include "sinew/scene/animation_component.hpp"

#include <cassert>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "sinew/graph/trace.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/scene/actor.hpp"
#include "sinew/scene/world.hpp"
#include "sinew/scene/scene_component.hpp"

namespace sinew::scene {

AnimationComponent::AnimationComponent(std::shared_ptr<const graph::Binding> binding)
    : Component(phase_bit(TickPhase::kAnimationUpdate) | phase_bit(TickPhase::kAnimationEvaluate),
                phase_bit(TickPhase::kAnimationUpdate) | phase_bit(TickPhase::kAnimationEvaluate)),
      instance_(std::move(binding)),
      ground_(&instance_.binding()) {
  const Skeleton& skel = skeleton();
  local_.assign(skel.rest_local().begin(), skel.rest_local().end());
  model_.resize(skel.joint_count());
  local_to_model(skel.parents(), local_, model_);
}

void AnimationComponent::set_ground_following(GroundSmoothing smoothing, bool actor_height) {
  ground_ = GroundFollower(&instance_.binding(), smoothing);
  follow_ground_height_ = actor_height;
}

void AnimationComponent::sample_ground(double dt_s) {
  const Ground* ground = owner().world().ground();
  if (ground == nullptr || (ground_.legs().empty() && !follow_ground_height_)) return;
  if (scene_ == nullptr) scene_ = owner().find<SceneComponent>();
  if (follow_ground_height_ && scene_ != nullptr) {
    Transform placed = scene_->transform();
    placed.translation.y = static_cast<float>(ground_.actor_height(*ground, placed.translation.x, placed.translation.z, dt_s));
    scene_->set_transform(placed);
  }
  if (ground_.legs().empty()) return;
  const glm::dmat4 world_from_model = scene_ != nullptr ? glm::dmat4(scene_->world_from_actor()) : glm::dmat4(1.0);
  ground_.write_legs(*ground, model_, world_from_model, dt_s, instance_);
}

AnimationComponent::~AnimationComponent() = default;

void AnimationComponent::tick(TickPhase phase, double dt_s) {
  switch (phase) {
    case TickPhase::kAnimationUpdate:
      assert(time_scale_ >= 0.0);
      sample_ground(dt_s * time_scale_);
      instance_.update(dt_s * time_scale_);
      // Root motion moves the actor (in kTransform, after this phase).
      if (instance_.binding().extracts_root_motion()) {
        if (scene_ == nullptr) scene_ = owner().find<SceneComponent>();
        const graph::RootMotion& delta = instance_.root_motion();
        if (scene_ != nullptr) scene_->add_actor_space_motion(delta.translation, delta.yaw_rad);
      }
      if (!listeners_.empty()) {
        const auto names = definition().event_names();
        for (const graph::FiredEvent& event : instance_.events()) {
          for (AnimationEventListener* listener : listeners_) listener->on_animation_event(*this, names[event.event], event);
        }
      }
      break;
    case TickPhase::kAnimationEvaluate:
      instance_.evaluate(local_);
      local_to_model(skeleton().parents(), local_, model_);
      break;
    default:
      break;
  }
}

void AnimationComponent::remove_event_listener(const AnimationEventListener& listener) {
  std::erase(listeners_, &listener);
}

const graph::MachineNode* AnimationComponent::root_machine() const {
  const graph::Definition& def = definition();
  if (def.nodes().empty()) return nullptr;
  const graph::Node& root = def.nodes()[graph::through_pose_operations(def, 0)];
  return root.kind == graph::NodeKind::kMachine ? &def.machines()[root.index] : nullptr;
}

std::size_t AnimationComponent::root_machine_index() const {
  assert(root_machine() != nullptr);
  return definition().nodes()[graph::through_pose_operations(definition(), 0)].index;
}

MachineView AnimationComponent::machine_view(std::size_t machine_index) const {
  const graph::Definition& def = definition();
  const graph::MachineNode& machine = def.machines()[machine_index];
  const graph::MachineRuntime& rt = instance_.machine(machine_index);
  MachineView view;
  view.machine = machine.name;
  view.state = def.state(machine, rt.current).name;
  if (rt.status == graph::MachineStatus::kTransitioning && rt.from != graph::kNoIndex) {
    view.from = def.state(machine, rt.from).name;
  }
  view.status = rt.status;
  view.weight = rt.weight;
  view.state_time_s = rt.state_time_s;
  view.fade_elapsed_s = rt.fade_elapsed_s;
  view.fade_duration_s = rt.fade_duration_s;
  return view;
}

}  // namespace sinew::scene
