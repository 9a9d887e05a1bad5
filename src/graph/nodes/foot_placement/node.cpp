// Foot placement node (version 2): the input's pose with the pelvis lowered and each foot on the
// ground plane given for it, sole aligned (runtime foot_placement.hpp; docs/graph-format.md,
// "Foot placement").
#include <cmath>

#include <glm/geometric.hpp>

#include "ik_support.hpp"
#include "sinew/runtime/foot_placement.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return def.foot_placements()[i].input; }
using Pass = PassThrough<input>;

// The ground under an ankle at model position `ankle`: the plane through `point` with normal
// `normal` met by the line through the ankle along `up`. A normal that is not finite, zero, or
// within ~0.06 degrees of horizontal (or facing down) is replaced by `up`.
FootGround ground_under(const glm::vec3& ankle, const glm::vec3& point, glm::vec3 normal, const glm::vec3& up) {
  const float length = glm::length(normal);
  normal = std::isfinite(length) && length > 1e-6f ? normal / length : up;
  float facing = glm::dot(normal, up);
  if (!(facing > 1e-3f)) {
    normal = up;
    facing = 1.0f;
  }
  FootGround ground;
  ground.height = glm::dot(ankle, up) + glm::dot(point - ankle, normal) / facing;
  ground.normal = normal;
  return ground;
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const FootPlacementNode& node = s.def->foot_placements()[i];
  evaluate_node(s, node.input, out, curves);
  const float weight = weight_of(s, node.weight);
  if (weight <= 0.0f) return;
  const BoundFootPlacement& bound = s.binding->foot_placement(i);
  FootPlacementSettings settings;
  settings.up = vec3_of(node.up);
  settings.animation_ground_height = static_cast<float>(node.animation_ground_height);
  settings.max_pelvis_drop = static_cast<float>(node.max_pelvis_drop);
  settings.max_slope_rad = static_cast<float>(node.max_slope_rad);
  settings.align_release_height = static_cast<float>(node.align_release_height);
  settings.weight = weight;
  const auto parents = s.binding->skeleton().parents();
  local_to_model(parents, out, s.model);
  std::array<FootGround, kMaxFeet> grounds{};
  for (std::size_t l = 0; l < bound.leg_count; ++l) {
    const glm::vec3 ankle(s.model[bound.legs[l].chain.end][3]);
    grounds[l] = ground_under(ankle, vec3_of(s, node.legs[l].ground_point), vec3_of(s, node.legs[l].ground_normal),
                              settings.up);
  }
  place_feet(parents, bound.pelvis, std::span<const FootLeg>(bound.legs.data(), bound.leg_count),
             std::span<const FootGround>(grounds.data(), bound.leg_count), settings, out, s.model);
}

}  // namespace

extern const NodeOps kFootPlacementOps = {Pass::enter, Pass::update, evaluate, Pass::facts, Pass::add_weights,
                                   Pass::get, Pass::set, Pass::need};

}  // namespace sinew::graph::detail
