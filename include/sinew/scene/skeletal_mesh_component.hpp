// SkeletalMeshComponent: a character's meshes posed by its AnimationComponent. Produces one
// skinning palette per skin each frame, and carries the RenderModel a host draws it with.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/render/model_desc.hpp"
#include "sinew/runtime/transform.hpp"
#include "sinew/scene/component.hpp"

namespace sinew::render {
class RenderModel;  // render_model.hpp: the GPU copy, made by Renderer::upload
}  // namespace sinew::render

namespace sinew::scene {

class AnimationComponent;
class SceneComponent;

// Ticks in kSkinning: palette(k)[j] = model_pose[skin_k.joints[j]] * skin_k.inverse_bind[j]
// (runtime compute_skinning_palette) for every skin of the model.
class SkeletalMeshComponent final : public Component {
 public:
  // `model` is borrowed (the importer's Asset or data built in code) and must outlive the
  // component; model.skeleton must have the animation's joint count. `scene` may be nullptr
  // (the model then sits at the world origin). Sizes every palette here, once.
  SkeletalMeshComponent(const AnimationComponent& animation, const SceneComponent* scene,
                        const render::ModelDesc& model);
  ~SkeletalMeshComponent() override;

  const char* kind_name() const override { return "skeletal_mesh"; }
  void tick(TickPhase phase, double dt_s) override;

  const render::ModelDesc& model() const { return model_; }
  const AnimationComponent& animation() const { return *animation_; }

  // Palettes of the last kSkinning tick (bind pose matrices before the first).
  std::size_t skin_count() const { return palettes_.size(); }
  std::span<const glm::mat4> palette(std::size_t skin) const { return palettes_[skin]; }
  // All of them, one span per skin: what draw_world hands to Renderer::draw_model.
  std::span<const std::span<const glm::mat4>> palettes() const { return palettes_; }
  // The pose the renderer takes (Renderer::draw_model): the animation's model_from_joint.
  std::span<const glm::mat4> model_from_joint() const;

  // Where the model sits in the actor (identity by default: model space = actor space).
  const Transform& actor_from_model() const { return actor_from_model_; }
  void set_actor_from_model(const Transform& actor_from_model) { actor_from_model_ = actor_from_model; }
  // world_from_actor (the scene component's) * actor_from_model.
  glm::mat4 world_from_model() const;

  // The GPU copy a host uploaded with Renderer::upload(model()); borrowed, may be nullptr (no GL,
  // tests). draw_world skips meshes without one.
  render::RenderModel* render_model() const { return render_model_; }
  void set_render_model(render::RenderModel* render_model) { render_model_ = render_model; }
  bool visible() const { return visible_; }
  void set_visible(bool visible) { visible_ = visible; }

 private:
  const AnimationComponent* animation_;
  const SceneComponent* scene_;
  render::ModelDesc model_;
  std::vector<glm::mat4> palette_storage_;          // every skin's palette, back to back
  std::vector<std::span<const glm::mat4>> palettes_;  // per skin, into palette_storage_
  Transform actor_from_model_;
  render::RenderModel* render_model_ = nullptr;
  bool visible_ = true;
};

}  // namespace sinew::scene
