// The limits every graph and script must respect (docs/graph-format.md, "Limits"). They keep
// loading, compiling and each frame bounded in time, memory and stack for any input; real graphs
// stay far below them. Exceeding one is an error naming the file and the JSON pointer.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sinew::graph {

// JSON text (graphs and scripts): arrays/objects nested at most this deep.
inline constexpr std::size_t kMaxJsonDepth = 128;

// Declared counts of a graph.
inline constexpr std::size_t kMaxParameters = 65535;   // ParamIndex is 16 bits
inline constexpr std::size_t kMaxBlends = 4096;
inline constexpr std::size_t kMaxMachines = 4096;
inline constexpr std::size_t kMaxStates = 65536;       // summed over all machines
inline constexpr std::size_t kMaxTransitions = 65536;  // summed over all machines, one per `from` name

// The expanded graph (each use of a blend or machine is a copy of it). Every expanded state
// and blend is a node, so nodes also bound the expanded states and blends.
inline constexpr std::size_t kMaxNodes = 4096;
// Blend spaces (version 2): declared spaces, samples per space, markers per clip, clip settings.
inline constexpr std::size_t kMaxBlendSpaces = 4096;
inline constexpr std::size_t kMaxBlendSpaceSamples = 64;
inline constexpr std::size_t kMaxMarkersPerClip = 64;
// Events (notifies) per clip settings entry, and the most an Instance keeps from one update
// (Instance::events(); docs/graph-format.md, "Events").
inline constexpr std::size_t kMaxEventsPerClip = 256;
inline constexpr std::size_t kMaxFiredEvents = 4096;
inline constexpr std::size_t kMaxClipSettings = 65536;
// Files in "clips_from" (the same as sinew::kMaxClipFiles of import/asset.hpp, which --clips-from uses).
inline constexpr std::size_t kMaxClipFiles = 64;
// markers_from_joints samples its clip 240 times a second: clips up to this long (144,000 samples).
inline constexpr double kMaxMarkersFromJointsDuration_s = 600.0;
inline constexpr std::size_t kMaxIkNodes = 4096;  // per IK array (two_bone_iks, aims, foot_placements)
inline constexpr std::size_t kMaxExpandedTransitions = 262144;
// Layers and additives (version 2): declared masks, layer nodes, additives; layers per layer
// node; joints listed per mask.
inline constexpr std::size_t kMaxMasks = 4096;
inline constexpr std::size_t kMaxLayerNodes = 4096;
inline constexpr std::size_t kMaxAdditives = 4096;
inline constexpr std::size_t kMaxLayersPerNode = 64;
inline constexpr std::size_t kMaxMaskJoints = 65536;
// A candidate is one transition checked from one state (an any-state transition is a candidate
// of every state it may leave); counted per declared machine and in the expansion.
inline constexpr std::size_t kMaxCandidates = 1048576;
// Blends and machines inside one another (root = level 1, its states' or inputs' motions = 2...).
inline constexpr std::size_t kMaxNestingDepth = 32;

// Conditions: bytes of text; operators and parentheses nest at most kMaxExpressionNesting deep
// (kMaxExpressionStack, expression.hpp, bounds the operands pending at once).
inline constexpr std::size_t kMaxExpressionLength = 4096;
inline constexpr int kMaxExpressionNesting = 64;

// Integers (int parameters' defaults and values, transition priorities): in [-2^31, 2^31).
inline constexpr double kMinInteger = -2147483648.0;
inline constexpr double kMaxIntegerExclusive = 2147483648.0;

// Scripts: events after splitting each `set` into one event per parameter.
inline constexpr std::size_t kMaxScriptEvents = 1048576;

// Playback: a clip's or blend space's `speed` lies in [-1000, 1000]; Instance::update takes dt_s
// in [0, 86400] (larger is clamped, NaN is 0), so one step moves a clock by at most 8.64e7 s.
inline constexpr double kMaxPlaybackSpeed = 1000.0;
inline constexpr char kPlaybackSpeedRange[] = "speed must be a number in [-1000, 1000]";
inline constexpr double kMaxUpdateStep_s = 86400.0;
// An additive node's weight: a constant in [-10, 10]; a parameter's value is clamped to it.
inline constexpr double kMaxAdditiveWeight = 10.0;

// `sinew graph run`.
inline constexpr double kMaxRunFps = 1000.0;
inline constexpr double kMaxRunDuration_s = 86400.0;  // also bounds each --pose-times entry
inline constexpr std::size_t kMaxRunFrames = 10000000;
inline constexpr std::size_t kMaxPoseTimes = 10000;

}  // namespace sinew::graph
