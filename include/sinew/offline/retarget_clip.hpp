// Retargeted clips: a source clip baked through a Retargeter into a clip of the target skeleton,
// and the quality figures of a retarget (foot skate during source contacts, the largest per-frame
// rotation change, bone-direction agreement per chain). Rules: docs/retargeting.md, "Baking" and
// "Quality report".
#pragma once

#include <string>
#include <vector>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/retarget.hpp"

namespace sinew::offline {

// Samples `source_clip` at k / rate_hz (k = 0 .. floor(duration * rate), and the duration itself
// when it is not on the grid), retargets each pose in order (reset first; dt = the step), and
// writes a LINEAR clip named `name` (empty: the source clip's name) on the target skeleton: a
// rotation track for every joint whose local rotation leaves its rest at some key, a translation
// track for every joint whose local translation does.
Result<Clip> bake_retargeted_clip(Retargeter& retargeter, const Clip& source_clip, float rate_hz, const std::string& name = {});

// Foot speeds in the report are also given in cm/s of a character whose hip height is this many
// centimetres (a 1.75 m adult): speed in hip heights per second x 93, so that rigs in metres,
// centimetres or inches compare.
inline constexpr float kReportHipHeightCm = 93.0f;

struct ChainQuality {
  std::string name;
  float mean_direction_deg = 0.0f;  // mean angle between C (source bone) and target bone, model space
  float max_direction_deg = 0.0f;
  int bones = 0;  // target bones compared (0: a chain of one joint on a side, nothing to compare)
};
struct FootQuality {
  std::string chain;
  int planted_frames = 0;            // frame steps where the source end is planted at both ends
  float source_speed = 0.0f;         // mean horizontal speed over them, source units per second
  float target_speed = 0.0f;         // target units per second
  float source_speed_hips = 0.0f;    // the same in hip heights per second
  float target_speed_hips = 0.0f;
};
struct RetargetQuality {
  std::string clip;
  float rate_hz = 120.0f;
  float hip_height_ratio = 1.0f;
  float max_source_step_deg = 0.0f;  // largest per-frame change of a source joint's local rotation
  float max_target_step_deg = 0.0f;  // the same on the target (after IK)
  std::string max_target_step_joint;
  std::vector<FootQuality> feet;
  std::vector<ChainQuality> chains;
};

// Plays `source_clip` through `retargeter` at `rate_hz` (reset first) and measures.
RetargetQuality measure_retarget(Retargeter& retargeter, const Clip& source_clip, float rate_hz = 120.0f);

}  // namespace sinew::offline
