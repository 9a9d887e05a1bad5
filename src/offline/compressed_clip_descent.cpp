// The bit-rate descent of compress_clip: in one segment, starting from rates within the
// tolerance, one bit less at a time for the track component whose drop leaves the smallest error
// in its joint's subtree (the largest virtual-vertex error there over the segment's window), until
// no drop keeps the window within the tolerance. Every drop saves the same bits (one per sample of
// the segment), so the cheapest drop is the one that uses the least of the tolerance where it
// lands; a chain whose error is close to the tolerance keeps its bits while
// tracks with room lose theirs, instead of the first tracks tried taking all the room.
//
// The window's error is kept per (time, joint), and a drop recomputes only the subtree of the
// joint it changes, in the operations of measure_clip_error (double-precision model matrices,
// three virtual vertices per joint); the finished blob is measured by measure_clip_error itself.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "compressed_clip_compressor.hpp"
#include "sinew/runtime/sampler.hpp"
#include "transform_double.hpp"

namespace sinew::compressed {
namespace {

using detail::dmatrix_from_transform;

// The largest distance of the three virtual vertices at `d` (measure_clip_error's per-joint error).
double vertex_error(const glm::dmat4& reference, const glm::dmat4& test, double d) {
  double e = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const glm::dvec3 a = glm::dvec3(reference[3]) + d * glm::dvec3(reference[axis]);
    const glm::dvec3 b = glm::dvec3(test[3]) + d * glm::dvec3(test[axis]);
    const double dist = glm::length(a - b);
    e = std::isnan(dist) ? HUGE_VAL : std::max(e, dist);
    if (std::isinf(e)) break;
  }
  return e;
}

float* property_of(Transform& x, TrackTarget target) {
  return target == TrackTarget::kRotation ? &x.rotation.x : target == TrackTarget::kTranslation ? &x.translation.x : &x.scale.x;
}

}  // namespace

