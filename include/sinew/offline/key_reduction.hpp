// Error-bounded key reduction (offline): drops the keys of a clip that interpolation between
// their neighbours reproduces within a virtual-vertex error bound (docs/clip-formats.md).
#pragma once

#include <cstddef>
#include <span>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/clip_error.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew {

struct KeyReductionSettings {
  // Largest virtual-vertex error allowed, in the skeleton's length unit (metres for glTF).
  // ozz-animation's default: 1 mm on vertices 10 cm from each joint.
  float tolerance_m = 0.001f;
  float virtual_vertex_distance_m = 0.1f;  // d of the metric: vertices at d along each joint axis
};

struct KeyReduction {
  Clip clip;                     // the reduced clip (same name, duration and interpolations)
  std::size_t keys_before = 0;   // Clip::key_count() of the source (morph weights included)
  std::size_t keys_after = 0;    // Clip::key_count() of the result
  // measure_clip_error of the result against the source over error_sample_times(source): on the
  // source's key times and midway between them. max_m <= tolerance_m always holds.
  ClipError error;
  int passes = 0;  // reductions tried (each pass halves or more the per-track budget)
};

// Reduces the joint tracks of `clip`, one track at a time:
//  - LINEAR tracks: Ramer-Douglas-Peucker on the keys (first and last kept; a key is kept when
//    interpolating between the kept keys around it misses it by more than the track's budget),
//    or a single key when every key is within the budget of the first;
//  - STEP tracks: a key is dropped when its value is within the budget of the last kept key;
//  - CUBICSPLINE tracks and morph-weight tracks are copied unchanged (dropping a Hermite key would
//    need new tangents; weights move no virtual vertex).
// A track's error is estimated as the motion of the farthest virtual vertex of its joint's
// subtree (the lever arm, measured over the clip): rotation by the chord 2 r sin(angle / 2),
// translation by its length times the parent's scale, scale by its relative change times r.
// The whole clip is then measured with measure_clip_error; while its max exceeds the tolerance
// (errors of ancestors add up), the per-track budget shrinks and the reduction runs again. If no
// budget meets it, the source is returned with every key. Kept keys are bit-identical to the
// source's. `rest_local` has the skeleton's joint count (what sampling fills unanimated
// properties with). Fails when the settings are not finite and positive.
Result<KeyReduction> reduce_keys(const Skeleton& skeleton, std::span<const Transform> rest_local,
                                 const Clip& clip, const KeyReductionSettings& settings = {});

}  // namespace sinew
