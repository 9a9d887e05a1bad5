// Bit rates of compress_clip: the pose the finished blob will give (the sampler's float
// operations), the virtual-vertex error of a segment's window, and the search for each segment's
// lowest rates within the tolerance.
#include <algorithm>
#include <limits>
#include <vector>

#include "compressed_clip_compressor.hpp"

namespace sinew::compressed {

// The pose the finished blob will give at `t` (sample_clip on a CompressedClip, in the same
// float operations); `out` holds the rest pose.
void Compressor::sample_candidate(float t, std::span<Transform> out) const {
  const auto at = [&](const TrackId& id) -> float* {
    Transform& x = out[static_cast<std::size_t>(id.joint)];
    return id.target == TrackTarget::kRotation ? &x.rotation.x : id.target == TrackTarget::kTranslation ? &x.translation.x : &x.scale.x;
  };
  for (std::size_t i = 0; i < constant_ids_.size(); ++i) {
    float* p = at(constant_ids_[i]);
    const glm::vec4 v = constant_values_[i];
    p[0] = v.x, p[1] = v.y, p[2] = v.z;
    if (constant_ids_[i].target == TrackTarget::kRotation) p[3] = v.w;
  }
  const float tc = t > 0.0f ? std::min(t, clip_.duration_s()) : 0.0f;
  std::uint32_t k, k1;
  float alpha;
  bracket(tc, k, k1, alpha);
  const std::size_t a = animated_.size();
  slerp_rotations(
      rotations_, alpha,
      [&](std::size_t i, simd::f4& lo, simd::f4& hi) {
        lo = simd::load(&decoded_[k * a + i].x);
        hi = align_to(simd::load(&decoded_[k1 * a + i].x), lo);
      },
      [&](std::size_t i, simd::f4 q) { simd::store(at(animated_[i]), q); });
  for (std::size_t i = rotations_; i < a; ++i) {
    simd::store3(at(animated_[i]), lerp(simd::load(&decoded_[k * a + i].x), simd::load(&decoded_[k1 * a + i].x), alpha));
  }
}

ClipError Compressor::measure(std::span<const float> times) const {
  return measure_clip_error(skeleton_, rest_, clip_, [this](float t, std::span<Transform> out) { sample_candidate(t, out); },
                            settings_.virtual_vertex_distance, times);
}

// The metric's times that segment `seg` can change: those between the last sample before it and
// the first sample after it, with its own sample times.
std::vector<float> Compressor::window_times(std::uint32_t seg) const {
  const std::uint32_t s0 = seg * per_segment_, s1 = std::min(n_, s0 + per_segment_) - 1;
  std::uint32_t before = s0 == 0 ? 0 : s0 - 1;  // the stored sample before the segment
  while (before > 0 && stored_[before] == 0) --before;
  const float lo = s0 == 0 ? -1.0f : sample_time(before);
  const float hi = s1 + 1 >= n_ ? std::numeric_limits<float>::max() : sample_time(s1 + 1);
  std::vector<float> times;
  for (float t : error_times_) {
    if (t > lo && t < hi) times.push_back(t);
  }
  for (std::uint32_t s = s0; s <= s1; ++s) times.push_back(sample_time(s));
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

// Bit rates of one segment: first every track at the lowest rate whose estimated error is within
// a share of the tolerance, the share as large as the measured error allows; then each track one
// bit lower at a time while the measured error stays within the tolerance.
void Compressor::choose_rates(std::uint32_t seg) {
  const std::size_t a = animated_.size();
  if (a == 0) return;
  const std::uint32_t s0 = seg * per_segment_, s1 = std::min(n_, s0 + per_segment_);
  const std::vector<float> times = window_times(seg);
  const double tol = static_cast<double>(settings_.tolerance);
  // Estimated error of each track at each rate.
  std::vector<double> estimate(a * (kMaxCompressedBitRate + 1));
  for (std::size_t t = 0; t < a; ++t) {
    for (std::uint32_t r = 0; r <= kMaxCompressedBitRate; ++r) {
      set_rate(seg, t, r);
      double e = 0.0;
      for (std::uint32_t s = s0; s < s1; ++s) {
        if (stored_[s] != 0) e = std::max(e, estimate_error(animated_[t], exact_[s * a + t], decoded_[s * a + t]));
      }
      estimate[t * (kMaxCompressedBitRate + 1) + r] = e;
    }
  }
  const auto rates_for = [&](double budget) {
    for (std::size_t t = 0; t < a; ++t) {
      std::uint32_t r = 0;
      while (r < kMaxCompressedBitRate && estimate[t * (kMaxCompressedBitRate + 1) + r] > budget) ++r;
      set_rate(seg, t, r);
    }
  };
  double share = 1.0;
  for (; share > 1e-4; share *= 0.7) {
    rates_for(tol * share);
    if (static_cast<double>(measure(times).max_m) <= tol) break;
  }
  if (!(share > 1e-4)) {
    for (std::size_t t = 0; t < a; ++t) set_rate(seg, t, kMaxCompressedBitRate);
    return;  // the clip-wide check below reports what remains
  }
  descend(seg, times);
}

}  // namespace sinew::compressed

namespace sinew::compressed {

// Samples left out: in each segment, left to right, a sample (not the segment's first, nor the
// clip's last) whose removal keeps the error between the stored samples around it within
// kStripSampleFraction of the tolerance, every track at the highest bit rate (set_ranges's), is not
// stored; the bit rates then spend what is left.
void Compressor::strip_samples() {
  stored_.assign(n_, 1);
  if (n_ < 3 || per_segment_ > kMaxMaskedSamplesPerSegment || animated_.empty()) return;
  const double budget = kStripSampleFraction * static_cast<double>(settings_.tolerance);
  std::vector<float> times;
  for (std::uint32_t seg = 0; seg < segments_; ++seg) {
    const std::uint32_t s0 = seg * per_segment_, s1 = std::min(n_, s0 + per_segment_);
    for (std::uint32_t s = s0 + 1; s < s1 && s + 1 < n_; ++s) {
      stored_[s] = 0;
      std::uint32_t lo = s - 1, hi = s + 1;
      while (stored_[lo] == 0) --lo;
      while (stored_[hi] == 0) ++hi;
      const float t0 = sample_time(lo), t1 = sample_time(hi);
      times.clear();
      for (auto it = std::upper_bound(error_times_.begin(), error_times_.end(), t0); it != error_times_.end() && *it < t1; ++it) {
        times.push_back(*it);
      }
      const double e = times.empty() ? 0.0 : static_cast<double>(measure(times).max_m);
      if (e > budget) stored_[s] = 1;
    }
  }
}

}  // namespace sinew::compressed
