#include "sinew/render/playback.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::render {

void Playback::advance(double dt_s, double duration_s) {
  if (duration_s <= 0.0) {
    time_s = 0.0;
    return;
  }
  if (!playing) return;
  time_s += dt_s * speed;
  if (loop) {
    time_s = std::fmod(time_s, duration_s);
    if (time_s < 0.0) time_s += duration_s;
  } else if ((speed >= 0.0 && time_s >= duration_s) || (speed < 0.0 && time_s <= 0.0)) {
    time_s = std::clamp(time_s, 0.0, duration_s);
    playing = false;
  } else {
    time_s = std::clamp(time_s, 0.0, duration_s);
  }
}

void Playback::seek(double new_time_s, double duration_s) {
  time_s = std::clamp(new_time_s, 0.0, std::max(duration_s, 0.0));
}

}  // namespace sinew::render
