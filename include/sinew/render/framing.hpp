// Bounds of a model over a whole clip, so that a camera framed once keeps the animation in view.
#pragma once

#include "sinew/render/bounds.hpp"
#include "sinew/render/model_desc.hpp"
#include "sinew/runtime/clip.hpp"

namespace sinew::render {

// The union of posed_bounds at `sample_count` evenly spaced times over [0, duration] of `clip`
// (the rest pose when `clip` is null). A model without vertices (a BVH file, a skeleton-only FBX)
// is bounded by its joint positions instead. Needs model.skeleton.
Bounds animated_bounds(const ModelDesc& model, const Clip* clip, int sample_count = 16);

}  // namespace sinew::render
