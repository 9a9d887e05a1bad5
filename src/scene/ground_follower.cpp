#include "sinew/scene/ground_follower.hpp"

#include <cmath>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "sinew/graph/binding.hpp"

namespace sinew::scene {

std::vector<GroundLeg> find_ground_legs(const graph::Binding& binding, std::vector<JointIndex>& toes) {
  std::vector<GroundLeg> legs;
  const auto parents = binding.skeleton().parents();
  const auto feet = binding.definition().foot_placements();
  for (std::size_t f = 0; f < feet.size(); ++f) {
    for (std::size_t l = 0; l < feet[f].legs.size(); ++l) {
      const graph::FootLegNode& leg = feet[f].legs[l];
      if (leg.ground_point.parameter == graph::kNoParameter) continue;
      const JointIndex ankle = binding.foot_placement(f).legs[l].chain.end;
      GroundLeg ground_leg{ankle, leg.ground_point.parameter, leg.ground_normal.parameter};
      ground_leg.toes_begin = static_cast<std::uint32_t>(toes.size());
      for (std::size_t j = 0; j < parents.size(); ++j) {
        if (parents[j] == ankle) toes.push_back(static_cast<JointIndex>(j));
      }
      ground_leg.toes_end = static_cast<std::uint32_t>(toes.size());
      legs.push_back(ground_leg);
    }
  }
  return legs;
}

double smoothing_factor(double dt_s, double half_life_s) {
  if (!(dt_s > 0.0)) return 0.0;
  if (!(half_life_s > 0.0)) return 1.0;
  return 1.0 - std::exp2(-dt_s / half_life_s);
}

GroundFollower::GroundFollower(const graph::Binding* binding, GroundSmoothing smoothing)
    : legs_(binding != nullptr ? find_ground_legs(*binding, toes_) : std::vector<GroundLeg>{}),
      legs_world_(legs_.size()),
      smoothing_(smoothing) {}

void GroundFollower::reset() {
  legs_started_ = false;
  actor_started_ = false;
}

void GroundFollower::write_legs(const Ground& ground, std::span<const glm::mat4> model_pose,
                                const glm::dmat4& world_from_model, double dt_s, graph::Instance& instance) {
  const glm::dmat4 model_from_world = glm::inverse(world_from_model);
  const glm::dmat3 normal_to_model = glm::transpose(glm::dmat3(world_from_model));
  const double a = legs_started_ ? smoothing_factor(dt_s, smoothing_.leg_half_life_s) : 1.0;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const GroundLeg& leg = legs_[i];
    auto world_of = [&](JointIndex j) { return glm::dvec3(world_from_model * glm::dvec4(glm::dvec3(model_pose[j][3]), 1.0)); };
    const glm::dvec3 ankle_world = world_of(leg.ankle);
    GroundSample below = ground.sample(ankle_world.x, ankle_world.z);
    for (std::uint32_t t = leg.toes_begin; t < leg.toes_end; ++t) {
      const glm::dvec3 toe_world = world_of(toes_[t]);
      const GroundSample under_toe = ground.sample(toe_world.x, toe_world.z);
      if (under_toe.point.y > below.point.y) below = under_toe;
    }
    GroundSample& kept = legs_world_[i];
    kept.point = glm::dvec3(below.point.x, kept.point.y + a * (below.point.y - kept.point.y), below.point.z);
    kept.normal = glm::normalize(kept.normal + a * (below.normal - kept.normal));
    instance.set_vec3(leg.point, glm::dvec3(model_from_world * glm::dvec4(kept.point, 1.0)));
    if (leg.normal != graph::kNoParameter) instance.set_vec3(leg.normal, glm::normalize(normal_to_model * kept.normal));
  }
  legs_started_ = true;
}

double GroundFollower::actor_height(const Ground& ground, double x, double z, double dt_s) {
  const double target = ground.sample(x, z).point.y;
  const double a = actor_started_ ? smoothing_factor(dt_s, smoothing_.actor_half_life_s) : 1.0;
  actor_y_ += a * (target - actor_y_);
  actor_started_ = true;
  return actor_y_;
}

}  // namespace sinew::scene
