// Transition conditions: small boolean expressions over parameters and state facts, parsed once
// into a compact postfix program and evaluated without allocation.
//
//   expr := or;  or := and ('||' and)*;  and := eq ('&&' eq)*;
//   eq := rel (('==' | '!=') rel)*;  rel := unary (('<' | '<=' | '>' | '>=') unary)*;
//   unary := ('!' | '-') unary | primary;
//   primary := number | true | false | name | 'curve' '(' '"' curve name '"' ')' | '(' expr ')'
//
// Names are parameters or the facts of the machine's current state: `state_time` (seconds since
// the state was entered), `normalized_time` (its motion's clip time / duration, 0..1 per cycle),
// `finished` (its once-clip has reached the end). float/int parameters are numbers, bool/trigger
// parameters are true/false; operands are type-checked when parsing. curve("x") is the graph
// output's value of curve x as of the last evaluate (docs/graph-format.md, "Curves"), a number.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/graph/desc.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/param_names.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::graph {

enum class Fact : std::uint8_t { kStateTime, kNormalizedTime, kFinished };

enum class OpCode : std::uint8_t {
  kNumber,  // push `number`
  kParam,   // push parameter `index` (bools as 0/1)
  kFact,    // push fact `index`
  kCurve,   // push curve `index` (Expression::curves while parsing; Definition::curve_names() once compiled)
  kNot, kNegate,
  kAnd, kOr,
  kLess, kLessEqual, kGreater, kGreaterEqual, kEqual, kNotEqual,
};

struct Instruction {
  OpCode op = OpCode::kNumber;
  std::uint16_t index = 0;
  double number = 0.0;
};

struct Expression {
  std::vector<Instruction> code;        // postfix; empty = always true
  std::vector<std::uint16_t> triggers;  // trigger parameters it reads (consumed when it fires)
  std::uint32_t max_stack = 0;          // evaluation stack depth it needs
  std::vector<std::string> curves;      // curve names it reads, in order of first use
};

// The most nested operand depth an expression may need.
inline constexpr std::uint32_t kMaxExpressionStack = 32;

// Reserved names that parameters may not take.
bool is_fact_name(std::string_view name);

// Parses `text` against the declared parameters (`names` indexes `params`). Errors read
// "column C: ..." with C 1-based. Bounded: at most kMaxExpressionLength bytes, operators and
// parentheses nested at most kMaxExpressionNesting deep (limits.hpp); the parser's recursion
// depth is proportional to that nesting, never to the text's length.
Result<Expression> parse_expression(std::string_view text, std::span<const ParamDesc> params,
                                    const ParamNames& names);
// The same, indexing `params` first (O(params) per call: for one-off parses and tests).
Result<Expression> parse_expression(std::string_view text, std::span<const ParamDesc> params);

// The facts of a state, as conditions see them.
struct StateFacts {
  double state_time_s = 0.0;
  double normalized_time = 0.0;
  bool finished = false;
};

// Evaluates a parsed expression. `params` holds every parameter's value (bools as 0/1).
// `curves` the values kCurve indexes (0 past its end).
bool evaluate(const Expression& expression, std::span<const double> params, const StateFacts& facts,
              std::span<const float> curves = {});

}  // namespace sinew::graph
