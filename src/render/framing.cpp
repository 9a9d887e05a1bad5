#include "sinew/render/framing.hpp"

#include <algorithm>

#include "sinew/render/pose_evaluator.hpp"

namespace sinew::render {

Bounds animated_bounds(const ModelDesc& model, const Clip* clip, int sample_count) {
  if (model.skeleton == nullptr) return {};
  PoseEvaluator pose(*model.skeleton);
  if (clip == nullptr || clip->duration_s() <= 0.0f) {
    if (clip != nullptr) pose.evaluate(*clip, 0.0f);
    return posed_bounds(model, pose.model_from_joint());
  }
  Bounds bounds;
  const int count = std::max(sample_count, 2);
  for (int i = 0; i < count; ++i) {
    const float time_s = clip->duration_s() * static_cast<float>(i) / static_cast<float>(count - 1);
    pose.evaluate(*clip, time_s);
    bounds.extend(posed_bounds(model, pose.model_from_joint()));
  }
  return bounds;
}

}  // namespace sinew::render
