// Playback: the viewer's clock for one clip (play/pause, speed, loop, scrub).
#pragma once

namespace sinew::render {

struct Playback {
  double time_s = 0.0;  // seconds since clip start
  double speed = 1.0;   // clip seconds per real second; negative plays backwards
  bool playing = true;
  bool loop = true;

  // Moves time by dt_s * speed when playing. Looping wraps into [0, duration); otherwise time
  // stops at 0 or `duration_s` and playing turns off. A clip of zero duration stays at 0.
  void advance(double dt_s, double duration_s);
  // Sets the time (a scrub), clamped to [0, duration_s].
  void seek(double time_s, double duration_s);
};

}  // namespace sinew::render
