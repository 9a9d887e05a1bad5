// GraphBuilder helpers of the IK node kinds (ik_desc.hpp).
#include <utility>

#include "sinew/graph/desc.hpp"

namespace sinew::graph {

MotionDesc ik_motion(MotionDesc::Kind kind, std::string name) {
  MotionDesc m;
  m.kind = kind;
  m.name = std::move(name);
  return m;
}

GraphBuilder& GraphBuilder::vec3_parameter(std::string name, std::array<double, 3> default_value) {
  ParamDesc p;
  p.name = std::move(name);
  p.type = ParamType::kVec3;
  p.default_vec3 = default_value;
  desc_.parameters.push_back(std::move(p));
  return *this;
}

TwoBoneIkDesc& GraphBuilder::two_bone_ik(std::string name, MotionDesc input) {
  TwoBoneIkDesc& ik = desc_.two_bone_iks.emplace_back();
  ik.name = std::move(name);
  ik.input.push_back(std::move(input));
  return ik;
}

AimDesc& GraphBuilder::aim(std::string name, MotionDesc input) {
  AimDesc& aim = desc_.aims.emplace_back();
  aim.name = std::move(name);
  aim.input.push_back(std::move(input));
  return aim;
}

FootPlacementDesc& GraphBuilder::foot_placement(std::string name, MotionDesc input) {
  FootPlacementDesc& feet = desc_.foot_placements.emplace_back();
  feet.name = std::move(name);
  feet.input.push_back(std::move(input));
  return feet;
}

}  // namespace sinew::graph
