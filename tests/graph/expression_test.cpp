#include "sinew/graph/expression.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sinew::graph {
namespace {

const std::vector<ParamDesc> kParams = {
    {"speed", ParamType::kFloat, 0.0},
    {"crouch", ParamType::kBool, 0.0},
    {"jump", ParamType::kTrigger, 0.0},
    {"lives", ParamType::kInt, 0.0},
};

// Parses and evaluates with params {speed, crouch, jump, lives} and the given facts.
bool eval(const std::string& text, std::vector<double> params, StateFacts facts = {}) {
  Result<Expression> e = parse_expression(text, kParams);
  EXPECT_TRUE(e.ok()) << text << ": " << (e.ok() ? "" : e.error().message);
  return e.ok() && evaluate(*e, params, facts);
}

std::string error_of(const std::string& text) {
  Result<Expression> e = parse_expression(text, kParams);
  EXPECT_FALSE(e.ok()) << text << " parsed";
  return e.ok() ? "" : e.error().message;
}

TEST(Expression, ComparisonsAndLogic) {
  EXPECT_TRUE(eval("speed > 0.1 && !crouch", {0.5, 0, 0, 0}));
  EXPECT_FALSE(eval("speed > 0.1 && !crouch", {0.5, 1, 0, 0}));
  EXPECT_FALSE(eval("speed > 0.1 && !crouch", {0.1, 0, 0, 0}));
  EXPECT_TRUE(eval("speed <= 0.1 || crouch", {0.1, 0, 0, 0}));
  EXPECT_TRUE(eval("(speed >= 2 || lives == 3) && lives != 0", {0, 0, 0, 3}));
  EXPECT_TRUE(eval("-speed < -1.5e0", {2, 0, 0, 0}));
  EXPECT_TRUE(eval("crouch == false", {0, 0, 0, 0}));
  EXPECT_TRUE(eval("", {0, 0, 0, 0}));  // empty = always
}

TEST(Expression, AndBindsTighterThanOr) {
  // true || (false && false) = true; (true || false) && false would be false.
  EXPECT_TRUE(eval("speed > 0 || crouch && crouch", {1, 0, 0, 0}));
}

TEST(Expression, StateFacts) {
  EXPECT_TRUE(eval("finished", {0, 0, 0, 0}, {0.0, 1.0, true}));
  EXPECT_FALSE(eval("finished", {0, 0, 0, 0}, {0.0, 0.5, false}));
  EXPECT_TRUE(eval("state_time > 0.5", {0, 0, 0, 0}, {0.6, 0.0, false}));
  EXPECT_TRUE(eval("normalized_time >= 0.9", {0, 0, 0, 0}, {0.0, 0.9, false}));
}

TEST(Expression, TriggersAreListedForConsumption) {
  Result<Expression> e = parse_expression("jump && speed > 0 || jump", kParams);
  ASSERT_TRUE(e.ok());
  ASSERT_EQ(e->triggers.size(), 1u);
  EXPECT_EQ(e->triggers[0], 2);
  EXPECT_TRUE(evaluate(*e, std::vector<double>{0, 0, 1, 0}, {}));
}

TEST(Expression, ErrorsNameTheColumn) {
  EXPECT_EQ(error_of("speed > "), "column 9: expected an operand, found the end");
  EXPECT_EQ(error_of("sped > 1"), "column 1: unknown parameter 'sped'");
  EXPECT_EQ(error_of("speed > 1 &&& crouch"), "column 13: expected an operand, found '&'");
  EXPECT_EQ(error_of("(speed > 1"), "column 11: expected ')' to close the '(' at column 1");
  EXPECT_EQ(error_of("speed > 1 crouch"), "column 11: unexpected 'c'");
  EXPECT_EQ(error_of("speed && crouch"), "column 7: type mismatch: '&&' needs true/false operands, got a number");
  EXPECT_EQ(error_of("!speed"), "column 1: type mismatch: '!' needs true/false, got a number");
  EXPECT_EQ(error_of("crouch > 1"), "column 8: type mismatch: '>' needs number operands, got true/false");
  EXPECT_EQ(error_of("speed == crouch"), "column 7: type mismatch: '==' compares a number with true/false");
  EXPECT_EQ(error_of("speed"), "column 1: a condition must be true/false, this is a number");
  EXPECT_EQ(error_of("1.2.3 > speed"), "column 1: malformed number");
}

TEST(Expression, NestingIsBounded) {
  const std::string deep = std::string(100, '(') + "speed > 1" + std::string(100, ')');
  EXPECT_EQ(error_of(deep), "column 65: nested deeper than 64 levels");
  const std::string fine = std::string(20, '(') + "speed > 1" + std::string(20, ')');
  EXPECT_TRUE(eval(fine, {2, 0, 0, 0}));
}

}  // namespace
}  // namespace sinew::graph
