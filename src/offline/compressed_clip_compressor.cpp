// compress_clip: offline, allocates. Uniform resampling, rest-pose and constant tracks stripped,
// range reduction per clip and per segment, and per segment the lowest bit rates whose
// virtual-vertex error (measure_clip_error) stays within the tolerance.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "compressed_clip_compressor.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::compressed {
namespace {


glm::vec4 property(const Transform& t, TrackTarget target) {
  switch (target) {
    case TrackTarget::kTranslation: return glm::vec4(t.translation, 0.0f);
    case TrackTarget::kScale: return glm::vec4(t.scale, 0.0f);
    case TrackTarget::kRotation: {
      const glm::quat& q = t.rotation;
      return q.w < 0.0f ? glm::vec4(-q.x, -q.y, -q.z, -q.w) : glm::vec4(q.x, q.y, q.z, q.w);
    }
  }
  return {};
}


}  // namespace

void Compressor::compute_radii() {
  const std::size_t joints = skeleton_.joint_count();
  std::vector<double> below(joints, 0.0);
  const auto parents = skeleton_.parents();
  for (std::size_t j = joints; j-- > 0;) {
    if (parents[j] == kNoJoint) continue;
    const auto p = static_cast<std::size_t>(parents[j]);
    below[p] = std::max(below[p], below[j] + static_cast<double>(glm::length(rest_[j].translation)));
  }
  radius_.resize(joints);
  for (std::size_t j = 0; j < joints; ++j) radius_[j] = static_cast<double>(settings_.virtual_vertex_distance) + below[j];
}

