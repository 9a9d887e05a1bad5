// Every reference answer in tests/data/golden/index.json (three.js, corrected to the glTF spec) is
// reproduced by `sinew pose` within the tolerances of CONTRACT.md. The expected float-precision
// errors are far below those tolerances; the test also fails when they grow past kFloatPrecision.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pose_compare.hpp"
#include "run_program.hpp"

namespace sinew::test {
namespace {

struct GoldenCase {
  std::string asset, clip, expected_file;
  std::vector<std::string> flags;
  std::vector<double> times;
  bool vertices = false;
};

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<GoldenCase> load_cases() {
  std::vector<GoldenCase> cases;
  for (const auto& e : read_json(std::string(SINEW_TEST_DATA_DIR) + "/golden/index.json")) {
    GoldenCase c{e["asset"], e["clip"], e["pose"], e["flags"].get<std::vector<std::string>>(),
                 e["times"].get<std::vector<double>>(), false};
    cases.push_back(c);
    if (e.contains("vertices") && !e["vertices"].is_null()) {
      c.expected_file = e["vertices"];
      c.times = e["vertex_times"].get<std::vector<double>>();
      c.vertices = true;
      cases.push_back(c);
    }
  }
  return cases;
}

std::string time_list(const std::vector<double>& times) {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < times.size(); ++i) s << (i ? "," : "") << times[i];
  return s.str();
}

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.expected_file; }

class GoldenPose : public testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenPose, MatchesReference) {
  const GoldenCase& c = GetParam();
  std::vector<std::string> args = {"pose", std::string(SINEW_ASSETS_DIR) + "/" + c.asset, "--clip", c.clip,
                                   "--time", time_list(c.times), "--json"};
  args.insert(args.end(), c.flags.begin(), c.flags.end());
  if (c.vertices) args.push_back("--vertices");
  const ProgramResult r = run_sinew(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto actual = nlohmann::json::parse(r.out);
  const auto expected = read_json(std::string(SINEW_TEST_DATA_DIR) + "/golden/" + c.expected_file);
  const PoseComparison cmp = compare_poses(expected, actual);
  EXPECT_TRUE(cmp.pass()) << cmp.summary();
  // Float precision, not just the contract's floor: positions and vertices to ~1e-6 of the model
  // size, rotations to 1e-4 deg. SimpleSkin and BoxAnimated store rotation keys that are not unit
  // quaternions (0.707, 0.707): the spec normalises keys before slerp, the reference slerps and
  // then normalises, which differs by up to 4e-3 deg; they get a looser (still 10x) bound.
  const bool non_unit_keys = c.asset.find("SimpleSkin") != std::string::npos || c.asset.find("BoxAnimated") != std::string::npos;
  EXPECT_LT(cmp.max_position, non_unit_keys ? 1e-5 : 2e-6) << cmp.summary();
  EXPECT_LT(cmp.max_vertex, non_unit_keys ? 1e-5 : 2e-6) << cmp.summary();
  EXPECT_LT(cmp.max_rotation_deg, non_unit_keys ? 5e-3 : 1e-4) << cmp.summary();
  EXPECT_LT(cmp.max_scale, 5e-6) << cmp.summary();
}

std::string case_name(const testing::TestParamInfo<GoldenCase>& info) {
  std::string s = info.param.expected_file;
  s = s.substr(0, s.find(".json"));
  for (char& ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return s;
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenPose, testing::ValuesIn(load_cases()), case_name);

}  // namespace
}  // namespace sinew::test
