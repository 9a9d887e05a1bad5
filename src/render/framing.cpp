#include "sinew/render/framing.hpp"

#include <algorithm>

#include "sinew/render/pose_evaluator.hpp"

namespace sinew::render {

namespace {

// The mesh bounds of the pose, or the joint positions for a model without vertices (a BVH file,
// a skeleton-only FBX).
Bounds pose_bounds(const ModelDesc& model, const PoseEvaluator& pose, bool vertices) {
  if (vertices) return posed_bounds(model, pose.model_from_joint());
  Bounds bounds;
  for (const glm::mat4& model_from_joint : pose.model_from_joint()) bounds.extend(glm::vec3(model_from_joint[3]));
  return bounds;
}

}  // namespace

bool has_vertices(const ModelDesc& model) {
  return std::any_of(model.meshes.begin(), model.meshes.end(), [](const Mesh& m) { return !m.positions.empty(); });
}

Bounds animated_bounds(const ModelDesc& model, const Clip* clip, int sample_count) {
  if (model.skeleton == nullptr) return {};
  const bool vertices = has_vertices(model);
  PoseEvaluator pose(*model.skeleton);
  if (clip == nullptr || clip->duration_s() <= 0.0f) {
    if (clip != nullptr) pose.evaluate(*clip, 0.0f);
    return pose_bounds(model, pose, vertices);
  }
  Bounds bounds;
  const int count = std::max(sample_count, 2);
  for (int i = 0; i < count; ++i) {
    const float time_s = clip->duration_s() * static_cast<float>(i) / static_cast<float>(count - 1);
    pose.evaluate(*clip, time_s);
    bounds.extend(pose_bounds(model, pose, vertices));
  }
  return bounds;
}

}  // namespace sinew::render
