// `sinew graph run --pose-times` on examples/robot-ik.json: at every sampled time the right hand
// (Palm2.R) is on the script's hand_target and the head's +z axis points at look_target (both as
// the sample's own trace reports them), and the trace prints the vec3 parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace {

using nlohmann::json;
const std::string kSource = SINEW_SOURCE_DIR;

glm::vec3 vec3_of(const json& a) { return {a[0].get<float>(), a[1].get<float>(), a[2].get<float>()}; }

TEST(GraphRunIk, HandOnTargetAndHeadAtTheLookTargetAtPoseTimes) {
  const sinew::test::ProgramResult run = sinew::test::run_sinew_line(
      "graph run " + kSource + "/examples/robot-ik.json --script " + kSource + "/examples/scripts/robot-ik.json" +
      " --fps 30 --duration 3 --pose-times 0.2,0.5,1.0,1.25");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string& out = run.out;
  const json doc = json::parse(out);
  ASSERT_EQ(doc["samples"].size(), 4u);
  int hand = -1, head = -1;
  for (std::size_t j = 0; j < doc["joints"].size(); ++j) {
    const std::string name = doc["joints"][j]["name"];
    if (name == "Palm2.R") hand = static_cast<int>(j);
    if (name == "Head" && head < 0) head = static_cast<int>(j);
  }
  ASSERT_GE(hand, 0);
  ASSERT_GE(head, 0);
  for (const json& sample : doc["samples"]) {
    const json& params = sample["graph"]["trace"]["params"];
    ASSERT_TRUE(params["hand_target"].is_array());
    const glm::vec3 hand_target = vec3_of(params["hand_target"]);
    const json& m = sample["model"][hand];
    const glm::vec3 palm(m[12].get<float>(), m[13].get<float>(), m[14].get<float>());
    EXPECT_LT(glm::length(palm - hand_target), 1e-4f) << "t=" << sample["time"];
    // The look target circles at radius 4, at most 56 degrees off +z at these times (inside the 70-degree cone).
    const json& h = sample["model"][head];
    const glm::vec3 head_at(h[12].get<float>(), h[13].get<float>(), h[14].get<float>());
    const glm::vec3 axis = glm::normalize(glm::vec3(h[8].get<float>(), h[9].get<float>(), h[10].get<float>()));
    EXPECT_GT(glm::dot(axis, glm::normalize(vec3_of(params["look_target"]) - head_at)), std::cos(1e-3f))
        << "t=" << sample["time"];
  }
}

}  // namespace
