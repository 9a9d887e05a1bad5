// libFuzzer target: transition conditions through parse_expression against a fixed parameter
// list (one of each type); expressions that parse are evaluated with a few parameter values.
#include <array>
#include <string_view>

#include "fuzz_support.hpp"
#include "sinew/graph/expression.hpp"

namespace {

const std::array<sinew::graph::ParamDesc, 5> kParams = {{
    {"speed", sinew::graph::ParamType::kFloat, 0.0},
    {"count", sinew::graph::ParamType::kInt, 2.0},
    {"grounded", sinew::graph::ParamType::kBool, 1.0},
    {"jump", sinew::graph::ParamType::kTrigger, 0.0},
    {"x", sinew::graph::ParamType::kFloat, -1.5},
}};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto expression = sinew::graph::parse_expression(text, kParams);
  if (!expression.ok()) return 0;
  if (expression->max_stack > sinew::graph::kMaxExpressionStack) {
    sinew::fuzz::broken_promise("expression needs more stack than kMaxExpressionStack");
  }
  for (const auto trigger : expression->triggers) {
    if (trigger >= kParams.size() || kParams[trigger].type != sinew::graph::ParamType::kTrigger) {
      sinew::fuzz::broken_promise("expression lists a trigger that is not a trigger parameter");
    }
  }
  const double values[][5] = {{0.0, 2.0, 1.0, 0.0, -1.5}, {3.5, -7.0, 0.0, 1.0, 1e300}, {-0.0, 0.0, 1.0, 1.0, 0.0}};
  for (const auto& row : values) {
    for (const sinew::graph::StateFacts facts : {sinew::graph::StateFacts{}, sinew::graph::StateFacts{2.5, 0.75, true}}) {
      (void)sinew::graph::evaluate(*expression, row, facts);
    }
  }
  return 0;
}
