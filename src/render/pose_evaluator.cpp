#include "sinew/render/pose_evaluator.hpp"

#include <algorithm>

#include "sinew/runtime/pose_ops.hpp"

namespace sinew::render {

PoseEvaluator::PoseEvaluator(const Skeleton& skeleton)
    : skeleton_(&skeleton),
      local_(skeleton.rest_local().begin(), skeleton.rest_local().end()),
      model_from_joint_(skeleton.joint_count(), glm::mat4(1.0f)) {
  update_model();
}

void PoseEvaluator::evaluate_rest() {
  const auto rest = skeleton_->rest_local();
  std::copy(rest.begin(), rest.end(), local_.begin());
  update_model();
}

void PoseEvaluator::evaluate(const Clip& clip, float time_s) {
  if (cache_.clip() != &clip) cache_.reset(clip);
  sample_clip(clip, skeleton_->rest_local(), time_s, cache_, local_);
  update_model();
}

void PoseEvaluator::set_local(std::span<const Transform> local) {
  std::copy_n(local.begin(), std::min(local.size(), local_.size()), local_.begin());
  update_model();
}

void PoseEvaluator::update_model() { local_to_model(skeleton_->parents(), local_, model_from_joint_); }

}  // namespace sinew::render
