// Blend space node: N clip samples over one or two parameters (docs/graph-format.md, "Blend
// spaces"). Synced spaces (the default) move every sample along one shared phase whose rate follows
// the weights; unsynced ones let each sample clip play on its own clock.
#include <algorithm>
#include <array>
#include <cmath>

#include "nodes/blend_space/math.hpp"
#include "events_eval.hpp"
#include "root_motion_eval.hpp"
#include "curves_eval.hpp"
#include "nodes/node_ops.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {
namespace {

// Samples with a weight at once: 2 on a line, 3 in a triangle.
constexpr std::size_t kMaxActive = 3;

std::span<float> weights_of(InstanceState& s, const BlendSpaceNode& space) {
  return s.sample_weights.subspan(space.first_sample, space.sample_count);
}
std::span<const float> weights_of(const InstanceState& s, const BlendSpaceNode& space) {
  return std::span<const float>(s.sample_weights).subspan(space.first_sample, space.sample_count);
}

std::uint32_t clip_of(const InstanceState& s, const BlendSampleNode& sample) { return s.def->nodes()[sample.clip_node].index; }

void compute_weights(InstanceState& s, std::uint32_t i) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  const BlendSpaceRuntime& rt = s.blend_spaces[i];
  const BlendSpaceLayout& layout = s.binding->blend_space_layout(i);
  if (space.axis_count == 1) {
    weights_1d(layout, rt.input[0], weights_of(s, space));
  } else {
    weights_2d(layout, rt.input[0], rt.input[1], weights_of(s, space));
  }
}

// Every sample's clip at the shared phase.
void place_samples(InstanceState& s, std::uint32_t i) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  const BlendSpaceLayout& layout = s.binding->blend_space_layout(i);
  const auto samples = s.def->samples(space);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    Player& player = s.clips[clip_of(s, samples[k])].player;
    const double d = player.duration_s();
    const double t = sample_time_at(layout, k, s.blend_spaces[i].phase);
    player.set_time(t - std::floor(t / d) * d);
  }
}

void enter(InstanceState& s, std::uint32_t i) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  BlendSpaceRuntime& rt = s.blend_spaces[i];
  for (std::uint32_t a = 0; a < space.axis_count; ++a) rt.input[a] = s.params[space.parameters[a]];
  const auto samples = s.def->samples(space);
  for (const BlendSampleNode& sample : samples) enter_node(s, sample.clip_node);
  compute_weights(s, i);
  if (!space.sync) return;
  // The phase of the first sample at its start time.
  const Player& first = s.clips[clip_of(s, samples[0])].player;
  rt.phase = phase_at_time(s.binding->blend_space_layout(i), 0, first.time_s(), first.duration_s());
  place_samples(s, i);
}

void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  BlendSpaceRuntime& rt = s.blend_spaces[i];
  // Inputs: exponential damping toward the parameters, x += (p - x) (1 - exp(-dt / smoothing)).
  const double follow = space.smoothing_s > 0.0 ? 1.0 - std::exp(-ctx.dt_s / space.smoothing_s) : 1.0;
  for (std::uint32_t a = 0; a < space.axis_count; ++a) {
    const double target = s.params[space.parameters[a]];
    rt.input[a] = follow >= 1.0 ? target : rt.input[a] + (target - rt.input[a]) * follow;
  }
  compute_weights(s, i);
  const auto weights = weights_of(s, space);
  const auto samples = s.def->samples(space);
  if (!space.sync) {
    for (std::size_t k = 0; k < samples.size(); ++k) {
      UpdateContext sample = ctx;
      sample.weight = ctx.weight * weights[k];
      update_node(s, samples[k].clip_node, sample);
    }
    return;
  }
  const BlendSpaceLayout& layout = s.binding->blend_space_layout(i);
  std::array<double, kMaxBlendSpaceSamples> speeds{};
  for (std::size_t k = 0; k < samples.size(); ++k) speeds[k] = s.def->clips()[clip_of(s, samples[k])].speed;
  const double before = rt.phase;
  const PhaseStep step = advance_phase(layout, weights, std::span<const double>(speeds).first(samples.size()), before,
                                       ctx.dt_s, space.speed);
  rt.phase = step.phase;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::uint32_t c = clip_of(s, samples[k]);
    ClipRuntime& clip = s.clips[c];
    const double d = clip.player.duration_s();
    const double from = sample_time_at(layout, k, before);
    const double to = sample_time_at(layout, k, step.phase) + static_cast<double>(step.cycles) * d;
    const auto wraps = static_cast<std::int64_t>(std::floor(to / d) - std::floor(from / d));
    const double from_clip = from - std::floor(from / d) * d;
    const double to_clip = to - std::floor(to / d) * d;
    clip.player.set_time(to_clip);
    clip.events = {};
    clip.events.looped = static_cast<std::uint32_t>(std::min<std::int64_t>(wraps < 0 ? -wraps : wraps, 0xFFFFFFFF));
    const float w = ctx.weight * weights[k];
    if (!s.binding->events(c).empty()) {
      // The sample's playhead moves from `from` to `to` on its unfolded line: a crossing, not a jump.
      PlayheadSweep sweep;
      sweep.from_s = from;
      sweep.to_s = to;
      sweep.period_s = d;
      sweep.duration_s = d;
      sweep.include_start = clip.entered;
      sweep.dt_s = ctx.dt_s;
      sweep.graph_s_per_clip_s = to != from ? ctx.dt_s / std::fabs(to - from) : 0.0;
      fire_clip_events(s, c, w, sweep);
    }
    clip.entered = false;
    const BoundRootMotion& rm = s.binding->root_motion(c);
    if (w > 0.0f && rm.mode == RootMotionMode::kExtract && ctx.root_motion != nullptr) {
      add_weighted(ctx.root_motion, w,
                   clip_delta(s.binding->clip(c), rm, s.binding->skeleton().rest_local(), from_clip, to_clip, wraps),
                   ctx.root_motion_flips);
    }
  }
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  const auto weights = weights_of(std::as_const(s), space);
  const auto samples = s.def->samples(space);
  std::array<std::size_t, kMaxActive> active{};
  std::size_t count = 0;
  for (std::size_t k = 0; k < samples.size() && count < kMaxActive; ++k) {
    if (weights[k] > 0.0f) active[count++] = k;
  }
  if (count == 0) return evaluate_node(s, samples[0].clip_node, out, curves);
  evaluate_node(s, samples[active[0]].clip_node, out, curves);
  if (count == 1) return;
  const ScratchPose second(s);
  evaluate_node(s, samples[active[1]].clip_node, second.pose(), second.curves());
  std::array<WeightedPose, kMaxActive> poses{};
  poses[0] = {out, weights[active[0]]};
  poses[1] = {second.pose(), weights[active[1]]};
  if (count == 2) {
    // The same formula as blend_weighted (normalised weights, nlerp in the first's hemisphere),
    // through the vector kernel.
    const float second_weight = weights[active[1]] / (weights[active[0]] + weights[active[1]]);
    blend_curves(curves, second.curves(), second_weight, curves);
    return blend_two(out, second.pose(), second_weight, out);
  }
  const ScratchPose third(s);
  evaluate_node(s, samples[active[2]].clip_node, third.pose(), third.curves());
  poses[2] = {third.pose(), weights[active[2]]};
  // Curves: the weighted sum over the three, by the normalised weights.
  const float total = weights[active[0]] + weights[active[1]] + weights[active[2]];
  const float w0 = weights[active[0]] / total, w1 = weights[active[1]] / total, w2 = weights[active[2]] / total;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    curves[k] = w0 * curves[k] + w1 * second.curves()[k] + w2 * third.curves()[k];
  }
  blend_weighted(poses, out);
}

