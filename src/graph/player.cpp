#include "sinew/graph/player.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinew::graph {
namespace {

// |count| as an event count, saturating (a huge dt_s may cross more than 2^32 ends).
std::uint32_t event_count(double count) {
  constexpr double kMax = std::numeric_limits<std::uint32_t>::max();
  return static_cast<std::uint32_t>(std::min(std::fabs(count), kMax));
}

// t modulo period in [0, period): fmod is exact for every finite t, so the result stays in range
// however far t is from 0 (t - floor(t / p) * p does not: at t = -2.5e47 it is about -2e31).
double wrap(double t, double period) {
  double r = std::fmod(t, period);
  if (r < 0.0) r += period;
  return r >= period ? 0.0 : r;  // r + period can round up to period
}

// A once-clip within this much of an end has reached it, so that summed frame steps (0.1 s five
// times) end on the frame they add up to rather than one later through rounding.
constexpr double kEndTolerance_s = 1e-9;

}  // namespace

void Player::reset(double duration_s, PlayMode mode, double speed, double start_time_s) {
  duration_s_ = std::max(0.0, duration_s);
  mode_ = mode;
  speed_ = speed;
  time_s_ = std::clamp(start_time_s, 0.0, duration_s_);
  loop_count_ = 0;
  finished_ = false;
  reflected_ = false;
}

void Player::set_time(double time_s) { time_s_ = std::clamp(time_s, 0.0, duration_s_); }

double Player::normalized_time() const {
  return duration_s_ > 0.0 ? time_s_ / duration_s_ : 0.0;
}

PlayerEvents Player::advance(double dt_s) {
  PlayerEvents events;
  if (finished_) return events;
  // A step that is not finite (an infinite dt, or dt * speed past the largest double) moves
  // nothing: the clock stays in [0, duration] whatever it is given.
  const double step_s = dt_s * speed_;
  if (!std::isfinite(step_s)) return events;
  if (mode_ == PlayMode::kOnce) {
    time_s_ += step_s;
    if (time_s_ + kEndTolerance_s >= duration_s_ && speed_ > 0.0) {
      time_s_ = duration_s_;
      finished_ = events.finished = true;
    } else if (time_s_ <= kEndTolerance_s && speed_ < 0.0) {
      time_s_ = 0.0;
      finished_ = events.finished = true;
    }
    time_s_ = std::clamp(time_s_, 0.0, duration_s_);
    return events;
  }
  if (duration_s_ <= 0.0) return events;  // nothing to wrap over: stays at 0

  if (mode_ == PlayMode::kLoop) {
    const double t = time_s_ + step_s;
    const double cycles = std::floor(t / duration_s_);
    time_s_ = wrap(t, duration_s_);
    events.looped = event_count(cycles);
    loop_count_ += events.looped;
    return events;
  }

  // Ping-pong: unfold onto a line of period 2 * duration, forwards then backwards.
  const double period_s = 2.0 * duration_s_;
  const double unfolded_now = reflected_ ? period_s - time_s_ : time_s_;
  const double t = unfolded_now + step_s;
  double phase_s = wrap(t, period_s);
  const bool now_reflected = phase_s > duration_s_;
  time_s_ = now_reflected ? period_s - phase_s : phase_s;
  // Every multiple of duration_s crossed on the unfolded line is one bounce.
  const double crossed = std::floor(t / duration_s_) - std::floor(unfolded_now / duration_s_);
  const std::uint32_t bounces = event_count(crossed);
  events.looped = bounces;
  loop_count_ += bounces;
  reflected_ = now_reflected;
  return events;
}

}  // namespace sinew::graph
