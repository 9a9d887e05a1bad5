#include "sinew/scene/skeletal_mesh_component.hpp"

#include <cassert>

#include "sinew/runtime/skin.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/scene_component.hpp"

namespace sinew::scene {

SkeletalMeshComponent::SkeletalMeshComponent(const AnimationComponent& animation,
                                             const SceneComponent* scene, const render::ModelDesc& model)
    : Component(phase_bit(TickPhase::kSkinning), phase_bit(TickPhase::kSkinning)), animation_(&animation), scene_(scene), model_(model) {
  assert(model.skeleton != nullptr);
  assert(model.skeleton->joint_count() == animation.skeleton().joint_count());
  std::size_t total = 0;
  for (const Skin& skin : model.skins) total += skin.joints.size();
  palette_storage_.resize(total);
  palettes_.reserve(model.skins.size());
  std::size_t offset = 0;
  for (const Skin& skin : model.skins) {
    palettes_.push_back(std::span<const glm::mat4>(palette_storage_).subspan(offset, skin.joints.size()));
    offset += skin.joints.size();
  }
  tick(TickPhase::kSkinning, 0.0);  // the poses the animation holds now (rest before its first tick)
}

SkeletalMeshComponent::~SkeletalMeshComponent() = default;

std::span<const glm::mat4> SkeletalMeshComponent::model_from_joint() const {
  return animation_->model_pose();
}

glm::mat4 SkeletalMeshComponent::world_from_model() const {
  const glm::mat4 world_from_actor = scene_ != nullptr ? scene_->world_from_actor() : glm::mat4(1.0f);
  return world_from_actor * matrix_from_transform(actor_from_model_);
}

void SkeletalMeshComponent::tick(TickPhase phase, double /*dt_s*/) {
  if (phase != TickPhase::kSkinning) return;
  const std::span<const glm::mat4> model = animation_->model_pose();
  std::size_t offset = 0;
  for (const Skin& skin : model_.skins) {
    compute_skinning_palette(skin, model, std::span<glm::mat4>(palette_storage_).subspan(offset, skin.joints.size()));
    offset += skin.joints.size();
  }
}

}  // namespace sinew::scene
