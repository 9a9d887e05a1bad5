// Clip node: one clip played by a Player; root motion taken out of its pose and summed by weight.
#include <algorithm>
#include <cmath>

#include "curves_eval.hpp"
#include "events_eval.hpp"
#include "root_motion_eval.hpp"
#include "sync_groups.hpp"
#include "nodes/node_ops.hpp"

namespace sinew::graph::detail {
namespace {

void enter(InstanceState& s, std::uint32_t i) {
  const ClipNode& clip = s.def->clips()[i];
  ClipRuntime& rt = s.clips[i];
  rt.player.reset(static_cast<double>(s.binding->clip(i).duration_s()), clip.mode, clip.speed, clip.start_time_s);
  rt.events = {};
  rt.entered = true;
}

void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  ClipRuntime& rt = s.clips[i];
  // A clip of a sync group that plays in the output advances with its group after the tree's
  // update (sync_groups.cpp); with no weight it keeps its own clock.
  if (s.def->clips()[i].sync_group != kNoIndex && ctx.weight > 0.0f) return record_sync_member(s, i, ctx);
  const double before_s = rt.player.time_s();
  const bool was_reflected = rt.player.reflected();
  const bool entered = rt.entered;
  rt.entered = false;
  rt.events = rt.player.advance(ctx.dt_s);
  if (!s.binding->events(i).empty()) {
    fire_clip_events(s, i, ctx.weight, player_sweep(rt.player, ctx.dt_s, before_s, was_reflected, entered));
  }
  const BoundRootMotion& rm = s.binding->root_motion(i);
  if (rm.mode != RootMotionMode::kExtract || ctx.weight <= 0.0f || ctx.root_motion == nullptr) return;
  // Loops cross whole cycles; ping-pong and once retrace clip time, so only the ends matter.
  std::int64_t wraps = 0;
  if (rt.player.mode() == PlayMode::kLoop) {
    wraps = static_cast<std::int64_t>(rt.events.looped);
    if (rt.player.speed() < 0.0) wraps = -wraps;
  }
  const RootMotion delta = clip_delta(s.binding->clip(i), rm, s.binding->skeleton().rest_local(), before_s,
                                      rt.player.time_s(), wraps);
  add_weighted(ctx.root_motion, ctx.weight, delta, ctx.root_motion_flips);
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const double clip_time_s = s.clips[i].player.time_s();
  const auto time_s = static_cast<float>(clip_time_s);
  sample_clip(s.binding->clip(i), s.binding->skeleton().rest_local(), time_s, s.cursors[i], out);
  remove_root_motion(s.binding->root_motion(i), out);
  write_clip_curves(s, i, clip_time_s, curves);
}

StateFacts facts(const InstanceState& s, std::uint32_t i) {
  const Player& player = s.clips[i].player;
  return {0.0, player.normalized_time(), player.finished()};
}

void add_weights(const InstanceState&, std::uint32_t i, float weight, std::span<float> out, float&) {
  out[i] += weight;
}

bool get(const InstanceState& s, std::uint32_t i, SyncPhase& out) {
  const Player& player = s.clips[i].player;
  out.cycle_fraction = player.normalized_time();
  if (out.cycle_fraction >= 1.0) out.cycle_fraction = 0.0;
  const auto markers = s.binding->markers(i);
  out.marker = nullptr;
  if (markers.empty() || !(player.duration_s() > 0.0)) return true;
  // The last marker at or before the time (cyclically) and the way to the next one.
  const double t = player.time_s() >= player.duration_s() ? 0.0 : player.time_s();
  std::size_t k = markers.size() - 1;
  for (std::size_t m = 0; m < markers.size(); ++m) {
    if (markers[m].time_s <= t) k = m;
  }
  double start = markers[k].time_s;
  if (start > t) start -= player.duration_s();
  double end = k + 1 < markers.size() ? markers[k + 1].time_s : markers[0].time_s + player.duration_s();
  if (end <= start) end += player.duration_s();
  out.marker = &markers[k].name;
  out.marker_fraction = (t - start) / (end - start);
  return true;
}

void set(InstanceState& s, std::uint32_t i, const SyncPhase& phase) {
  Player& player = s.clips[i].player;
  const double d = player.duration_s();
  const auto markers = s.binding->markers(i);
  if (phase.marker != nullptr) {
    for (std::size_t k = 0; k < markers.size(); ++k) {
      if (markers[k].name != *phase.marker) continue;
      double end = k + 1 < markers.size() ? markers[k + 1].time_s : markers[0].time_s + d;
      double t = markers[k].time_s + phase.marker_fraction * (end - markers[k].time_s);
      if (t >= d) t -= d;
      player.set_time(t);
      return;
    }
  }
  player.set_time(phase.cycle_fraction * d);
}

std::size_t need(const Definition&, std::uint32_t) { return 0; }

}  // namespace

extern const NodeOps kClipOps = {enter, update, evaluate, facts, add_weights, get, set, need};

}  // namespace sinew::graph::detail
