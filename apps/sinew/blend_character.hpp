// The per-character work of `sinew bench`: sample two clips forward, blend them, convert to model
// space and build the skinning palettes. All buffers are sized at construction; update() does no
// allocation and no I/O.
#pragma once

#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::cli {

class BlendCharacter {
 public:
  BlendCharacter(const Asset& asset, const Clip& a, const Clip& b, float weight_b, float start_time_s)
      : asset_(&asset), clip_a_(&a), clip_b_(&b), cache_a_(a), cache_b_(b), weight_b_(weight_b),
        time_s_(start_time_s) {
    const std::size_t n = asset.skeleton.joint_count();
    local_a_.resize(n);
    local_b_.resize(n);
    local_.resize(n);
    model_.resize(n);
    for (const Skin& skin : asset.skins) palettes_.emplace_back(skin.joints.size());
  }

  // Advances by dt_s and evaluates the frame. Both clips loop.
  void update(double dt_s) {
    time_s_ += dt_s;
    const Skeleton& s = asset_->skeleton;
    sample_clip(*clip_a_, s.rest_local(), loop_time(*clip_a_), cache_a_, local_a_);
    sample_clip(*clip_b_, s.rest_local(), loop_time(*clip_b_), cache_b_, local_b_);
    blend_two(local_a_, local_b_, weight_b_, local_);
    local_to_model(s.parents(), local_, model_);
    for (std::size_t k = 0; k < palettes_.size(); ++k) {
      compute_skinning_palette(asset_->skins[k], model_, palettes_[k]);
    }
  }

  const std::vector<glm::mat4>& model() const { return model_; }
  const std::vector<std::vector<glm::mat4>>& palettes() const { return palettes_; }

 private:
  float loop_time(const Clip& clip) const {
    const double d = clip.duration_s();
    if (d <= 0.0) return 0.0f;
    return static_cast<float>(time_s_ - d * static_cast<double>(static_cast<long long>(time_s_ / d)));
  }

  const Asset* asset_;
  const Clip* clip_a_;
  const Clip* clip_b_;
  SamplingCache cache_a_, cache_b_;
  float weight_b_;
  double time_s_;
  std::vector<Transform> local_a_, local_b_, local_;
  std::vector<glm::mat4> model_;
  std::vector<std::vector<glm::mat4>> palettes_;
};

}  // namespace sinew::cli
