// Additive clips baked once (at bind time): a clip minus a constant reference pose, in local
// space, as a clip of deltas. Rules: docs/pose-operations.md, "Additive clips".
#pragma once

#include <span>
#include <string>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// The rest pose to sample an additive clip with: identity deltas (translation 0, rotation
// identity, scale ratio 1) for the joints it does not animate.
inline Transform identity_delta() { return Transform{}; }

// A clip whose sample at any time t equals make_additive(kLocal) of `clip` sampled at t (with
// `rest_local` for its unanimated joints) minus `reference_local`. Each track's keys are mapped
// with the same interpolation (exact for STEP, LINEAR and CUBICSPLINE, tangents included); a joint
// property the clip does not animate gets a one-key track when its rest value differs from the
// reference. Sample it with identity_delta() as every joint's rest value. Morph-weight tracks
// are not carried. Allocates (bind time). Errors name the clip and joint: a reference scale
// component of 0, or spans not of the skeleton's joint count.
Result<Clip> make_additive_clip(const Clip& clip, std::span<const Transform> rest_local,
                                std::span<const Transform> reference_local, std::string name);

}  // namespace sinew
