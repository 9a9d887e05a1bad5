// modify_curves node: the input's pose, then each modifier over its curve in order
// (docs/graph-format.md, "Modify curves"). Clocks, facts, phase and clip weights are the input's.
#include <algorithm>

#include "ik_support.hpp"
#include "sinew/graph/nodes/modify_curves.hpp"

namespace sinew::graph {

float modify_curve_value(const CurveModifier& m, float v, double x, double weight) {
  const double w = std::clamp(weight, 0.0, 1.0);
  double r = x;
  switch (m.op) {
    case CurveOp::kSet: r = x; break;
    case CurveOp::kAdd: r = static_cast<double>(v) + x; break;
    case CurveOp::kScale: r = static_cast<double>(v) * x; break;
    case CurveOp::kRemap: {
      const double a = std::clamp((static_cast<double>(v) - m.from[0]) / (m.from[1] - m.from[0]), 0.0, 1.0);
      r = m.to[0] + a * (m.to[1] - m.to[0]);
      break;
    }
  }
  return static_cast<float>(static_cast<double>(v) + w * (r - static_cast<double>(v)));
}

namespace detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return modify_curves_nodes(def)[i].input; }
using Pass = PassThrough<input>;

double number(const InstanceState& s, const NumberInput& in) {
  return in.parameter == kNoParameter ? in.value : s.params[in.parameter];
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  evaluate_node(s, input(*s.def, i), out, curves);
  for (const CurveModifier& m : modify_curves_nodes(*s.def)[i].curves) {
    curves[m.curve] = modify_curve_value(m, curves[m.curve], number(s, m.value), number(s, m.weight));
  }
}

}  // namespace

extern const NodeOps kModifyCurvesOps = {Pass::enter, Pass::update, evaluate, Pass::facts, Pass::add_weights,
                                         Pass::get, Pass::set, Pass::need};

}  // namespace detail
}  // namespace sinew::graph
