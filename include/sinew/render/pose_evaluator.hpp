// PoseEvaluator: a skeleton's local and model-space pose at a clip time, buffers sized once.
#pragma once

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::render {

class PoseEvaluator {
 public:
  explicit PoseEvaluator(const Skeleton& skeleton);

  // The rest pose.
  void evaluate_rest();
  // `clip` at `time_s` seconds since clip start (clamped to the clip's duration).
  void evaluate(const Clip& clip, float time_s);
  // A local pose from elsewhere (a graph, a driver): one Transform per joint, parent space.
  void set_local(std::span<const Transform> local);

  std::span<const Transform> local() const { return local_; }  // parent space
  std::span<const glm::mat4> model_from_joint() const { return model_from_joint_; }

 private:
  void update_model();
  const Skeleton* skeleton_;
  SamplingCache cache_;
  std::vector<Transform> local_;
  std::vector<glm::mat4> model_from_joint_;
};

}  // namespace sinew::render
