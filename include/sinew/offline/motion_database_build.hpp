// Building a motion-matching database (offline): every clip sampled at the schema's key rate, each
// searchable key's raw feature vector computed in the character's ground frame, then per-channel
// statistics and normalisation (docs/motion-matching.md, every formula).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <span>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/motion_database.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/motion_schema.hpp"

namespace sinew {

// A channel group whose scale (the mean of its dims' standard deviations, in the channel's unit:
// model-space length, length per second, or none for directions) is below this has no variance:
// the build fails naming the channel rather than dividing by (nearly) zero.
inline constexpr double kMotionMinGroupScale = 1e-6;

// Called after each clip with (clips done, clip count).
using MotionBuildProgress = std::function<void(std::size_t, std::size_t)>;

// The database of `clips` (all on `skeleton`) under `schema`. Errors start with the schema's file
// and name the field (a joint the skeleton lacks: the channel's JSON pointer), the clip, or the
// channel group without variance.
Result<MotionDatabase> build_motion_database(const MotionSchema& schema, const Skeleton& skeleton, std::span<const Clip> clips,
                                             const MotionBuildProgress& progress = {});

// Fills desc.mean and desc.scale from desc.raw_features (frames x the channels' dims) by the
// documented rule (per-dim mean and population deviation in double, group scale = mean deviation
// of the group's dims, scale = weight / group scale); channels with an empty group get their own
// name as group. Fails, naming channel_names[c] (a JSON pointer; "channel c" when absent), for a
// group whose scale is below kMotionMinGroupScale. For databases whose features come from
// elsewhere (Python, NumPy).
std::optional<Error> normalise_motion_features(MotionDatabaseDesc& desc, std::span<const std::string> channel_names = {});

// Number of keys of a clip sampled at `rate_hz`: key k at time k / rate for every k with
// k / rate <= duration + 1e-4 s.
std::uint32_t motion_key_count(const Clip& clip, float rate_hz);

}  // namespace sinew
