// Recursive-descent parser emitting postfix code, with static types (number or bool).
#include "sinew/graph/expression.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <charconv>
#include <optional>
#include <string>

namespace sinew::graph {
namespace {

enum class Type : std::uint8_t { kNumber, kBool };

const char* type_name(Type t) { return t == Type::kNumber ? "a number" : "true/false"; }
const char* operand_name(Type t) { return t == Type::kNumber ? "number" : "true/false"; }

struct Fail {
  std::size_t offset;  // 0-based byte offset in the text
  std::string message;
};

class Parser {
 public:
  Parser(std::string_view text, std::span<const ParamDesc> params, const ParamNames& names)
      : text_(text), params_(params), names_(names) {}

  // Parses the whole text; on failure returns false and leaves `failure()`.
  bool run(Expression& out) {
    out_ = &out;
    skip_space();
    if (pos_ == text_.size()) return true;  // empty: always true
    std::optional<Type> t = parse_or();
    if (!t) return false;
    skip_space();
    if (pos_ != text_.size()) return fail(pos_, "unexpected '" + std::string(1, text_[pos_]) + "'");
    if (*t != Type::kBool) return fail(0, "a condition must be true/false, this is a number");
    return true;
  }
  const Fail& failure() const { return failure_; }

 private:
  bool fail(std::size_t offset, std::string message) {
    if (!failed_) failure_ = {offset, std::move(message)};
    failed_ = true;
    return false;
  }
  std::optional<Type> fail_type(std::size_t offset, std::string message) {
    fail(offset, std::move(message));
    return std::nullopt;
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(std::string_view token) {
    skip_space();
    if (text_.substr(pos_, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }

  void emit(OpCode op, std::int32_t stack_delta, std::uint16_t index = 0, double number = 0.0) {
    out_->code.push_back({op, index, number});
    depth_ += stack_delta;
    out_->max_stack = std::max(out_->max_stack, static_cast<std::uint32_t>(depth_));
  }

  // Checks both operands of a binary operator at `op_pos` and emits it.
  std::optional<Type> binary(OpCode op, std::string_view spelling, std::size_t op_pos, Type lhs,
                             Type rhs, std::optional<Type> operand_type, Type result) {
    if (operand_type && (lhs != *operand_type || rhs != *operand_type)) {
      const Type bad = lhs != *operand_type ? lhs : rhs;
      return fail_type(op_pos, "type mismatch: '" + std::string(spelling) + "' needs " +
                                   operand_name(*operand_type) + " operands, got " + type_name(bad));
    }
    if (!operand_type && lhs != rhs) {
      return fail_type(op_pos, "type mismatch: '" + std::string(spelling) + "' compares " +
                                   type_name(lhs) + " with " + type_name(rhs));
    }
    emit(op, -1);
    return result;
  }

  std::optional<Type> parse_or() {
    std::optional<Type> lhs = parse_and();
    while (lhs) {
      skip_space();
      const std::size_t at = pos_;
      if (!accept("||")) break;
      std::optional<Type> rhs = parse_and();
      if (!rhs) return std::nullopt;
      lhs = binary(OpCode::kOr, "||", at, *lhs, *rhs, Type::kBool, Type::kBool);
    }
    return lhs;
  }

  std::optional<Type> parse_and() {
    std::optional<Type> lhs = parse_equality();
    while (lhs) {
      skip_space();
      const std::size_t at = pos_;
      if (!accept("&&")) break;
      std::optional<Type> rhs = parse_equality();
      if (!rhs) return std::nullopt;
      lhs = binary(OpCode::kAnd, "&&", at, *lhs, *rhs, Type::kBool, Type::kBool);
    }
    return lhs;
  }

  std::optional<Type> parse_equality() {
    std::optional<Type> lhs = parse_relational();
    while (lhs) {
      skip_space();
      const std::size_t at = pos_;
      OpCode op;
      std::string_view spelling;
      if (accept("==")) {
        op = OpCode::kEqual, spelling = "==";
      } else if (accept("!=")) {
        op = OpCode::kNotEqual, spelling = "!=";
      } else {
        break;
      }
      std::optional<Type> rhs = parse_relational();
      if (!rhs) return std::nullopt;
      lhs = binary(op, spelling, at, *lhs, *rhs, std::nullopt, Type::kBool);
    }
    return lhs;
  }

  std::optional<Type> parse_relational() {
    std::optional<Type> lhs = parse_unary();
    while (lhs) {
      skip_space();
      const std::size_t at = pos_;
      OpCode op;
      std::string_view spelling;
      if (accept("<=")) {
        op = OpCode::kLessEqual, spelling = "<=";
      } else if (accept(">=")) {
        op = OpCode::kGreaterEqual, spelling = ">=";
      } else if (accept("<")) {
        op = OpCode::kLess, spelling = "<";
      } else if (accept(">")) {
        op = OpCode::kGreater, spelling = ">";
      } else {
        break;
      }
      std::optional<Type> rhs = parse_unary();
      if (!rhs) return std::nullopt;
      lhs = binary(op, spelling, at, *lhs, *rhs, Type::kNumber, Type::kBool);
    }
    return lhs;
  }

  std::optional<Type> parse_unary() {
    skip_space();
    const std::size_t at = pos_;
    // The parser recurses once per level of '(' / '!' / '-', so the level is capped.
    if (++nesting_ > kMaxExpressionNesting) {
      return fail_type(at, "nested deeper than " + std::to_string(kMaxExpressionNesting) + " levels");
    }
    std::optional<Type> t = parse_unary_nested(at);
    --nesting_;
    return t;
  }

  std::optional<Type> parse_unary_nested(std::size_t at) {
    // '!' but not the start of '!=' (which has no left operand here anyway).
    if (pos_ < text_.size() && text_[pos_] == '!' && text_.substr(pos_, 2) != "!=") {
      ++pos_;
      std::optional<Type> t = parse_unary();
      if (!t) return std::nullopt;
      if (*t != Type::kBool) return fail_type(at, "type mismatch: '!' needs true/false, got a number");
      emit(OpCode::kNot, 0);
      return Type::kBool;
    }
    if (pos_ < text_.size() && text_[pos_] == '-') {
      ++pos_;
      std::optional<Type> t = parse_unary();
      if (!t) return std::nullopt;
      if (*t != Type::kNumber) return fail_type(at, "type mismatch: '-' needs a number, got true/false");
      emit(OpCode::kNegate, 0);
      return Type::kNumber;
    }
    return parse_primary();
  }

  std::optional<Type> parse_primary() {
    skip_space();
    if (pos_ == text_.size()) return fail_type(pos_, "expected an operand, found the end");
    const std::size_t at = pos_;
    const char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      std::optional<Type> t = parse_or();
      if (!t) return std::nullopt;
      if (!accept(")")) return fail_type(pos_, "expected ')' to close the '(' at column " + std::to_string(at + 1));
      return t;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return parse_number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return parse_name();
    return fail_type(at, "expected an operand, found '" + std::string(1, c) + "'");
  }

  std::optional<Type> parse_number() {
    const std::size_t at = pos_;
    double value = 0.0;
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    const auto [end, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || end == first) return fail_type(at, "malformed number");
    pos_ += static_cast<std::size_t>(end - first);
    if (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_' ||
                                 text_[pos_] == '.')) {
      return fail_type(at, "malformed number");
    }
    emit(OpCode::kNumber, 1, 0, value);
    return Type::kNumber;
  }

  std::optional<Type> parse_name() {
    const std::size_t at = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
      ++pos_;
    }
    const std::string_view name = text_.substr(at, pos_ - at);
    if (name == "true" || name == "false") {
      emit(OpCode::kNumber, 1, 0, name == "true" ? 1.0 : 0.0);
      return Type::kBool;
    }
    if (name == "state_time") return push_fact(Fact::kStateTime, Type::kNumber);
    if (name == "normalized_time") return push_fact(Fact::kNormalizedTime, Type::kNumber);
    if (name == "finished") return push_fact(Fact::kFinished, Type::kBool);
    if (name == "curve") return parse_curve(at);
    const std::optional<std::uint16_t> found = names_.find(name);
    if (!found || *found >= params_.size()) return fail_type(at, "unknown parameter '" + std::string(name) + "'");
    const std::uint16_t index = *found;
    const ParamType type = params_[index].type;
    if (type == ParamType::kVec3) {
      return fail_type(at, "parameter '" + std::string(name) +
                               "' is a vec3: conditions take numbers and true/false, not vectors");
    }
    emit(OpCode::kParam, 1, index);
    // Linear in the triggers read so far; an expression is at most kMaxExpressionLength bytes.
    if (type == ParamType::kTrigger &&
        std::find(out_->triggers.begin(), out_->triggers.end(), index) == out_->triggers.end()) {
      out_->triggers.push_back(index);
    }
    return type == ParamType::kFloat || type == ParamType::kInt ? Type::kNumber : Type::kBool;
  }

  // curve("name"): the graph output's value of curve `name` as of the last evaluate (a number).
  // The name is kept in Expression::curves; the instruction's index points there until the
  // compiler maps it to Definition::curve_names().
  std::optional<Type> parse_curve(std::size_t at) {
    if (!accept("(")) return fail_type(pos_, "expected '(' after curve: curve(\"name\")");
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != '"') return fail_type(pos_, "expected a quoted curve name: curve(\"name\")");
    const std::size_t first = ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') ++pos_;
    if (pos_ >= text_.size()) return fail_type(first - 1, "unterminated curve name");
    const std::string name(text_.substr(first, pos_ - first));
    ++pos_;
    if (name.empty()) return fail_type(first - 1, "empty curve name");
    if (!accept(")")) return fail_type(pos_, "expected ')' to close the curve( at column " + std::to_string(at + 1));
    auto& curves = out_->curves;
    auto found = std::find(curves.begin(), curves.end(), name);
    if (found == curves.end()) {
      if (curves.size() >= 0xFFFF) return fail_type(at, "too many curves");
      curves.push_back(name);
      found = curves.end() - 1;
    }
    emit(OpCode::kCurve, 1, static_cast<std::uint16_t>(found - curves.begin()));
    return Type::kNumber;
  }

