// Curves (docs/graph-format.md, "Curves"): named float values that travel with the pose through
// every node of a graph. A graph's curve set is the contact feet, the curves authored per clip in
// the graph file, the names its masks, conditions and modify_curves nodes give, and the morph
// targets of the asset's meshes (named by the mesh's target names, else "<mesh>#<target>").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sinew/runtime/clip.hpp"

namespace sinew::graph {

inline constexpr std::uint32_t kNoCurve = 0xFFFFFFFFu;

// Bounds (docs/graph-format.md, "Limits").
inline constexpr std::size_t kMaxCurves = 1024;           // curves of one binding
inline constexpr std::size_t kMaxCurveKeys = 100000;      // keys of one authored curve
inline constexpr std::size_t kMaxClipCurves = 256;        // authored curves of one "clips" entry
inline constexpr std::size_t kMaxMaskCurves = 1024;       // curves one mask names

// A curve authored on a clip (a "clips" entry's "curves"): keys at clip seconds, interpolated as
// glTF interpolates a scalar (STEP, LINEAR, or CUBICSPLINE with values as in-tangent, value,
// out-tangent triplets per key). It replaces the clip's own value of that curve (a morph track's).
struct CurveKeysDesc {
  std::string name;
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<float> times_s;  // strictly increasing, >= 0
  std::vector<float> values;   // one per key, three per key for CUBICSPLINE
};

// A mask's weight for one curve (a mask's "curves").
struct MaskCurveDesc {
  std::string name;
  double weight = 1.0;
};

// One scalar key series: `key_count` times, values at values[(key * parts + part) * stride +
// component] (parts 3 for CUBICSPLINE: in-tangent, value, out-tangent; else 1).
struct ScalarKeys {
  const float* times = nullptr;
  const float* values = nullptr;
  std::uint32_t key_count = 0;
  std::uint32_t stride = 1;
  std::uint32_t component = 0;
  Interpolation interpolation = Interpolation::kLinear;
};

// The series at `time_s`, clamped to its first and last keys: STEP holds the last key at or
// before the time, LINEAR lerps, CUBICSPLINE is the Hermite of glTF 2.0 §3.11 (tangents scaled by
// the key interval). No allocation; a binary search.
float sample_scalar_keys(const ScalarKeys& keys, float time_s);

}  // namespace sinew::graph
