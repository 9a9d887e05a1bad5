// Drawing a World with the renderer: the host's side of the frame, after World::tick.
#pragma once

#include "sinew/render/renderer.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene {

// Draws every enabled, visible SkeletalMeshComponent that has a RenderModel, posed by its
// animation's model_from_joint and placed by world_from_model(). Call between the renderer's
// begin_frame and the end of the frame, on the GL context the RenderModels were uploaded on.
void draw_world(const World& world, render::Renderer& renderer, const render::DrawOptions& options = {});

}  // namespace sinew::scene
