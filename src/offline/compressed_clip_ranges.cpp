// Range reduction of compress_clip: per rotation and segment the dropped component, the clip
// ranges of every component, per segment the 8-bit range of each stored component inside them,
// and the codes of a track at its bit rate, decoded as the sampler decodes them.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "compressed_clip_compressor.hpp"

namespace sinew::compressed {

// Per segment, each rotation drops the component farthest from 0 in it (made >= 0 in its
// samples); then the clip ranges of the four components, and per segment the 8-bit range of
// each stored component inside its clip range. Every track starts at the highest bit rate.
void Compressor::set_ranges() {
  const std::size_t a = animated_.size();
  heads_.assign(std::size_t{segments_} * a * kHeadFields, 0);
  for (std::uint32_t seg = 0; seg < segments_; ++seg) {
    const std::uint32_t s0 = seg * per_segment_, s1 = std::min(n_, s0 + per_segment_);
    for (std::size_t t = 0; t < rotations_; ++t) {
      float best = -1.0f;
      std::uint8_t dropped = 3;
      for (std::uint8_t d = 0; d < 4; ++d) {
        float smallest = 1.0f;
        for (std::uint32_t s = s0; s < s1; ++s) smallest = std::min(smallest, std::abs(exact_[s * a + t][d]));
        if (smallest > best) best = smallest, dropped = d;
      }
      heads_[(std::size_t{seg} * a + t) * kHeadFields + 7] = dropped;
      for (std::uint32_t s = s0; s < s1; ++s) {
        if (exact_[s * a + t][dropped] < 0.0f) exact_[s * a + t] = -exact_[s * a + t];
      }
    }
  }
  ranges_.assign(a * 8, 0.0f);
  rotation_range_codes_.assign(rotations_ * 8, 0);
  codes_.assign(std::size_t{n_} * a * 3, 0);
  stored_.assign(n_, 1);
  decoded_.assign(std::size_t{n_} * a, glm::vec4(0.0f));
  for (std::size_t t = 0; t < a; ++t) {
    for (int c = 0; c < (t < rotations_ ? 4 : 3); ++c) {
      float lo = std::numeric_limits<float>::max(), hi = -lo;
      for (std::uint32_t s = 0; s < n_; ++s) {
        lo = std::min(lo, exact_[s * a + t][c]);
        hi = std::max(hi, exact_[s * a + t][c]);
      }
      float extent = hi - lo;
      if (t < rotations_) {
        // u16 codes: the min rounded down, the extent up until min + extent reaches the largest
        // value in float arithmetic (a unit quaternion's components lie in [-1, 1]).
        auto min_code = static_cast<std::uint16_t>(std::clamp(std::floor(static_cast<double>(lo) * 32768.0) + 32768.0, 0.0, 65535.0));
        while (min_code > 0 && rotation_range_min(min_code) > lo) --min_code;
        lo = rotation_range_min(min_code);
        auto extent_code = static_cast<std::uint16_t>(std::clamp(std::ceil((static_cast<double>(hi) - static_cast<double>(lo)) * 32768.0), 0.0, 65535.0));
        while (extent_code < 65535 && lo + rotation_range_extent(extent_code) < hi) ++extent_code;
        extent = rotation_range_extent(extent_code);
        rotation_range_codes_[t * 8 + static_cast<std::size_t>(c)] = min_code;
        rotation_range_codes_[t * 8 + 4 + static_cast<std::size_t>(c)] = extent_code;
      } else {
        // Round the extent up until min + extent reaches the largest value in float arithmetic.
        while (lo + extent < hi) extent = std::nextafter(extent, std::numeric_limits<float>::max());
      }
      ranges_[t * 8 + static_cast<std::size_t>(c)] = lo;
      ranges_[t * 8 + 4 + static_cast<std::size_t>(c)] = extent;
    }
  }
  set_segment_ranges();
}

// Per segment, the 8-bit range of each stored component inside its clip range, over the
// segment's stored samples; every track at the highest bit rate.
void Compressor::set_segment_ranges() {
  const std::size_t a = animated_.size();
  for (std::uint32_t seg = 0; seg < segments_; ++seg) {
    const std::uint32_t s0 = seg * per_segment_, s1 = std::min(n_, s0 + per_segment_);
    for (std::size_t t = 0; t < a; ++t) {
      std::uint8_t* head = &heads_[(std::size_t{seg} * a + t) * kHeadFields];
      head[0] = head[8] = head[9] = head[10] = static_cast<std::uint8_t>(kMaxCompressedBitRate);
      for (unsigned c = 0; c < 3; ++c) {
        const unsigned rc = range_component(t < rotations_, head[7], c);
        const float lo = ranges_[t * 8 + rc], extent = ranges_[t * 8 + 4 + rc];
        // A component constant over the clip decodes to its clip minimum whatever its segment
        // range: the whole clip range, which the head stores in no bytes.
        unsigned rmin = 0, rmax = 255;
        if (extent > 0.0f) {
          double xmin = 1.0, xmax = 0.0;
          for (std::uint32_t s = s0; s < s1; ++s) {
            if (stored_[s] == 0) continue;
            const double x = (static_cast<double>(exact_[s * a + t][static_cast<int>(rc)]) - static_cast<double>(lo)) / static_cast<double>(extent);
            xmin = std::min(xmin, x);
            xmax = std::max(xmax, x);
          }
          rmin = static_cast<unsigned>(std::clamp(std::floor(xmin * 255.0), 0.0, 255.0));
          rmax = static_cast<unsigned>(std::clamp(std::ceil(xmax * 255.0), static_cast<double>(rmin), 255.0));
        }
        head[1 + c] = static_cast<std::uint8_t>(rmin);
        head[4 + c] = static_cast<std::uint8_t>(rmax - rmin);
      }
      // A segment range at least half the clip range in every component saves at most a bit per
      // component and sample, no more than the 6 bytes it costs in a segment of 16 samples: the
      // clip range instead (a 1-byte head).
      if (std::min({head[4], head[5], head[6]}) >= 128) {
        for (unsigned c = 0; c < 3; ++c) head[1 + c] = 0, head[4 + c] = 255;
      }
      quantize(seg, t);
    }
  }
}

// Codes and decoded values of `track` in `seg` at its current bit rate, decoded exactly as
// decode_sample in compressed_clip_sampler.cpp does.
void Compressor::quantize(std::uint32_t seg, std::size_t track) {
  const std::size_t a = animated_.size();
  const std::uint8_t* head = &heads_[(std::size_t{seg} * a + track) * kHeadFields];
  const bool rotation = track < rotations_;
  ComponentCode codes[3];
  unsigned rc[3];
  std::uint32_t max_code[3];
  for (unsigned c = 0; c < 3; ++c) {
    const std::uint32_t r = head[8 + c];
    max_code[c] = r == 0 ? 0 : (1u << r) - 1u;
    rc[c] = range_component(rotation, head[7], c);
    codes[c] = component_code(ranges_[track * 8 + rc[c]], ranges_[track * 8 + 4 + rc[c]], head[1 + c], head[4 + c], r);
  }
  const std::uint32_t s0 = seg * per_segment_, s1 = std::min(n_, s0 + per_segment_);
  for (std::uint32_t s = s0; s < s1; ++s) {
    float v[4];
    for (std::size_t c = 0; c < 3; ++c) {
      std::uint32_t q = 0;
      if (codes[c].scale > 0.0f) {
        const double x = std::round((static_cast<double>(exact_[s * a + track][static_cast<int>(rc[c])]) - static_cast<double>(codes[c].offset)) / static_cast<double>(codes[c].scale));
        q = static_cast<std::uint32_t>(std::clamp(x, 0.0, static_cast<double>(max_code[c])));
      }
      codes_[(s * a + track) * 3 + c] = q;
      v[c] = codes[c].offset + codes[c].scale * static_cast<float>(q);
    }
    if (rotation) {
      float q[4];
      rebuild_rotation(v, head[7], q);
      decoded_[s * a + track] = glm::vec4(q[0], q[1], q[2], q[3]);
    } else {
      decoded_[s * a + track] = glm::vec4(v[0], v[1], v[2], 0.0f);
    }
  }
}

}  // namespace sinew::compressed
