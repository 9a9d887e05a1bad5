// The inputs the IK node kinds share, compiled (ik_desc.hpp): parameter names resolved to
// indices. Each kind's compiled node is in its header under sinew/graph/nodes/.
#pragma once

#include <array>
#include <cstdint>

#include "sinew/graph/ik_desc.hpp"

namespace sinew::graph {

inline constexpr std::uint16_t kNoParameter = 0xFFFFu;

// A vec3 parameter, or the constant `value` when parameter == kNoParameter.
struct Vec3Input {
  std::uint16_t parameter = kNoParameter;
  std::array<double, 3> value{0.0, 0.0, 0.0};
};

// A float / int parameter, or the constant `value` when parameter == kNoParameter.
struct NumberInput {
  std::uint16_t parameter = kNoParameter;
  double value = 1.0;
};

}  // namespace sinew::graph
