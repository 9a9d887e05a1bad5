// Keeping a character on a Ground (docs/scene.md, "Ground"): each foot-placement leg's ground
// parameters from the ground under its ankle, and the actor's height from the ground under its
// origin, both smoothed in world space by a half-life. AnimationComponent uses it in the scene,
// `sinew graph run --ground` on its own actor.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/graph/instance.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/scene/ground.hpp"

namespace sinew::scene {

// A foot-placement leg whose ground_point is a vec3 parameter (ground_normal too, or none), and
// the joints whose ground it stands on: the ankle and the ankle's children (the toes), in
// `toes_begin`..`toes_end` of GroundFollower::toes().
struct GroundLeg {
  JointIndex ankle = kNoJoint;
  graph::ParamIndex point = 0;
  std::uint16_t normal = graph::kNoParameter;
  std::uint32_t toes_begin = 0;
  std::uint32_t toes_end = 0;
};

// Every such leg of the binding's foot placement nodes, in node then leg order, with the
// ankles' children appended to `toes`.
std::vector<GroundLeg> find_ground_legs(const graph::Binding& binding, std::vector<JointIndex>& toes);

struct GroundSmoothing {
  double leg_half_life_s = 0.0;    // each leg's ground height and normal; 0 = the sample itself
  double actor_half_life_s = 0.0;  // the actor's height; 0 = the ground under its origin itself
};

class GroundFollower {
 public:
  // The legs of `binding`'s foot placement nodes (find_ground_legs); none when `binding` is null.
  explicit GroundFollower(const graph::Binding* binding, GroundSmoothing smoothing = {});

  std::span<const GroundLeg> legs() const { return legs_; }
  const GroundSmoothing& smoothing() const { return smoothing_; }

  // For each leg: the ground under its foot, the highest of the ground under its ankle and under
  // each of the ankle's children (`model_pose[joint]` placed by `world_from_model`; a foot whose
  // toe reaches over a step stands on the step), its height and normal smoothed over `dt_s`,
  // written to the leg's parameters in model space.
  // Nothing allocates.
  void write_legs(const Ground& ground, std::span<const glm::mat4> model_pose, const glm::dmat4& world_from_model,
                  double dt_s, graph::Instance& instance);
  // The actor's height at world (x, z) after `dt_s`: the ground's height there, smoothed.
  double actor_height(const Ground& ground, double x, double z, double dt_s);
  // The next calls start from their samples again (a teleport).
  void reset();

 private:
  std::vector<JointIndex> toes_;  // before legs_: find_ground_legs fills it while legs_ is made
  std::vector<GroundLeg> legs_;
  std::vector<GroundSample> legs_world_;  // per leg: the smoothed ground under it, world space
  GroundSmoothing smoothing_;
  bool legs_started_ = false;
  bool actor_started_ = false;
  double actor_y_ = 0.0;
};

// The smoothing step: 1 - 2^(-dt / half_life), 1 when half_life <= 0, 0 when dt <= 0.
double smoothing_factor(double dt_s, double half_life_s);

}  // namespace sinew::scene