void Compressor::descend(std::uint32_t seg, std::span<const float> times) {
  const std::size_t a = animated_.size();
  const std::size_t joints = skeleton_.joint_count();
  const std::size_t nt = times.size();
  if (a == 0 || nt == 0) return;
  const auto parents = skeleton_.parents();
  const double d = static_cast<double>(settings_.virtual_vertex_distance);
  const double tol = static_cast<double>(settings_.tolerance);

  // Each joint and its descendants, in index order (parents before children).
  std::vector<std::vector<std::uint32_t>> subtree(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    for (JointIndex p = static_cast<JointIndex>(j); p != kNoJoint; p = parents[static_cast<std::size_t>(p)]) {
      subtree[static_cast<std::size_t>(p)].push_back(static_cast<std::uint32_t>(j));
    }
  }
  // Per window time: the reference's model matrices, the candidate's local pose, model matrices
  // and errors, and the sample interval.
  std::vector<glm::dmat4> reference(nt * joints), model(nt * joints), scratch(joints);
  std::vector<Transform> local(nt * joints);
  std::vector<double> error(nt * joints);
  std::vector<std::uint32_t> low(nt), high(nt);  // the stored samples around each time
  std::vector<float> alpha(nt);
  {
    SamplingCache cache(clip_);
    std::vector<Transform> reference_local(joints);
    for (std::size_t i = 0; i < nt; ++i) {
      sample_clip(clip_, rest_, times[i], cache, reference_local);
      Transform* l = &local[i * joints];
      std::copy(rest_.begin(), rest_.end(), l);
      sample_candidate(times[i], {l, joints});
      for (std::size_t j = 0; j < joints; ++j) {
        const std::size_t p = static_cast<std::size_t>(parents[j]);
        const glm::dmat4 r = dmatrix_from_transform(reference_local[j]), m = dmatrix_from_transform(l[j]);
        reference[i * joints + j] = parents[j] == kNoJoint ? r : reference[i * joints + p] * r;
        model[i * joints + j] = parents[j] == kNoJoint ? m : model[i * joints + p] * m;
        error[i * joints + j] = vertex_error(reference[i * joints + j], model[i * joints + j], d);
      }
      const float t = times[i] > 0.0f ? std::min(times[i], clip_.duration_s()) : 0.0f;
      bracket(t, low[i], high[i], alpha[i]);
    }
  }

  // The largest error in the subtree of track t's joint with t at its current rate; with
  // `commit`, the window's state takes it.
  const auto evaluate = [&](std::size_t t, bool commit) {
    const std::size_t j = static_cast<std::size_t>(animated_[t].joint);
    const std::vector<std::uint32_t>& below = subtree[j];
    double worst = 0.0;
    for (std::size_t i = 0; i < nt; ++i) {
      Transform* l = &local[i * joints];
      const Transform saved = l[j];
      const std::uint32_t k = low[i], k1 = high[i];
      if (t < rotations_) {
        // Its group of four, as the sampler slerps them (the series' terms depend on all four).
        const std::size_t first = t / 4 * 4;
        slerp_rotations(
            std::min<std::size_t>(4, rotations_ - first), alpha[i],
            [&](std::size_t g, simd::f4& lo, simd::f4& hi) {
              lo = simd::load(&decoded_[k * a + first + g].x);
              hi = align_to(simd::load(&decoded_[k1 * a + first + g].x), lo);
            },
            [&](std::size_t g, simd::f4 q) {
              if (first + g == t) simd::store(property_of(l[j], animated_[t].target), q);
            });
      } else {
        simd::store3(property_of(l[j], animated_[t].target),
                     lerp(simd::load(&decoded_[k * a + t].x), simd::load(&decoded_[k1 * a + t].x), alpha[i]));
      }
      for (const std::uint32_t s : below) {
        const glm::dmat4 m = dmatrix_from_transform(l[s]);
        const JointIndex p = parents[s];
        scratch[s] = p == kNoJoint ? m : (s == j ? model[i * joints + static_cast<std::size_t>(p)] : scratch[static_cast<std::size_t>(p)]) * m;
        const double e = vertex_error(reference[i * joints + s], scratch[s], d);
        worst = std::max(worst, e);
        if (commit) error[i * joints + s] = e;
      }
      if (commit) {
        for (const std::uint32_t s : below) model[i * joints + s] = scratch[s];
      } else {
        l[j] = saved;
      }
    }
    return worst;
  };
  constexpr double kNone = std::numeric_limits<double>::infinity();
  // Moves: one bit less for one component of one track (a component at most kMaxRateDrop bits
  // below the track's largest).
  const std::size_t moves = 3 * a;
  const auto try_drop = [&](std::size_t move) {
    const std::size_t t = move / 3;
    const auto c = static_cast<unsigned>(move % 3);
    const std::uint32_t r = component_rate(seg, t, c);
    if (r == 0) return kNone;
    std::uint32_t others = 0;
    for (unsigned o = 0; o < 3; ++o) others = o == c ? others : std::max(others, component_rate(seg, t, o));
    if (others > r - 1 + kMaxRateDrop) return kNone;
    set_component_rate(seg, t, c, r - 1);
    const double e = evaluate(t, false);
    set_component_rate(seg, t, c, r);
    return e;
  };
  // Costs are the subtree errors a drop would leave; after other drops they are lower bounds
  // (errors only grow as bits go), so the cheapest is evaluated again before it is taken.
  std::vector<double> cost(moves);
  std::vector<bool> fresh(moves, true);
  for (std::size_t m = 0; m < moves; ++m) cost[m] = try_drop(m);
  for (;;) {
    std::size_t best = moves;
    for (std::size_t m = 0; m < moves; ++m) {
      if (cost[m] <= tol && (best == moves || cost[m] < cost[best])) best = m;
    }
    if (best == moves) break;
    if (!fresh[best]) {
      cost[best] = try_drop(best);
      fresh[best] = true;
      continue;  // the cheapest again, with this cost
    }
    const std::size_t track = best / 3;
    const auto c = static_cast<unsigned>(best % 3);
    set_component_rate(seg, track, c, component_rate(seg, track, c) - 1);
    evaluate(track, true);
    const std::vector<std::uint32_t>& below = subtree[static_cast<std::size_t>(animated_[track].joint)];
    for (std::size_t m = 0; m < moves; ++m) {
      // Moves whose subtree meets the changed one see other errors now; those of the same track,
      // other bounds on their rates.
      const auto& theirs = subtree[static_cast<std::size_t>(animated_[m / 3].joint)];
      if (std::binary_search(below.begin(), below.end(), theirs.front()) ||
          std::binary_search(theirs.begin(), theirs.end(), below.front())) {
        fresh[m] = false;
      }
      if (m / 3 == track) cost[m] = try_drop(m), fresh[m] = true;
    }
  }
}

}  // namespace sinew::compressed
