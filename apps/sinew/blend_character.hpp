// The per-character work of `sinew bench`: sample two clips (forward, or at random times), blend
// them, convert to model space and build the skinning palettes. BlendCharacter samples Clips
// (their keys), CompressedBlendCharacter CompressedClips (`sinew bench --compressed`); the two
// differ only in their cursors (ClipSampling below).
//
// A character owns only what lasts from one frame to the next: its clock, its sampling cursors
// and its palettes (state_bytes()). The poses a frame passes through (both clips' local poses,
// the blend, the model matrices) live in a BlendScratch that every character updated on the same
// thread shares, so a crowd's memory is its cursors and palettes. All buffers are sized at
// construction; update() and update_random() do no allocation and no I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/compressed_clip.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::cli {

// One thread's poses for the frame of any character of `skeleton`.
struct BlendScratch {
  explicit BlendScratch(const Skeleton& skeleton)
      : local_a(skeleton.joint_count()), local_b(skeleton.joint_count()), model(skeleton.joint_count()) {}
  std::size_t bytes() const {
    return sizeof(*this) + (local_a.capacity() + local_b.capacity()) * sizeof(Transform) +
           model.capacity() * sizeof(glm::mat4);
  }
  std::vector<Transform> local_a, local_b;  // clip A's pose, then the blend; clip B's pose
  std::vector<glm::mat4> model;
};

// The cursors of one kind of clip and the caller-owned storage they point into.
template <class ClipT>
struct ClipSampling;
template <>
struct ClipSampling<Clip> {  // a cursor group per track group (sampler.hpp)
  using Cursors = SamplingCursors;
  using Storage = CursorGroup;
  static std::size_t storage_size(const Clip& clip) { return SamplingCursors::group_count(clip); }
  static Cursors bind(const Clip& clip, std::span<Storage> storage) { return SamplingCursors::bind(clip, storage); }
};
template <>
struct ClipSampling<CompressedClip> {  // two decoded samples per animated track (compressed_clip.hpp)
  using Cursors = CompressedCursors;
  using Storage = glm::vec4;
  static std::size_t storage_size(const CompressedClip& clip) { return CompressedCursors::storage_size(clip); }
  static Cursors bind(const CompressedClip& clip, std::span<Storage> storage) { return CompressedCursors::bind(clip, storage); }
};

template <class ClipT>
class BasicBlendCharacter {
  using Sampling = ClipSampling<ClipT>;
  using Storage = typename Sampling::Storage;

 public:
  // `seed` starts the character's own random sequence (update_random).
  BasicBlendCharacter(const Asset& asset, const ClipT& a, const ClipT& b, float weight_b, double start_time_s,
                      std::uint32_t seed = 1)
      : asset_(&asset), weight_b_(weight_b), seed_(seed), time_s_(start_time_s) {
    const std::size_t storage_a = Sampling::storage_size(a);
    cursor_storage_.resize(storage_a + Sampling::storage_size(b));
    cursors_a_ = Sampling::bind(a, std::span<Storage>(cursor_storage_).first(storage_a));
    cursors_b_ = Sampling::bind(b, std::span<Storage>(cursor_storage_).subspan(storage_a));
    std::size_t total = 0;
    for (const Skin& skin : asset.skins) total += skin.joints.size();
    palettes_.resize(total);
  }
  // The cursors point into cursor_storage_, which a copy would not carry along; moves keep the buffer.
  BasicBlendCharacter(BasicBlendCharacter&&) noexcept = default;
  BasicBlendCharacter& operator=(BasicBlendCharacter&&) noexcept = default;
  BasicBlendCharacter(const BasicBlendCharacter&) = delete;
  BasicBlendCharacter& operator=(const BasicBlendCharacter&) = delete;

  // Advances by dt_s and evaluates the frame. Both clips loop.
  void update(double dt_s, BlendScratch& scratch) {
    time_s_ += dt_s;
    evaluate(loop_time(*cursors_a_.clip), loop_time(*cursors_b_.clip), scratch);
  }

  // Evaluates both clips at times drawn uniformly from [0, duration): the times jump every frame,
  // so nearly every track's cursor misses and searches (compressed: decodes two samples) (the
  // random-access figure). The
  // generator is the ozz harness's LCG, one sequence per character.
  void update_random(BlendScratch& scratch) {
    const float ratio_a = next_ratio();
    const float ratio_b = next_ratio();
    evaluate(ratio_a * static_cast<float>(cursors_a_.clip->duration_s()),
             ratio_b * static_cast<float>(cursors_b_.clip->duration_s()), scratch);
  }

  // Every skin's palette of the last update, back to back in the asset's skin order.
  std::span<const glm::mat4> palettes() const { return palettes_; }
  // Bytes this character holds between frames: the object, its cursors and its palettes.
  std::size_t state_bytes() const {
    return sizeof(*this) + cursor_storage_.capacity() * sizeof(Storage) + palettes_.capacity() * sizeof(glm::mat4);
  }

 private:
  void evaluate(float time_a_s, float time_b_s, BlendScratch& scratch) {
    const Skeleton& s = asset_->skeleton;
    sample_clip(*cursors_a_.clip, s.rest_local(), time_a_s, cursors_a_, scratch.local_a);
    sample_clip(*cursors_b_.clip, s.rest_local(), time_b_s, cursors_b_, scratch.local_b);
    blend_two(scratch.local_a, scratch.local_b, weight_b_, scratch.local_a);
    local_to_model(s.parents(), scratch.local_a, scratch.model);
    std::size_t offset = 0;
    for (const Skin& skin : asset_->skins) {
      compute_skinning_palette(skin, scratch.model, std::span<glm::mat4>(palettes_).subspan(offset, skin.joints.size()));
      offset += skin.joints.size();
    }
  }
  float loop_time(const ClipT& clip) const {
    const double d = static_cast<double>(clip.duration_s());
    if (d <= 0.0) return 0.0f;
    return static_cast<float>(time_s_ - d * static_cast<double>(static_cast<long long>(time_s_ / d)));
  }
  float next_ratio() {  // [0, 1)
    seed_ = seed_ * 1664525u + 1013904223u;
    return static_cast<float>(seed_ >> 8) / static_cast<float>(1u << 24);
  }

  const Asset* asset_;
  typename Sampling::Cursors cursors_a_, cursors_b_;
  float weight_b_;
  std::uint32_t seed_;
  double time_s_;
  std::vector<Storage> cursor_storage_;  // both clips' cursors
  std::vector<glm::mat4> palettes_;      // every skin's palette
};

using BlendCharacter = BasicBlendCharacter<Clip>;
using CompressedBlendCharacter = BasicBlendCharacter<CompressedClip>;

}  // namespace sinew::cli