// How the clip is resampled: a uniform grid of `step` seconds when nearly every grid point is a
// key time, else the key times themselves (a table in the blob).
void Compressor::choose_grid() {
  keys_.clear();
  for (const JointTrack& t : clip_.joint_tracks()) {
    const auto times = clip_.times().subspan(t.times_offset, t.key_count);
    keys_.insert(keys_.end(), times.begin(), times.end());
  }
  keys_.push_back(0.0f);
  keys_.push_back(clip_.duration_s());
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  step_ = 0.0;
  if (keys_.size() < 2) return;
  std::vector<float> gaps;
  for (std::size_t i = 1; i < keys_.size(); ++i) gaps.push_back(keys_[i] - keys_[i - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
  const double median = static_cast<double>(gaps[gaps.size() / 2]);
  // Refined so that the last key lies on the grid: a step estimated from one gap drifts by up to
  // a key over thousands of keys (float key times).
  const double last = static_cast<double>(keys_.back());
  for (int m = 1; m <= 8; ++m) {
    const double steps = std::max(1.0, std::round(last * m / median));
    const double step = last / steps;
    bool on_grid = true;
    for (std::size_t i = 0; i < keys_.size() && on_grid; ++i) {
      const double u = static_cast<double>(keys_[i]) / step;
      on_grid = std::abs(u - std::round(u)) < 1e-3;
    }
    if (on_grid) {
      if (static_cast<double>(keys_.size()) >= 0.9 * (steps + 1)) step_ = step;
      return;
    }
  }
}

// Samples at the grid subdivided `m` times, or every `coarsening`-th point of it, and the
// reference pose at each.
void Compressor::resample(std::uint32_t m, std::uint32_t coarsening) {
  times_.clear();
  if (keys_.size() < 2) {
    n_ = 1;
    samples_per_second_ = 0.0f;
  } else if (step_ > 0.0) {
    const double step = step_ * coarsening / m;
    // The last sample at or past the last key (a coarser grid need not end on it).
    const double u = static_cast<double>(keys_.back()) / step;
    n_ = static_cast<std::uint32_t>(std::abs(u - std::round(u)) < 1e-6 ? std::round(u) : std::ceil(u)) + 1;
    samples_per_second_ = static_cast<float>(1.0 / step);
  } else {
    for (std::size_t i = 0; i + 1 < keys_.size(); i += coarsening) {
      for (std::uint32_t j = 0; j < m; ++j) {
        const float t = keys_[i] + (keys_[i + 1] - keys_[i]) * (static_cast<float>(j) / static_cast<float>(m));
        if (times_.empty() || t > times_.back()) times_.push_back(t);
      }
    }
    times_.push_back(keys_.back());
    n_ = static_cast<std::uint32_t>(times_.size());
    samples_per_second_ = 0.0f;
  }
  per_segment_ = std::max<std::uint32_t>(1, settings_.samples_per_segment);
  segments_ = (n_ + per_segment_ - 1) / per_segment_;
  SamplingCache cache(clip_);
  reference_.assign(n_, std::vector<Transform>(skeleton_.joint_count()));
  for (std::uint32_t s = 0; s < n_; ++s) sample_clip(clip_, rest_, sample_time(s), cache, reference_[s]);
}

// An estimate of the virtual-vertex error of one property's error on its own (for the initial
// bit rates and for stripping; the metric decides in the end): a translation error moves the
// vertices by its length; a rotation error by the angle times the distance to the farthest
// vertex below the joint; a scale error likewise.
double Compressor::estimate_error(const TrackId& id, const glm::vec4& exact, const glm::vec4& approx) const {
  const double r = radius_[static_cast<std::size_t>(id.joint)];
  const glm::dvec4 a(exact), b(approx);
  switch (id.target) {
    case TrackTarget::kTranslation: return glm::length(glm::dvec3(a) - glm::dvec3(b));
    case TrackTarget::kScale: {
      const glm::dvec3 d = glm::abs(glm::dvec3(a) - glm::dvec3(b));
      return std::max({d.x, d.y, d.z}) * r;
    }
    case TrackTarget::kRotation: {
      const double lb = glm::length(b);
      if (!(lb > 0.0)) return std::numeric_limits<double>::infinity();
      const double c = std::min(1.0, std::abs(glm::dot(a, b)) / (glm::length(a) * lb));
      return 2.0 * std::acos(c) * r;
    }
  }
  return 0.0;
}

void Compressor::classify() {
  constant_ids_.clear();
  constant_values_.clear();
  constant_packed_.clear();
  animated_.clear();
  defaults_ = 0;
  std::vector<TrackId> rotations, vec3s;
  const double strip = kStripFraction * static_cast<double>(settings_.tolerance);
  for (const JointTrack& t : clip_.joint_tracks()) {
    const TrackId id{t.joint, t.target};
    const auto j = static_cast<std::size_t>(t.joint);
    const glm::vec4 rest = property(rest_[j], t.target);
    const glm::vec4 first = property(reference_[0][j], t.target);
    bool is_rest = true, is_constant = true;
    for (std::uint32_t s = 0; s < n_ && (is_rest || is_constant); ++s) {
      const glm::vec4 v = property(reference_[s][j], t.target);
      is_rest = is_rest && estimate_error(id, rest, v) <= strip;
      is_constant = is_constant && estimate_error(id, first, v) <= strip;
    }
    if (is_rest) {
      ++defaults_;
    } else if (is_constant) {
      constant_ids_.push_back(id);
      // A rotation packed in 8 bytes (20 bits per component) when that moves it by no more than
      // the stripping allows; else float32.
      const glm::vec4 packed = unpack_rotation(pack_rotation(first));
      const bool pack = t.target == TrackTarget::kRotation && estimate_error(id, first, packed) <= strip;
      constant_values_.push_back(pack ? packed : first);
      constant_packed_.push_back(pack ? 1 : 0);
    } else {
      (t.target == TrackTarget::kRotation ? rotations : vec3s).push_back(id);
    }
  }
  rotations_ = rotations.size();
  animated_ = rotations;
  animated_.insert(animated_.end(), vec3s.begin(), vec3s.end());
  const std::size_t a = animated_.size();
  exact_.resize(std::size_t{n_} * a);
  for (std::uint32_t s = 0; s < n_; ++s) {
    for (std::size_t t = 0; t < a; ++t) {
      exact_[s * a + t] = property(reference_[s][static_cast<std::size_t>(animated_[t].joint)], animated_[t].target);
    }
  }
}

EncodedClip Compressor::encoded() const {
  EncodedClip e;
  e.name = clip_.name();
  e.duration_s = clip_.duration_s();
  e.joint_count = static_cast<std::uint32_t>(skeleton_.joint_count());
  e.sample_count = n_;
  e.samples_per_segment = per_segment_;
  e.samples_per_second = samples_per_second_;
  e.sample_times = times_;
  e.tolerance = settings_.tolerance;
  e.virtual_vertex_distance = settings_.virtual_vertex_distance;
  e.constant_tracks = constant_ids_;
  e.constant_values = constant_values_;
  e.packed_constants = constant_packed_;
  e.animated_tracks = animated_;
  e.rotation_count = static_cast<std::uint32_t>(rotations_);
  e.clip_ranges = ranges_;
  e.rotation_range_codes = rotation_range_codes_;
  e.segment_heads = heads_;
  e.codes = codes_;
  if (std::find(stored_.begin(), stored_.end(), 0) != stored_.end()) e.stored = stored_;
  e.weights = &clip_;
  return e;
}

Result<CompressedClip> Compressor::run(CompressionReport* report) {
  const std::string where = "compressing clip '" + clip_.name() + "': ";
  if (!(settings_.tolerance > 0.0f) || !std::isfinite(settings_.tolerance)) return Error{where + "tolerance must be > 0"};
  if (!(settings_.virtual_vertex_distance > 0.0f) || !std::isfinite(settings_.virtual_vertex_distance)) {
    return Error{where + "virtual vertex distance must be > 0"};
  }
  if (settings_.samples_per_segment == 0 || settings_.samples_per_segment > 65536) {
    return Error{where + "samples per segment must be in 1..65536"};
  }
  if (rest_.size() != skeleton_.joint_count()) return Error{where + "skeleton has no rest pose"};
  if (skeleton_.joint_count() > kMaxTrackJoints) {
    return Error{where + "compressed clips hold skeletons of up to " + std::to_string(kMaxTrackJoints) + " joints, not " +
                 std::to_string(skeleton_.joint_count())};
  }
  compute_radii();
  // The metric's times (every key and midpoint), and the quarter points of every key interval:
  // the samples are slerped as the keys are, but the error of two quantised samples peaks
  // anywhere between them, not only at the middle.
  error_times_ = error_sample_times(clip_);
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t n = error_times_.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const float a = error_times_[i], b = error_times_[i + 1];
      error_times_.push_back(a + 0.5f * (b - a));
    }
    std::sort(error_times_.begin(), error_times_.end());
    error_times_.erase(std::unique(error_times_.begin(), error_times_.end()), error_times_.end());
  }
  choose_grid();
  source_samples_ = keys_.size() < 2 ? 1
                    : step_ > 0.0   ? static_cast<std::size_t>(std::round(static_cast<double>(keys_.back()) / step_)) + 1
                                    : keys_.size();
  // The sample rate: the key rate, doubled while resampling alone (every track at the highest
  // bit rate) costs more than a share of the tolerance and doubling still helps.
  float previous_error = std::numeric_limits<float>::infinity();
  std::uint32_t rate_multiplier = 1;
  for (std::uint32_t m = 1;; m *= 2) {
    resample(m, 1);
    classify();
    set_ranges();
    const ClipError e = measure(error_times_);
    rate_multiplier = m;
    if (static_cast<double>(e.max_m) <= kResampleFraction * static_cast<double>(settings_.tolerance) || n_ == 1) break;
    if (e.max_m >= 0.9f * previous_error || m * 2 > kMaxRateMultiplier || std::uint64_t{n_} * 2 > kMaxSamples) {
      // No better at twice the rate (a floor of float precision): back to the lower rate.
      if (m > 1 && e.max_m >= 0.9f * previous_error) {
        rate_multiplier = m / 2;
        resample(rate_multiplier, 1);
        classify();
        set_ranges();
      }
      break;
    }
    previous_error = e.max_m;
  }
  ClipError error;
  Result<CompressedClip> best = finish(error);
  if (!best) return Error{where + best.error().message};
  // The current samples finished again, kept when smaller than the best so far.
  const auto keep_if_smaller = [&] {
    ClipError e;
    Result<CompressedClip> candidate = finish(e);
    if (candidate && candidate->bytes().size() < best->bytes().size()) {
      best = std::move(candidate);
      error = e;
    }
  };
  // The same samples cut into segments of `per_segment`, then the configured segmentation back.
  const auto try_segments_of = [&](std::uint32_t per_segment) {
    const std::uint32_t configured = per_segment_, configured_segments = segments_;
    per_segment_ = per_segment;
    segments_ = (n_ + per_segment_ - 1) / per_segment_;
    set_ranges();
    keep_if_smaller();
    per_segment_ = configured;
    segments_ = configured_segments;
  };
  // A clip of two segments is also tried as one: its heads and ranges cost more than the range
  // reduction of two segments saves on short clips (the robot's 18-sample Jump: 2,068 -> 2,032 bytes).
  if (n_ > per_segment_ && n_ <= 2 * per_segment_) try_segments_of(n_);
  // A short clip whose last segment holds a few samples is also tried with one segment fewer, its
  // samples spread evenly (CesiumMan's 49: 17, 17 and 15 instead of 16, 16, 16 and 1): the last
  // segment's heads can cost more than the wider ranges of the others.
  if (segments_ > 2 && segments_ <= kMaxEvenedSegments && n_ - (segments_ - 1) * per_segment_ < per_segment_ / 4) {
    try_segments_of((n_ + segments_ - 2) / (segments_ - 1));
  }
  // Densely keyed clips (mocap at 120 Hz) may need fewer samples: every 2nd, 3rd or 4th sample,
  // kept when resampling alone stays within the same share of the tolerance and the finished
  // blob is smaller.
  if (rate_multiplier == 1 && n_ > 2 * per_segment_) {
    for (std::uint32_t d = 2; d <= kMaxCoarsening; ++d) {
      resample(1, d);
      classify();
      set_ranges();
      if (static_cast<double>(measure(error_times_).max_m) > kResampleFraction * static_cast<double>(settings_.tolerance)) break;
      keep_if_smaller();
    }
  }
  if (report != nullptr) {
    report->raw_bytes = raw_key_bytes(clip_);
    report->source_samples = source_samples_;
    report->raw_pose_bytes = raw_pose_bytes(skeleton_, source_samples_);
    report->compressed_bytes = best->bytes().size();
    report->samples_per_second = best->samples_per_second();
    report->error = error;
    report->default_tracks = defaults_;
  }
  return best;
}

