// The comparison of shared/golden/CONTRACT.md in C++: joints matched by glTF node (names as a
// fallback), parents checked, then per sample the position / rotation / scale error of every joint
// and the symmetric nearest-neighbour distance between vertex sets.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sinew::test {

struct PoseTolerances {
  double position = 1e-4;      // x bbox diagonal
  double rotation_deg = 0.05;  // of the orthogonal polar factor
  double scale = 1e-4;
  double vertex = 1e-4;        // x bbox diagonal
  double duration_s = 1e-6;
};

struct PoseComparison {
  std::vector<std::string> problems;  // contract violations and tolerance breaches (capped)
  double max_position = 0, max_rotation_deg = 0, max_scale = 0, max_vertex = 0;
  bool pass() const { return problems.empty(); }
  std::string summary() const;
};

PoseComparison compare_poses(const nlohmann::json& expected, const nlohmann::json& actual,
                             const PoseTolerances& tolerances = {});

}  // namespace sinew::test
