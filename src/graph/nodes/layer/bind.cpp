// Binding, layer parts: bone mask weights per joint, the layer root joint, and each additive's
// reference pose and baked clip (docs/graph-format.md, "Bone masks", "Layers", "Additive").
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "bind_steps.hpp"
#include "sinew/runtime/additive_clip.hpp"
#include "sinew/runtime/bone_mask.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::graph {
using detail::quoted;
namespace {


}  // namespace

std::optional<Error> BindSteps::layers(Binding& b) {
  const Definition& def = *b.definition_;
  const Skeleton& skeleton = *b.skeleton_;
  const std::string& source = def.source();
  const std::size_t n = skeleton.joint_count();
  const auto no_joint = [&](const std::string& path, const std::string& name) {
    return Error{source + ": " + path + ": the skeleton has no joint " + quoted(name)};
  };

  b.mask_weights_.assign(def.masks().size() * n, 0.0f);
  for (std::size_t m = 0; m < def.masks().size(); ++m) {
    const MaskNode& mask = def.masks()[m];
    const std::span<float> weights = std::span<float>(b.mask_weights_).subspan(m * n, n);
    if (!mask.desc.branch.empty()) {
      const JointIndex root = skeleton.find(mask.desc.branch);
      if (root == kNoJoint) return no_joint(mask.json_path + "/branch", mask.desc.branch);
      fill_branch_mask(skeleton.parents(), root, mask.desc.blend_depth, weights);
    }
    // Listed joints override the branch's weight.
    for (std::size_t j = 0; j < mask.desc.joints.size(); ++j) {
      const MaskJointDesc& entry = mask.desc.joints[j];
      const JointIndex joint = skeleton.find(entry.joint);
      if (joint == kNoJoint) return no_joint(mask.json_path + "/joints/" + std::to_string(j) + "/joint", entry.joint);
      weights[joint] = static_cast<float>(entry.weight);
    }
  }

  b.layer_root_joint_ = 0;
  if (!def.layers().empty() && !def.root_motion_joint().empty()) {
    b.layer_root_joint_ = skeleton.find(def.root_motion_joint());
    if (b.layer_root_joint_ == kNoJoint) return no_joint("/root_motion_joint", def.root_motion_joint());
  }

  b.identity_pose_.assign(def.additives().empty() ? 0 : n, identity_delta());
  b.additive_references_.assign(def.additives().size() * n, Transform{});
  b.additive_clips_.clear();
  for (std::size_t a = 0; a < def.additives().size(); ++a) {
    const AdditiveNode& add = def.additives()[a];
    const std::uint32_t c = def.nodes()[add.clip_node].index;
    const Clip& clip = *b.clips_[c];
    const std::span<Transform> reference = std::span<Transform>(b.additive_references_).subspan(a * n, n);
    switch (add.reference.kind) {
      case AdditiveReferenceDesc::Kind::kFirstFrame: {
        SamplingCache cache(clip);
        sample_clip(clip, skeleton.rest_local(), 0.0f, cache, reference);
        break;
      }
      case AdditiveReferenceDesc::Kind::kRest:
        std::copy(skeleton.rest_local().begin(), skeleton.rest_local().end(), reference.begin());
        break;
      case AdditiveReferenceDesc::Kind::kClipFrame: {
        const long index = find_clip_index(*b.asset_clips_, add.reference.clip);
        if (index < 0) return Error{source + ": " + add.json_path + "/reference/clip: unknown clip " + quoted(add.reference.clip)};
        const Clip& ref = (*b.asset_clips_)[static_cast<std::size_t>(index)];
        if (add.reference.time_s > static_cast<double>(ref.duration_s())) {
          return Error{source + ": " + add.json_path + "/reference/time: " + std::to_string(add.reference.time_s) +
                       " s is after the end of clip " + quoted(ref.name()) + " (" + std::to_string(ref.duration_s()) +
                       " s)"};
        }
        SamplingCache cache(ref);
        sample_clip(ref, skeleton.rest_local(), static_cast<float>(add.reference.time_s), cache, reference);
        break;
      }
    }
    // The additive clip plays deltas: no root motion taken from it.
    b.root_motion_[c] = BoundRootMotion{};
    if (add.rotation_space == LayerSpace::kModel) continue;  // deltas made per frame against `reference`
    Result<Clip> baked = make_additive_clip(clip, skeleton.rest_local(), reference, clip.name() + " (additive)");
    if (!baked) return Error{source + ": " + add.json_path + "/clip: " + baked.error().message};
    b.additive_clips_.push_back(std::make_shared<const Clip>(std::move(baked).value()));
    b.clips_[c] = b.additive_clips_.back().get();
  }
  return {};
}

}  // namespace sinew::graph