// The heaviest sample (the first of equal ones).
std::size_t heaviest(const InstanceState& s, const BlendSpaceNode& space) {
  const auto weights = weights_of(s, space);
  return static_cast<std::size_t>(std::max_element(weights.begin(), weights.end()) - weights.begin());
}

StateFacts facts(const InstanceState& s, std::uint32_t i) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  return facts_of(s, s.def->samples(space)[heaviest(s, space)].clip_node);
}

void add_weights(const InstanceState& s, std::uint32_t i, float weight, std::span<float> out, float& frozen) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  const auto weights = weights_of(s, space);
  const auto samples = s.def->samples(space);
  for (std::size_t k = 0; k < samples.size(); ++k) add_clip_weights(s, samples[k].clip_node, weight * weights[k], out, frozen);
}

bool get(const InstanceState& s, std::uint32_t i, SyncPhase& out) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  const auto samples = s.def->samples(space);
  if (!space.sync) return get_phase(s, samples[heaviest(s, space)].clip_node, out);
  const BlendSpaceLayout& layout = s.binding->blend_space_layout(i);
  const double phase = s.blend_spaces[i].phase;
  const auto k = static_cast<std::size_t>(std::min<double>(std::floor(phase), layout.marker_count - 1));
  out.marker = layout.marker_names.empty() ? nullptr : &layout.marker_names[k];
  out.marker_fraction = phase - static_cast<double>(k);
  out.cycle_fraction = s.clips[clip_of(s, samples[0])].player.normalized_time();
  if (out.cycle_fraction >= 1.0) out.cycle_fraction = 0.0;
  return true;
}

void set(InstanceState& s, std::uint32_t i, const SyncPhase& phase) {
  const BlendSpaceNode& space = s.def->blend_spaces()[i];
  const auto samples = s.def->samples(space);
  if (!space.sync) {
    for (const BlendSampleNode& sample : samples) set_phase(s, sample.clip_node, phase);
    return;
  }
  const BlendSpaceLayout& layout = s.binding->blend_space_layout(i);
  BlendSpaceRuntime& rt = s.blend_spaces[i];
  bool by_marker = false;
  if (phase.marker != nullptr) {
    for (std::size_t k = 0; k < layout.marker_names.size() && !by_marker; ++k) {
      if (layout.marker_names[k] != *phase.marker) continue;
      rt.phase = static_cast<double>(k) + std::clamp(phase.marker_fraction, 0.0, 1.0 - 1e-12);
      by_marker = true;
    }
  }
  if (!by_marker) {
    const Player& first = s.clips[clip_of(s, samples[0])].player;
    rt.phase = phase_at_time(layout, 0, phase.cycle_fraction * first.duration_s(), first.duration_s());
  }
  place_samples(s, i);
}

std::size_t need(const Definition& def, std::uint32_t i) {
  const BlendSpaceNode& space = def.blend_spaces()[i];
  return std::min<std::size_t>(space.sample_count, space.axis_count == 1 ? 2 : 3) - 1;
}

}  // namespace

extern const NodeOps kBlendSpaceOps = {enter, update, evaluate, facts, add_weights, get, set, need};

void update_blend_space_weights(InstanceState& s, std::uint32_t space_index) { compute_weights(s, space_index); }

}  // namespace sinew::graph::detail