  std::optional<Type> push_fact(Fact fact, Type type) {
    emit(OpCode::kFact, 1, static_cast<std::uint16_t>(fact));
    return type;
  }

  std::string_view text_;
  std::span<const ParamDesc> params_;
  const ParamNames& names_;
  std::size_t pos_ = 0;
  std::int32_t depth_ = 0;
  int nesting_ = 0;
  Expression* out_ = nullptr;
  Fail failure_;
  bool failed_ = false;
};

}  // namespace

bool is_fact_name(std::string_view name) {
  return name == "state_time" || name == "normalized_time" || name == "finished" || name == "curve" ||
         name == "true" || name == "false";
}

ParamNames::ParamNames(std::span<const ParamDesc> params) {
  index_.reserve(params.size());
  for (std::size_t i = 0; i < params.size() && i <= 0xFFFF; ++i) {
    index_.emplace(params[i].name, static_cast<std::uint16_t>(i));  // keeps the first of a name
  }
}

std::optional<std::uint16_t> ParamNames::find(std::string_view name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

Result<Expression> parse_expression(std::string_view text, std::span<const ParamDesc> params) {
  return parse_expression(text, params, ParamNames(params));
}

Result<Expression> parse_expression(std::string_view text, std::span<const ParamDesc> params,
                                    const ParamNames& names) {
  // The parse is linear in the text and its recursion bounded by the nesting limit, so a long
  // text is parsed first: an error before the length limit is the one reported.
  Expression expression;
  Parser parser(text, params, names);
  const bool parsed = parser.run(expression);
  if (!parsed && parser.failure().offset < kMaxExpressionLength) {
    return Error{"column " + std::to_string(parser.failure().offset + 1) + ": " + parser.failure().message};
  }
  if (text.size() > kMaxExpressionLength) {
    return Error{"column " + std::to_string(kMaxExpressionLength + 1) + ": expression longer than " +
                 std::to_string(kMaxExpressionLength) + " bytes"};
  }
  if (!parsed) return Error{"column " + std::to_string(parser.failure().offset + 1) + ": " + parser.failure().message};
  if (expression.max_stack > kMaxExpressionStack) {
    return Error{"column 1: expression nests deeper than " + std::to_string(kMaxExpressionStack) +
                 " operands"};
  }
  return expression;
}

bool evaluate(const Expression& expression, std::span<const double> params, const StateFacts& facts,
              std::span<const float> curves) {
  if (expression.code.empty()) return true;
  double stack[kMaxExpressionStack];
  std::uint32_t top = 0;  // number of values on the stack
  for (const Instruction& in : expression.code) {
    switch (in.op) {
      case OpCode::kNumber: stack[top++] = in.number; break;
      case OpCode::kParam: stack[top++] = params[in.index]; break;
      case OpCode::kFact:
        switch (static_cast<Fact>(in.index)) {
          case Fact::kStateTime: stack[top++] = facts.state_time_s; break;
          case Fact::kNormalizedTime: stack[top++] = facts.normalized_time; break;
          case Fact::kFinished: stack[top++] = facts.finished ? 1.0 : 0.0; break;
        }
        break;
      case OpCode::kCurve: stack[top++] = in.index < curves.size() ? static_cast<double>(curves[in.index]) : 0.0; break;
      case OpCode::kNot: stack[top - 1] = stack[top - 1] != 0.0 ? 0.0 : 1.0; break;
      case OpCode::kNegate: stack[top - 1] = -stack[top - 1]; break;
      default: {
        const double b = stack[--top];
        const double a = stack[top - 1];
        bool r = false;
        switch (in.op) {
          case OpCode::kAnd: r = a != 0.0 && b != 0.0; break;
          case OpCode::kOr: r = a != 0.0 || b != 0.0; break;
          case OpCode::kLess: r = a < b; break;
          case OpCode::kLessEqual: r = a <= b; break;
          case OpCode::kGreater: r = a > b; break;
          case OpCode::kGreaterEqual: r = a >= b; break;
          case OpCode::kEqual: r = a == b; break;
          case OpCode::kNotEqual: r = a != b; break;
          default: assert(false && "unhandled opcode");
        }
        stack[top - 1] = r ? 1.0 : 0.0;
      }
    }
  }
  assert(top == 1);
  return stack[0] != 0.0;
}

}  // namespace sinew::graph
