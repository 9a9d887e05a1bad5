// Contacts (docs/graph-format.md, "Contacts"): per named foot, whether the foot is planted, as a
// curve of each clip: derived from the raw clip by the documented rule or authored as time ranges
// in the clip's settings. They travel beside the pose as the graph's curves (Instance::curves()),
// weighted by the clip weights of the node asked (planted at >= 0.5).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::graph {

// Bounds (docs/graph-format.md, "Limits").
inline constexpr std::size_t kMaxContactFeet = 8;          // "contacts"/"feet"
inline constexpr std::size_t kMaxContactRanges = 4096;     // ranges of one foot in one clip's settings
inline constexpr double kContactSampleRate_hz = 60.0;      // the derivation's grid

// A foot: the name of its curve and the joint whose motion the derivation reads.
struct ContactFootDesc {
  std::string name;
  std::string joint;
};

// The derivation rule's settings (metres through the graph's meters_per_unit, seconds).
struct ContactRuleDesc {
  // Planted: slower than speed_threshold + speed_per_travel_speed * the joint's travel speed over
  // the clip (3D speed in model space of the raw clip; the travel speed is its horizontal
  // displacement from the first to the last sample over the duration).
  double speed_threshold_m_s = 0.15;
  double speed_per_travel_speed = 0.0;
  double height_band_m = 0.05;        // and at most this far above the joint's lowest height in the clip
  double min_run_s = 0.1;             // runs shorter than this are dropped (except at the clip's ends)
};

// The top-level "contacts" object of a version 2 file.
struct ContactsDesc {
  std::vector<ContactFootDesc> feet;
  ContactRuleDesc rule;
};

// A clip's authored contacts for one foot: [start, end] ranges in clip seconds, replacing the
// derived curve of that foot in that clip.
struct ClipContactDesc {
  std::string foot;
  std::vector<std::array<double, 2>> ranges;
};

// The derived ranges of `joint` in `clip` (seconds, sorted, disjoint), by the rule. `rest_local`
// fills joints the clip does not animate. Allocates (bind time).
std::vector<std::array<double, 2>> derive_contact_ranges(const Clip& clip, std::span<const Transform> rest_local,
                                                         std::span<const JointIndex> parents, JointIndex joint,
                                                         const ContactRuleDesc& rule, double meters_per_unit);

// 1 when `time_s` lies in one of the sorted ranges (ends included), else 0.
float contact_at(std::span<const std::array<float, 2>> ranges, double time_s);

}  // namespace sinew::graph
