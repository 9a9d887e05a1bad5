// Named sync groups: one normalized phase per group, led by the heaviest member, advancing at the
// rate of the weight-blended cycle length (the behaviour of Unreal's sync groups). The rules, in
// the order applied here: docs/graph-format.md, "Sync groups".
#include "sync_groups.hpp"

#include <algorithm>
#include <cmath>

#include "events_eval.hpp"
#include "root_motion_eval.hpp"

namespace sinew::graph::detail {

void record_sync_member(InstanceState& s, std::uint32_t clip, const UpdateContext& ctx) {
  // Each clip node is updated at most once per update (one parent each); the capacity is the
  // number of clip nodes that name a group.
  if (s.sync_member_count >= s.sync_members.size()) return;
  s.sync_members[s.sync_member_count++] = {clip, ctx.weight, ctx.root_motion, ctx.root_motion_flips};
}

namespace {

// A clip's cycle in graph seconds at its own speed (non-zero: compile checks it).
double cycle_length_s(const Player& player) { return player.duration_s() / std::abs(player.speed()); }

// Places a member at phase0, then moves it to the new phase over `cycles` wraps, with its root
// motion weighted into its accumulator.
void place_member(InstanceState& s, const SyncMember& m, double phase0, double phase1, std::int64_t cycles,
                  double dt_s) {
  ClipRuntime& rt = s.clips[m.clip];
  const double d = rt.player.duration_s();
  rt.player.set_time(phase0 * d);  // a joining member jumps (no root motion); others are there already
  const double before_s = rt.player.time_s();
  rt.player.set_time(phase1 * d);
  if (!s.binding->events(m.clip).empty()) {
    // The move, unfolded over its wraps, crosses events; the jump to phase0 does not.
    PlayheadSweep sweep;
    sweep.from_s = before_s;
    sweep.to_s = (static_cast<double>(cycles) + phase1) * d;
    sweep.period_s = d;
    sweep.duration_s = d;
    sweep.include_start = rt.entered;
    sweep.dt_s = dt_s;
    sweep.graph_s_per_clip_s = sweep.to_s != sweep.from_s ? dt_s / std::fabs(sweep.to_s - sweep.from_s) : 0.0;
    fire_clip_events(s, m.clip, m.weight, sweep);
  }
  rt.entered = false;
  rt.events = {};
  rt.events.looped = static_cast<std::uint32_t>(std::min<std::int64_t>(std::abs(cycles), 0xFFFFFFFF));
  const BoundRootMotion& rm = s.binding->root_motion(m.clip);
  if (rm.mode != RootMotionMode::kExtract || m.weight <= 0.0f || m.root_motion == nullptr) return;
  const RootMotion delta =
      clip_delta(s.binding->clip(m.clip), rm, s.binding->skeleton().rest_local(), before_s, rt.player.time_s(), cycles);
  add_weighted(m.root_motion, m.weight, delta, m.root_motion_flips);
}

}  // namespace

void advance_sync_groups(InstanceState& s, double dt_s) {
  const std::span<const SyncMember> members = s.sync_members.first(s.sync_member_count);
  if (members.empty()) return;
  const Definition& def = *s.def;
  // 1. Per group: the members' summed weight and weighted cycle, and the leader (the heaviest;
  //    the first recorded on ties). A group that had members in the previous update keeps its
  //    phase; one that starts takes its leader's normalized time.
  for (const SyncMember& m : members) {
    SyncGroupRuntime& g = s.sync_groups[def.clips()[m.clip].sync_group];
    if (g.active_update != s.update_count) {
      const bool continuing = g.active_update != 0 && g.active_update + 1 == s.update_count;
      if (!continuing) g.phase = -1.0;
      g.active_update = s.update_count;
      g.weight = 0.0f;
      g.cycle_s = 0.0;
      g.members = 0;
      g.leader = kNoIndex;
      g.leader_weight = 0.0f;
      g.advanced = false;
    }
    g.weight += m.weight;
    g.cycle_s += static_cast<double>(m.weight) * cycle_length_s(s.clips[m.clip].player);
    ++g.members;
    if (g.leader == kNoIndex || m.weight > g.leader_weight) {
      g.leader = m.clip;
      g.leader_weight = m.weight;
    }
  }
  // 2. Per group, once: phase1 = phase0 + sign(leader speed) dt / T, T = sum w_i T_i / sum w_i,
  //    wrapped to [0, 1); then every member moves from phase0 to phase1 on its own clip.
  for (const SyncMember& m : members) {
    SyncGroupRuntime& g = s.sync_groups[def.clips()[m.clip].sync_group];
    if (!g.advanced) {
      const Player& leader = s.clips[g.leader].player;
      double phase0 = g.phase < 0.0 ? leader.normalized_time() : g.phase;
      if (!(phase0 < 1.0)) phase0 = 0.0;
      g.cycle_s /= static_cast<double>(g.weight);  // weight > 0: members record only then
      const double step = g.cycle_s > 0.0 ? std::copysign(dt_s / g.cycle_s, leader.speed()) : 0.0;
      const double unwrapped = phase0 + step;
      const double cycles = std::clamp(std::floor(unwrapped), -1e18, 1e18);  // an absurd dt stays defined
      g.phase_before = phase0;
      g.cycles = static_cast<std::int64_t>(cycles);
      g.phase = unwrapped - cycles;
      if (!(g.phase < 1.0)) g.phase = 0.0;
      g.advanced = true;
    }
    place_member(s, m, g.phase_before, g.phase, g.cycles, dt_s);
  }
}

}  // namespace sinew::graph::detail
