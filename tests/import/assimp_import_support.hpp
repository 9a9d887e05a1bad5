// Shared by the assimp_import_*_test.cpp files: loading through Assimp, poses, and the checks the
// FBX and COLLADA tests both make (rest pose against bind pose, normalised weights, warnings).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "../../src/import/assimp/assimp_importer.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::assimp_test {

inline const std::filesystem::path kAssets = SINEW_ASSETS_DIR;
inline constexpr float kDurationTolerance_s = 1e-3f;
inline constexpr float kRelativeTolerance = 1e-3f;  // of the model's size

inline Asset load(const std::filesystem::path& file, const ImportOptions& options = {}) {
  auto asset = import_with_assimp(file, options);
  EXPECT_TRUE(asset.ok()) << (asset.ok() ? "" : asset.error().message);
  return asset.ok() ? std::move(asset.value()) : Asset{};
}

inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("sinew_assimp_test_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::vector<glm::mat4> model_at(const Asset& a, const Clip* clip, float t_s) {
  std::vector<Transform> local(a.skeleton.rest_local().begin(), a.skeleton.rest_local().end());
  if (clip != nullptr) {
    SamplingCache cache(*clip);
    sample_clip(*clip, a.skeleton.rest_local(), t_s, cache, local);
  }
  std::vector<glm::mat4> model(a.skeleton.joint_count());
  local_to_model(a.skeleton.parents(), local, model);
  return model;
}

inline float bbox_diagonal(const std::vector<glm::vec3>& points) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

inline const Clip* clip_named(const Asset& a, const std::string& name) {
  auto i = a.find_clip(name);
  return i ? &a.clips[*i] : nullptr;
}

inline void expect_names_present(const Asset& a, const std::vector<std::string>& names, const std::string& file) {
  for (const std::string& n : names) EXPECT_NE(a.skeleton.find(n), kNoJoint) << file << ": joint '" << n << "' missing";
}

// The rest pose against the bind pose. Skinned vertices land at M * v at bind time, M being the
// model matrix of `bind_node`: the mesh node for FBX (Assimp's offsets are relative to it); for
// COLLADA the skin's own frame (bind shape matrix), which here is the Armature node's. A joint
// whose rest model matrix equals its bind matrix has palette entry M; every vertex weighted only
// to such joints must land at M * v within 1e-3 of the model size. Files saved in a pose differ
// from their bind pose for some joints (FBX Lcl transforms are the pose at save time); those are
// counted, and their counts pinned, so a change shows.
struct RestVsBind {
  std::size_t joints_at_bind = 0;
  std::size_t joints_posed = 0;
  std::size_t vertices_checked = 0;
  std::size_t vertices = 0;
};

inline RestVsBind check_rest_against_bind(const Asset& a, const std::string& bind_node) {
  RestVsBind r;
  const JointIndex node = a.skeleton.find(bind_node);
  EXPECT_NE(node, kNoJoint) << bind_node;
  if (node == kNoJoint) return r;
  const std::vector<glm::mat4> model = model_at(a, nullptr, 0.0f);
  const glm::mat4& m = model[static_cast<std::size_t>(node)];
  for (const Mesh& mesh : a.meshes) {
    if (mesh.skin < 0) continue;
    const Skin& skin = a.skins[static_cast<std::size_t>(mesh.skin)];
    std::vector<glm::mat4> palette(skin.joints.size());
    compute_skinning_palette(skin, model, palette);
    std::vector<glm::vec3> out(mesh.positions.size()), expected(mesh.positions.size());
    skin_vertices(mesh.positions, {}, mesh.influences, palette, out, {});
    for (std::size_t v = 0; v < out.size(); ++v) expected[v] = glm::vec3(m * glm::vec4(mesh.positions[v], 1.0f));
    const float size = bbox_diagonal(expected);
    const float tolerance = kRelativeTolerance * size;
    std::vector<bool> at_bind(skin.joints.size());
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
      float worst = 0.0f;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, glm::length(glm::vec3(palette[k][c] - m[c])) / glm::length(glm::vec3(m[c])));
      const float worst_t = glm::length(glm::vec3(palette[k][3] - m[3])) / size;
      at_bind[k] = worst < 1e-3f && worst_t < kRelativeTolerance;
      ++(at_bind[k] ? r.joints_at_bind : r.joints_posed);
    }
    const InfluenceSet& set = mesh.influences[0];
    for (std::size_t v = 0; v < out.size(); ++v) {
      ++r.vertices;
      bool rigid = true;
      for (int c = 0; c < 4; ++c) rigid = rigid && (set.weights[v][c] == 0.0f || at_bind[set.joints[v][c]]);
      if (!rigid) continue;
      ++r.vertices_checked;
      EXPECT_LT(glm::length(out[v] - expected[v]), tolerance) << mesh.name << " vertex " << v;
    }
  }
  EXPECT_GT(r.vertices_checked, r.vertices / 2) << "too few vertices weighted to joints at their bind pose";
  return r;
}

inline void expect_weights_normalised(const Asset& a) {
  for (const Mesh& mesh : a.meshes) {
    if (mesh.skin < 0) continue;
    ASSERT_EQ(mesh.influences.size(), 1u);
    const InfluenceSet& set = mesh.influences[0];
    const std::size_t joints = a.skins[static_cast<std::size_t>(mesh.skin)].joints.size();
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec4 w = set.weights[v];
      EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f) << mesh.name << " vertex " << v;
      for (int c = 0; c < 4; ++c) {
        EXPECT_GE(w[c], 0.0f);
        EXPECT_LT(set.joints[v][c], joints);
      }
    }
  }
}

inline bool has_warning(const Asset& a, const std::string& part) {
  return std::any_of(a.warnings.begin(), a.warnings.end(), [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

}  // namespace sinew::assimp_test
