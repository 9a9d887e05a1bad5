#include "sinew/scene/draw.hpp"

#include "sinew/scene/skeletal_mesh_component.hpp"

namespace sinew::scene {

void draw_world(const World& world, render::Renderer& renderer, const render::DrawOptions& options) {
  world.for_each_actor([&](const Actor& actor) {
    for (const auto& component : actor.components()) {
      const auto* mesh = dynamic_cast<const SkeletalMeshComponent*>(component.get());
      if (mesh == nullptr || !mesh->enabled() || !mesh->visible() || mesh->render_model() == nullptr) continue;
      // The palettes of the skinning tick: the renderer computes none of its own.
      renderer.draw_model(*mesh->render_model(), mesh->model_from_joint(), mesh->palettes(), mesh->world_from_model(),
                          options);
    }
  });
}

}  // namespace sinew::scene
