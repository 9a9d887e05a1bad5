// `sinew graph run --pose-times` on examples/robot-layers.json: the legs follow the walk (the base)
// exactly, the upper body (mask weight 1, model-space layer) keeps the Wave's / Punch's model-space
// orientation, and the neck and head are the layer's pose plus the Yes clip's additive delta,
// composed here from the formulas of docs/graph-format.md ("Additive").
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "quat_power.hpp"
#include "run_program.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sinew::graph::test::power;

const std::string kSource = SINEW_SOURCE_DIR;

std::vector<sinew::Transform> sample(const sinew::Clip& clip, const sinew::Skeleton& skeleton, double time_s) {
  std::vector<sinew::Transform> pose(skeleton.joint_count());
  sinew::SamplingCache cache(clip);
  sinew::sample_clip(clip, skeleton.rest_local(), static_cast<float>(time_s), cache, pose);
  return pose;
}

std::vector<glm::mat4> model_of(const sinew::Skeleton& skeleton, const std::vector<sinew::Transform>& local) {
  std::vector<glm::mat4> model(skeleton.joint_count());
  sinew::local_to_model(skeleton.parents(), local, model);
  return model;
}

bool in_subtree(const sinew::Skeleton& skeleton, sinew::JointIndex j, sinew::JointIndex root) {
  for (; j != sinew::kNoJoint; j = skeleton.parents()[j]) {
    if (j == root) return true;
  }
  return false;
}

// Matrix entries: the asset's model matrices carry its 100x unit scale, so relative to the entry.
float tolerance(float expected) { return 2e-5f * std::max(1.0f, std::abs(expected)); }

// Column c of the upper 3x3, normalised (the rotation, whatever the scale).
glm::vec3 axis(const glm::mat4& m, int c) { return glm::normalize(glm::vec3(m[c])); }

TEST(GraphRunLayers, LegsFollowTheWalkUpperBodyTheLayerAndTheHeadNods) {
  const auto asset = sinew::import_asset(kSource + "/assets/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const sinew::Skeleton& skeleton = asset->skeleton;
  const auto clip = [&](const char* name) -> const sinew::Clip& { return asset->clips[*asset->find_clip(name)]; };
  // The asset names a mesh node "Torso" too (under Body, found first): take the neck's parent.
  const sinew::JointIndex abdomen = skeleton.find("Abdomen"), neck = skeleton.find("Neck"), head = skeleton.find("Head");
  ASSERT_NE(head, sinew::kNoJoint);
  const sinew::JointIndex torso = skeleton.parents()[neck];
  ASSERT_NE(torso, sinew::kNoJoint);

  const sinew::test::ProgramResult run = sinew::test::run_sinew_line(
      "graph run " + kSource + "/examples/robot-layers.json --script " + kSource + "/examples/scripts/robot-layers.json" +
      " --fps 30 --duration 6.5 --pose-times 2.5,4.1,5.8");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string& out = run.out;
  const json doc = json::parse(out);
  ASSERT_EQ(doc["samples"].size(), 3u);
  // Reported joint j -> skeleton joint.
  std::vector<std::size_t> joint_of;
  for (const json& joint : doc["joints"]) {
    std::size_t s = 0;
    while (s < asset->joint_node.size() && asset->joint_node[s] != joint["node"].get<int>()) ++s;
    ASSERT_LT(s, asset->joint_node.size());
    joint_of.push_back(s);
  }
  const double nod_weights[] = {0.0, 1.0, 1.0};
  const char* layer_clips[] = {"Wave", "Wave", "Punch"};
  for (std::size_t k = 0; k < 3; ++k) {
    const json& s = doc["samples"][k];
    SCOPED_TRACE("t = " + std::to_string(s["time"].get<double>()));
    EXPECT_EQ(s["graph"]["trace"]["state"], "walk");
    std::map<std::string, double> times, weights;
    for (const json& c : s["graph"]["clips"]) {
      times[c["clip"].get<std::string>()] = c["time"].get<double>();
      weights[c["clip"].get<std::string>()] = c["weight"].get<double>();
    }
    ASSERT_EQ(weights["Walking"], 1.0);
    ASSERT_EQ(weights[layer_clips[k]], 1.0);
    const auto walk = sample(clip("Walking"), skeleton, times["Walking"]);
    const auto layer = sample(clip(layer_clips[k]), skeleton, times[layer_clips[k]]);
    const double yes_time = nod_weights[k] > 0.0 ? times.at("Yes") : 0.0;
    const auto yes = sample(clip("Yes"), skeleton, yes_time);
    const auto yes_first = sample(clip("Yes"), skeleton, 0.0);
    const auto walk_model = model_of(skeleton, walk);
    const auto layer_model = model_of(skeleton, layer);
    std::vector<glm::mat4> got(skeleton.joint_count());
    std::vector<bool> reported(skeleton.joint_count(), false);
    for (std::size_t j = 0; j < joint_of.size(); ++j) {
      reported[joint_of[j]] = true;
      std::memcpy(&got[joint_of[j]][0][0], s["model"][j].get<std::vector<float>>().data(), sizeof(glm::mat4));
    }
    for (std::size_t j = 0; j < skeleton.joint_count(); ++j) {
      const auto joint = static_cast<sinew::JointIndex>(j);
      const std::string name = skeleton.names()[j];
      if (!reported[j]) continue;
      if (!in_subtree(skeleton, joint, abdomen)) {
        // Mask weight 0: the walk's pose, the matrices as local_to_model makes them.
        for (int c = 0; c < 4; ++c) {
          for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[j][c][r], walk_model[j][c][r], tolerance(walk_model[j][c][r])) << name;
        }
      } else if (joint != abdomen && !in_subtree(skeleton, joint, neck)) {
        // Mask weight 1, model-space rotations: the layer's model-space orientation.
        for (int c = 0; c < 3; ++c) {
          const float d = glm::length(axis(got[j], c) - axis(layer_model[j], c));
          EXPECT_LT(d, 1e-4f) << name << " axis " << c;
        }
      }
    }
    // Neck and head: the layer's local pose (weight 1 under a weight-1 torso) plus w times the
    // Yes delta against its first frame, on the torso as the run placed it.
    const auto w = static_cast<float>(nod_weights[k]);
    glm::mat4 parent = got[torso];
    for (const sinew::JointIndex j : {neck, head}) {
      sinew::Transform t = layer[j];
      t.translation += w * (yes[j].translation - yes_first[j].translation);
      t.scale *= glm::vec3(1.0f) + w * (yes[j].scale / yes_first[j].scale - glm::vec3(1.0f));
      t.rotation = glm::normalize(t.rotation * power(glm::inverse(yes_first[j].rotation) * yes[j].rotation, w));
      parent = parent * sinew::matrix_from_transform(t);
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
          EXPECT_NEAR(got[j][c][r], parent[c][r], tolerance(parent[c][r])) << skeleton.names()[j] << " [" << c << "][" << r << "]";
        }
      }
    }
    // The check above means something: when the nod is on, its delta turns the neck or head by
    // more than a degree at these times (Yes at 0.77 s and 0.80 s: about 17 degrees).
    if (w > 0.0f) {
      float most = 0.0f;
      for (const sinew::JointIndex j : {neck, head}) {
        const glm::quat delta = glm::inverse(yes_first[j].rotation) * yes[j].rotation;
        most = std::max(most, 2.0f * std::acos(std::min(1.0f, std::abs(delta.w))));
      }
      EXPECT_GT(most, glm::radians(1.0f));
    }
  }
}

}  // namespace
