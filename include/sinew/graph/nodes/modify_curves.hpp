// The modify_curves node kind (docs/graph-format.md, "Modify curves"): its input's pose with some
// curves set, added to, scaled or remapped from a parameter or a constant, each with a weight.
// Authored as top-level "modify_curves" entries of a version 2 file, referenced as
// {"modify_curves": "name"}.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/graph/ik_definition.hpp"
#include "sinew/graph/ik_desc.hpp"

namespace sinew::graph {

// Bounds (docs/graph-format.md, "Limits").
inline constexpr std::size_t kMaxModifyCurves = 4096;     // "modify_curves" entries
inline constexpr std::size_t kMaxCurveModifiers = 256;    // "curves" of one entry

// What an entry does to curve value v (the input's), with operand x: set r = x, add r = v + x,
// scale r = v x, remap r = to[0] + clamp((v - from[0]) / (from[1] - from[0]), 0, 1) (to[1] - to[0]).
// The output is v + w (r - v), w the weight clamped to [0, 1].
enum class CurveOp : std::uint8_t { kSet, kAdd, kScale, kRemap };

struct CurveModifierDesc {
  std::string curve;
  CurveOp op = CurveOp::kSet;
  NumberInputDesc value;   // the operand x (set, add, scale): a parameter or a constant; 0 when absent
  NumberInputDesc weight;  // 1 when absent
  std::array<double, 2> from{0.0, 1.0};  // remap
  std::array<double, 2> to{0.0, 1.0};    // remap
};

struct ModifyCurvesDesc {
  std::string name;
  std::vector<MotionDesc> input;  // exactly one
  std::vector<CurveModifierDesc> curves;  // applied in order
};

struct CurveModifier {
  std::uint32_t curve = 0;  // into Definition::curve_names() (the first of Binding::curve_names())
  CurveOp op = CurveOp::kSet;
  NumberInput value;
  NumberInput weight;
  std::array<double, 2> from{0.0, 1.0};
  std::array<double, 2> to{0.0, 1.0};
};

// One use of a modify_curves entry in the expanded tree.
struct ModifyCurvesNode {
  std::string name;
  std::string json_path;  // "/modify_curves/N"
  NodeIndex input = 0;
  std::vector<CurveModifier> curves;
};

std::span<const ModifyCurvesDesc> modify_curves(const GraphDesc& desc);
ModifyCurvesDesc& add_modify_curves(GraphDesc& desc, std::string name, MotionDesc input);
MotionDesc modify_curves_motion(std::string name);
std::span<const ModifyCurvesNode> modify_curves_nodes(const Definition& definition);
// The rule above for one modifier, given the input value v and the operand and weight read now.
float modify_curve_value(const CurveModifier& m, float v, double x, double weight);

}  // namespace sinew::graph
