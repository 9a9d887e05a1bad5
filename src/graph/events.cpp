// Firing clip events: the crossing rule of docs/graph-format.md, "Events".
#include "events_eval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinew::graph::detail {
namespace {

// How many of x + k * period (k integer; only k = 0 when period is 0) lie in the sweep's range.
double image_count(double x, const PlayheadSweep& sw) {
  const bool forward = sw.to_s >= sw.from_s;
  const double lo = forward ? sw.from_s : sw.to_s;
  const double hi = forward ? sw.to_s : sw.from_s;
  const bool lo_closed = forward ? sw.include_start : true;
  const bool hi_closed = forward ? true : sw.include_start;
  if (sw.period_s <= 0.0) {
    const bool in = (lo_closed ? x >= lo : x > lo) && (hi_closed ? x <= hi : x < hi);
    return in ? 1.0 : 0.0;
  }
  const double p = sw.period_s;
  const double k_min = lo_closed ? std::ceil((lo - x) / p) : std::floor((lo - x) / p) + 1.0;
  const double k_max = hi_closed ? std::floor((hi - x) / p) : std::ceil((hi - x) / p) - 1.0;
  return std::max(0.0, k_max - k_min + 1.0);
}

}  // namespace

PlayheadSweep player_sweep(const Player& after, double dt_s, double before_s, bool was_reflected, bool include_start) {
  PlayheadSweep sw;
  const double d = after.duration_s();
  sw.duration_s = d;
  sw.dt_s = dt_s;
  sw.include_start = include_start;
  const double speed = after.speed();
  sw.graph_s_per_clip_s = speed != 0.0 ? 1.0 / std::fabs(speed) : 0.0;
  switch (after.mode()) {
    case PlayMode::kOnce:
      sw.from_s = before_s;
      sw.to_s = after.time_s();
      break;
    case PlayMode::kLoop:
      sw.from_s = before_s;
      // The line Player::advance moves along (an empty clip stays at 0).
      sw.to_s = d > 0.0 ? before_s + dt_s * speed : before_s;
      sw.period_s = d;
      break;
    case PlayMode::kPingPong:
      sw.from_s = was_reflected ? 2.0 * d - before_s : before_s;
      sw.to_s = d > 0.0 ? sw.from_s + dt_s * speed : sw.from_s;
      sw.period_s = 2.0 * d;
      sw.ping_pong = true;
      break;
  }
  return sw;
}

void fire_clip_events(InstanceState& s, std::uint32_t clip_node, float weight, const PlayheadSweep& sw) {
  const auto events = s.binding->events(clip_node);
  if (events.empty() || !(weight > 0.0f)) return;
  if (sw.from_s == sw.to_s && !sw.include_start) return;
  const auto passes = [&](const BoundEvent& e) { return static_cast<double>(weight) >= e.min_weight; };
  if (std::none_of(events.begin(), events.end(), passes)) return;

  const std::size_t n = events.size();
  const std::size_t images = sw.ping_pong ? 2 * n : n;
  const double d = sw.duration_s;
  // Image j of a period: events by time, then (ping-pong) the way back, by decreasing time; the
  // bounces (t = 0, t = d) have one image each.
  const auto image = [&](std::size_t j, double& x) -> const BoundEvent* {
    if (j < n) {
      x = events[j].time_s;
      return &events[j];
    }
    const BoundEvent& e = events[2 * n - 1 - j];
    if (e.time_s <= 0.0 || e.time_s >= d) return nullptr;
    x = 2.0 * d - e.time_s;
    return &e;
  };
  const bool forward = sw.to_s >= sw.from_s;
  const auto in_range = [&](double x) {
    if (forward) return (sw.include_start ? x >= sw.from_s : x > sw.from_s) && x <= sw.to_s;
    return x >= sw.to_s && (sw.include_start ? x <= sw.from_s : x < sw.from_s);
  };
  std::uint64_t emitted = 0;
  bool full = s.fired_count >= s.fired.size();
  const auto emit = [&](const BoundEvent& e, double x) {
    if (s.fired_count >= s.fired.size()) {
      full = true;
      return;
    }
    const double offset = std::clamp(std::fabs(x - sw.from_s) * sw.graph_s_per_clip_s, 0.0, sw.dt_s);
    s.fired[s.fired_count++] = FiredEvent{e.event, clip_node, weight, e.time_s, offset};
    ++emitted;
  };
  bool capped = false;
  const auto visit = [&](double base) {
    for (std::size_t step = 0; step < images && !full; ++step) {
      const std::size_t j = forward ? step : images - 1 - step;
      double x = 0.0;
      const BoundEvent* e = image(j, x);
      if (e != nullptr && passes(*e) && in_range(base + x)) emit(*e, base + x);
    }
  };
  if (sw.period_s <= 0.0) {
    visit(0.0);
  } else {
    // Periods k: images x + k * period, visited from the sweep's start (which the player keeps in
    // [0, period], so these bases are exact). Each period the sweep passes whole fires at least
    // one event, so the buffer is full within capacity + 3 periods; the loop stops there by
    // construction (a step of 1e47 periods costs what one of capacity + 3 does), and what lies
    // beyond is counted below, not visited.
    const double p = sw.period_s;
    const double first = std::floor(std::min(sw.from_s, sw.to_s) / p) - 1.0;
    const double last = std::floor(std::max(sw.from_s, sw.to_s) / p);
    const double max_periods = static_cast<double>(s.fired.size()) + 3.0;
    const double periods = std::min(last - first, max_periods);
    capped = last - first > max_periods;
    for (double k = 0.0; k <= periods && !full; k += 1.0) visit((forward ? first + k : last - k) * p);
  }
  if (!full && !capped) return;
  // The buffer is full: count what this sweep would have fired beyond it.
  double total = 0.0;
  for (std::size_t j = 0; j < images; ++j) {
    double x = 0.0;
    const BoundEvent* e = image(j, x);
    if (e != nullptr && passes(*e)) total += image_count(x, sw);
  }
  constexpr double kMaxCount = static_cast<double>(std::numeric_limits<std::uint64_t>::max() / 2);
  const double extra = std::min(total, kMaxCount) - static_cast<double>(emitted);
  if (extra > 0.0) s.dropped_events += static_cast<std::uint64_t>(extra);
}

}  // namespace sinew::graph::detail
