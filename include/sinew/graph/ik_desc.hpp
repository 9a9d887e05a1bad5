// The inputs the IK node kinds share, as authored (docs/graph-format.md, "Vector parameters"):
// each kind's own description is in its header under sinew/graph/nodes/ (two_bone_ik.hpp,
// aim.hpp, foot_placement.hpp). Positions and directions are in the model space of the graph's
// output pose (local_to_model of it, the skeleton's roots at identity), lengths in the asset's
// units.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sinew::graph {

struct MotionDesc;

// A vec3 input: a vec3 parameter's name, or (name empty) a constant.
struct Vec3InputDesc {
  std::string parameter;
  std::array<double, 3> value{0.0, 0.0, 0.0};
};

// A number input: a float / int parameter's name, or (name empty) a constant.
struct NumberInputDesc {
  std::string parameter;
  double value = 1.0;
};

enum class IkBend : std::uint8_t { kPole, kHinge, kPlane };

}  // namespace sinew::graph
