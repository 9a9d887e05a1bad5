// GraphBuilder helpers the IK node kinds share (a reference to one, vec3 parameters); each
// kind's own builder function is in its folder.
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

}  // namespace sinew::graph
