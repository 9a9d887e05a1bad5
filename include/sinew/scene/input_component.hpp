// InputComponent: maps the host's key states to an actor's graph parameters and motion.
//
// Each kInput tick:
//   target = 0                         when `back` is held (brake) or `forward` is not held,
//            run_speed_mps             when `forward` and `run` are held,
//            walk_speed_mps            when `forward` alone is held;
//   speed moves toward target by at most rate * dt_s, where rate is acceleration_mps2 when
//   speeding up, brake_mps2 while `back` is held, deceleration_mps2 otherwise. Speed is thus
//   piecewise linear in time, the same at any frame rate (to within one frame of a key change).
//   The speed is written to the graph's speed parameter, and speed * travel_per_speed with the yaw
//   rate from left/right to the SceneComponent's motion. jump and the action buttons fire their triggers once on the
//   tick they go from released to held; holding does not repeat.
//   With a travel angle parameter (a graph with an orientation warp, docs/graph-format.md), the
//   strafe keys also move: the target speed is the walk (or run) speed when forward or a strafe
//   key is held, and the parameter is written each tick: +90 (strafe left alone), -90 (strafe
//   right alone), +45 / -45 (with forward), 0 otherwise (both strafe keys cancel).
// The speed starts each tick from the graph parameter's value, so a tool that edits the parameter
// (or Instance::reset) is followed rather than overwritten.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "sinew/graph/definition.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/scene/component.hpp"

namespace sinew::scene {

class AnimationComponent;
class SceneComponent;

inline constexpr std::size_t kActionButtons = 2;

// Key states as the host sees them this frame (held = true). Plain data: a window, a script or a
// test fills it.
struct InputState {
  bool forward = false;  // W or Up: walk forward
  bool back = false;     // S or Down: brake to a stop
  bool left = false;     // A or Left: turn left (counter-clockwise seen from above)
  bool right = false;    // D or Right: turn right
  bool strafe_left = false;   // A in a graph that strafes (then Left turns)
  bool strafe_right = false;  // D in a graph that strafes (then Right turns)
  bool run = false;      // Shift: run instead of walk
  bool jump = false;     // Space
  std::array<bool, kActionButtons> action{};  // e.g. 1 and 2: gestures
};

// How keys become parameters. Parameter names are resolved once by bind_input.
struct InputMap {
  double walk_speed_mps = 1.5;         // the robot graph walks above 0.1 m/s
  double run_speed_mps = 3.0;          // and runs above 2.0 m/s
  double acceleration_mps2 = 3.0;      // speeding up: walk in 0.5 s, run in 1 s from rest
  double deceleration_mps2 = 3.0;      // slowing down with keys released or when run is let go
  double brake_mps2 = 6.0;             // slowing down while `back` is held
  double turn_rate_deg_per_s = 90.0;   // yaw rate while left or right is held
  // World units the actor travels per m/s of speed (the scene motion is speed * this). 1 for a
  // character modelled in metres; RobotExpressive's Walking plants its feet at about 3.3 units/s,
  // so about 2.2 keeps its walking feet from sliding (docs/scene.md).
  double travel_per_speed = 1.0;
  std::string speed_parameter = "speed";  // float parameter, m/s; empty = none
  // A second float parameter given the same speed (a stride warp's requested speed, as in
  // examples/pab-locomotion-warped.json); empty = none.
  std::string requested_speed_parameter;
  // vec3 parameter, m/s, world axes (a motion-matching graph's desired velocity); empty = none.
  // When bound the keys move instead of turning: W = -Z (away from the viewer's default camera),
  // S = +Z, A = -X, D = +X, diagonals normalised, at walk_speed_mps (run_speed_mps with Shift),
  // and A/D turn nothing (the graph's root motion turns the actor).
  std::string velocity_parameter;
  std::string jump_trigger = "jump";      // trigger parameter; empty = none
  std::string travel_angle_parameter;     // float parameter, degrees from the facing; empty = none
  std::array<std::string, kActionButtons> action_triggers{};  // trigger names; empty = none
};

// Parameter indices of an InputMap in one Definition; kNoParam where the map names none.
inline constexpr graph::ParamIndex kNoParam = 0xFFFF;
struct InputBinding {
  graph::ParamIndex speed = kNoParam;
  graph::ParamIndex requested_speed = kNoParam;
  graph::ParamIndex velocity = kNoParam;
  graph::ParamIndex jump = kNoParam;
  graph::ParamIndex travel_angle = kNoParam;
  std::array<graph::ParamIndex, kActionButtons> action{kNoParam, kNoParam};
};

// Resolves the map's names in `definition`. Errors name the graph source and the parameter:
// "robot.json: input: no float parameter 'sped'", "...: 'speed' is a trigger, not a float".
// Also checks the speeds and rates are finite and >= 0.
Result<InputBinding> bind_input(const graph::Definition& definition, const InputMap& map);

class InputComponent final : public Component {
 public:
  // `binding` must come from bind_input(animation.definition(), map). `scene` may be nullptr (the
  // actor then does not move; the graph still sees the speed).
  InputComponent(AnimationComponent& animation, SceneComponent* scene, const InputMap& map,
                 const InputBinding& binding);
  ~InputComponent() override;

  const char* kind_name() const override { return "input"; }
  void tick(TickPhase phase, double dt_s) override;

  // The keys the next tick reads; they stay until set again.
  void set_state(const InputState& state) { state_ = state; }
  const InputState& state() const { return state_; }

  // After the last tick: the speed written (m/s), its target and the yaw rate (rad/s).
  double speed_mps() const { return speed_mps_; }
  double target_speed_mps() const { return target_mps_; }
  double yaw_rate_rad_per_s() const { return yaw_rate_rad_per_s_; }
  // Triggers fired so far by jump presses (each press counts once).
  std::size_t jumps_fired() const { return jumps_fired_; }

  const InputMap& map() const { return map_; }
  const InputBinding& binding() const { return binding_; }

 private:
  AnimationComponent* animation_;
  SceneComponent* scene_;
  InputMap map_;
  InputBinding binding_;
  InputState state_;
  InputState previous_;  // the keys of the last tick, for press edges
  double speed_mps_ = 0.0;
  double target_mps_ = 0.0;
  double yaw_rate_rad_per_s_ = 0.0;
  std::size_t jumps_fired_ = 0;
};

}  // namespace sinew::scene
