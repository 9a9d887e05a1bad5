#include "sinew/scene/input_component.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/scene_component.hpp"

namespace sinew::scene {
namespace {

// Resolves `name` as a parameter of `type`; kNoParam for an empty name.
Result<graph::ParamIndex> resolve(const graph::Definition& def, std::string_view name,
                                  graph::ParamType type) {
  if (name.empty()) return kNoParam;
  const std::optional<graph::ParamIndex> index = def.find_parameter(name);
  const std::string where = def.source() + ": input: ";
  if (!index) {
    return Error{where + "no " + graph::param_type_name(type) + " parameter '" + std::string(name) + "'"};
  }
  const graph::ParamType actual = def.parameters()[*index].type;
  if (actual != type) {
    return Error{where + "'" + std::string(name) + "' is a " + graph::param_type_name(actual) + ", not a " +
                 graph::param_type_name(type)};
  }
  return *index;
}

bool rate_ok(double value) { return std::isfinite(value) && value >= 0.0; }

}  // namespace

Result<InputBinding> bind_input(const graph::Definition& definition, const InputMap& map) {
  const struct {
    const char* name;
    double value;
  } rates[] = {{"walk_speed_mps", map.walk_speed_mps},       {"run_speed_mps", map.run_speed_mps},
               {"acceleration_mps2", map.acceleration_mps2}, {"deceleration_mps2", map.deceleration_mps2},
               {"brake_mps2", map.brake_mps2},               {"turn_rate_deg_per_s", map.turn_rate_deg_per_s},
               {"travel_per_speed", map.travel_per_speed}};
  for (const auto& rate : rates) {
    if (!rate_ok(rate.value)) {
      return Error{definition.source() + ": input: " + rate.name + " must be finite and >= 0"};
    }
  }
  InputBinding binding;
  auto speed = resolve(definition, map.speed_parameter, graph::ParamType::kFloat);
  if (!speed) return speed.error();
  binding.speed = *speed;
  auto requested_speed = resolve(definition, map.requested_speed_parameter, graph::ParamType::kFloat);
  if (!requested_speed) return requested_speed.error();
  binding.requested_speed = *requested_speed;
  auto velocity = resolve(definition, map.velocity_parameter, graph::ParamType::kVec3);
  if (!velocity) return velocity.error();
  binding.velocity = *velocity;
  auto jump = resolve(definition, map.jump_trigger, graph::ParamType::kTrigger);
  if (!jump) return jump.error();
  binding.jump = *jump;
  auto travel_angle = resolve(definition, map.travel_angle_parameter, graph::ParamType::kFloat);
  if (!travel_angle) return travel_angle.error();
  binding.travel_angle = *travel_angle;
  for (std::size_t a = 0; a < kActionButtons; ++a) {
    auto action = resolve(definition, map.action_triggers[a], graph::ParamType::kTrigger);
    if (!action) return action.error();
    binding.action[a] = *action;
  }
  return binding;
}

InputComponent::InputComponent(AnimationComponent& animation, SceneComponent* scene,
                               const InputMap& map, const InputBinding& binding)
    : Component(phase_bit(TickPhase::kInput)),
      animation_(&animation),
      scene_(scene),
      map_(map),
      binding_(binding) {
  const std::size_t param_count = animation.definition().parameters().size();
  (void)param_count;
  assert(binding.speed == kNoParam || binding.speed < param_count);
  assert(binding.jump == kNoParam || binding.jump < param_count);
  if (binding_.speed != kNoParam) speed_mps_ = animation.instance().param(binding_.speed);
}

InputComponent::~InputComponent() = default;

void InputComponent::tick(TickPhase phase, double dt_s) {
  if (phase != TickPhase::kInput) return;
  graph::Instance& instance = animation_->instance();
  // Follow the parameter when someone else changed it (a tool, Instance::reset).
  if (binding_.speed != kNoParam) speed_mps_ = instance.param(binding_.speed);

  const bool braking = state_.back;
  const bool strafes = binding_.travel_angle != kNoParam;
  const double side = strafes ? (state_.strafe_left ? 1.0 : 0.0) - (state_.strafe_right ? 1.0 : 0.0) : 0.0;
  const bool moving = state_.forward || side != 0.0;
  if (strafes) instance.set_number(binding_.travel_angle, braking ? 0.0 : side * (state_.forward ? 45.0 : 90.0));
  if (braking || !moving) {
    target_mps_ = 0.0;
  } else {
    target_mps_ = state_.run ? map_.run_speed_mps : map_.walk_speed_mps;
  }
  double rate = map_.deceleration_mps2;
  if (braking) {
    rate = map_.brake_mps2;
  } else if (target_mps_ > speed_mps_) {
    rate = map_.acceleration_mps2;
  }
  const double step = rate * dt_s;
  speed_mps_ = std::clamp(target_mps_, speed_mps_ - step, speed_mps_ + step);

  const double turn = (state_.left ? 1.0 : 0.0) - (state_.right ? 1.0 : 0.0);
  yaw_rate_rad_per_s_ = turn * map_.turn_rate_deg_per_s * std::numbers::pi / 180.0;
  if (binding_.velocity != kNoParam) {
    // Keys as directions on the ground (world axes); the graph turns and moves the actor.
    const double x = (state_.right ? 1.0 : 0.0) - (state_.left ? 1.0 : 0.0);
    const double z = (state_.back ? 1.0 : 0.0) - (state_.forward ? 1.0 : 0.0);
    const double length = std::sqrt(x * x + z * z);
    const double speed = length > 0.0 ? (state_.run ? map_.run_speed_mps : map_.walk_speed_mps) / length : 0.0;
    instance.set_vec3(binding_.velocity, glm::dvec3(x * speed, 0.0, z * speed));
    yaw_rate_rad_per_s_ = 0.0;
    target_mps_ = speed_mps_ = length > 0.0 ? speed * length : 0.0;
  }

  if (binding_.speed != kNoParam) instance.set_number(binding_.speed, speed_mps_);
  if (binding_.requested_speed != kNoParam) instance.set_number(binding_.requested_speed, speed_mps_);
  if (state_.jump && !previous_.jump) {
    if (binding_.jump != kNoParam) instance.fire(binding_.jump);
    ++jumps_fired_;
  }
  for (std::size_t a = 0; a < kActionButtons; ++a) {
    if (state_.action[a] && !previous_.action[a] && binding_.action[a] != kNoParam) {
      instance.fire(binding_.action[a]);
    }
  }
  previous_ = state_;
  if (scene_ != nullptr) scene_->set_motion(speed_mps_ * map_.travel_per_speed, yaw_rate_rad_per_s_);
}

}  // namespace sinew::scene