// Bit rates for the current samples, then the finished blob, read back and measured; where it
// misses (segments interact at their boundaries), one more bit for the worst joint's chain
// there, until it does not.
Result<CompressedClip> Compressor::finish(ClipError& error) {
  strip_samples();
  if (std::find(stored_.begin(), stored_.end(), 0) != stored_.end()) set_segment_ranges();  // over the stored samples
  for (std::uint32_t seg = 0; seg < segments_; ++seg) choose_rates(seg);
  for (int attempt = 0;; ++attempt) {
    auto clip = CompressedClip::from_bytes(write_blob(encoded()), skeleton_.joint_count());
    if (!clip) return Error{"internal error: " + clip.error().message};
    const ClipError e = measure_clip_error(skeleton_, rest_, clip_, compressed_pose_sampler(*clip, rest_),
                                           settings_.virtual_vertex_distance, error_times_);
    if (e.max_m <= settings_.tolerance) {
      error = e;
      return clip;
    }
    std::uint32_t k, k1;
    float alpha;
    bracket(std::clamp(e.worst_time_s, 0.0f, clip_.duration_s()), k, k1, alpha);
    bool raised = false;
    for (const std::uint32_t seg : {k / per_segment_, k1 / per_segment_}) {
      for (JointIndex j = e.worst_joint; j != kNoJoint; j = skeleton_.parents()[static_cast<std::size_t>(j)]) {
        for (std::size_t t = 0; t < animated_.size(); ++t) {
          if (animated_[t].joint == j && rate(seg, t) < kMaxCompressedBitRate) {
            set_rate(seg, t, rate(seg, t) + 1);
            raised = true;
          }
        }
      }
    }
    if (!raised || attempt > 1000) {
      return Error{"cannot meet the tolerance " + std::to_string(settings_.tolerance) + ": error " +
                   std::to_string(e.max_m) + " at joint " + std::to_string(e.worst_joint) + ", " +
                   std::to_string(e.worst_time_s) + " s"};
    }
  }
}

}  // namespace sinew::compressed

namespace sinew {

Result<CompressedClip> compress_clip(const Skeleton& skeleton, const Clip& clip, const CompressionSettings& settings,
                                     CompressionReport* report) {
  return compressed::Compressor(skeleton, clip, settings).run(report);
}

}  // namespace sinew
