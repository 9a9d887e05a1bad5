// Player: the playback clock of one clip. Keeps clip time as double seconds and reports when the
// clip loops or finishes. It knows nothing of poses: sample the clip at `time_s()` to get one.
#pragma once

#include <cstdint>

namespace sinew::graph {

// What happens at the ends of the clip.
enum class PlayMode : std::uint8_t {
  kLoop,      // wrap around: time modulo duration, one `looped` event per wrap
  kOnce,      // clamp at the end (or at 0 when playing backwards) and report `finished`
  kPingPong,  // reflect at both ends (forwards, backwards, ...), one `looped` event per bounce
};

// What one `advance` crossed.
struct PlayerEvents {
  std::uint32_t looped = 0;  // wraps (kLoop) or bounces (kPingPong) during this advance
  bool finished = false;     // kOnce reached its end during this advance (reported once)
};

class Player {
 public:
  // Starts at `start_time_s` (seconds since clip start, clamped to [0, duration_s]).
  // `speed` scales graph time into clip time: 1 = as authored, 2 = twice as fast,
  // negative = backwards. `duration_s` >= 0.
  void reset(double duration_s, PlayMode mode, double speed, double start_time_s);

  // Moves the clock by `dt_s` seconds of graph time (>= 0), i.e. by dt_s * speed of clip time.
  PlayerEvents advance(double dt_s);

  // Jumps to `time_s` (clamped to [0, duration_s]) without events: for synced playback, whose
  // clocks a blend space or a transition sets.
  void set_time(double time_s);

  // Seconds since clip start, in [0, duration_s].
  double time_s() const { return time_s_; }
  // time_s / duration_s in [0, 1] (0 for an empty clip).
  double normalized_time() const;
  double duration_s() const { return duration_s_; }
  double speed() const { return speed_; }
  PlayMode mode() const { return mode_; }
  // kOnce only: the clock has stopped at an end.
  bool finished() const { return finished_; }
  // Wraps or bounces since reset.
  std::uint64_t loop_count() const { return loop_count_; }
  // kPingPong only: true while running against `speed`'s sign (on the way back).
  bool reflected() const { return reflected_; }

 private:
  double duration_s_ = 0.0;
  double speed_ = 1.0;
  double time_s_ = 0.0;
  std::uint64_t loop_count_ = 0;
  PlayMode mode_ = PlayMode::kLoop;
  bool finished_ = false;
  bool reflected_ = false;
};

}  // namespace sinew::graph
