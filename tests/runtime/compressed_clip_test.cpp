// Compressed clips on hand-computed cases: stripped tracks, the quantisation of known values,
// forward against random-access sampling (the blob's validation: compressed_clip_from_bytes_test.cpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "sinew/offline/clip_compressor.hpp"
#include "sinew/runtime/compressed_clip.hpp"
#include "sinew/runtime/sampler.hpp"
#include "compressed_clip_test_support.hpp"

namespace sinew {
namespace {

using namespace compressed_clip_test;

TEST(CompressedClip, RestPoseTracksAreStrippedAndConstantsKeptExactly) {
  const Skeleton s = chain();
  const Clip clip = chain_clip();
  CompressionReport report;
  auto c = compress_clip(s, clip, {}, &report);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(report.default_tracks, 1u);       // joint 1's scale, at rest throughout
  ASSERT_EQ(c->constant_track_count(), 1u);   // joint 2's translation (0.5, 0.25, 0)
  EXPECT_EQ(c->tracks()[0].joint, 2);
  EXPECT_EQ(c->tracks()[0].target, TrackTarget::kTranslation);
  EXPECT_EQ(c->rotation_track_count(), 2u);
  EXPECT_EQ(c->vec3_track_count(), 1u);
  std::vector<Transform> out(3);
  CompressedSamplingCache cache(*c);
  sample_clip(*c, s.rest_local(), 0.77f, cache, out);
  EXPECT_EQ(out[2].translation, glm::vec3(0.5f, 0.25f, 0));
  EXPECT_EQ(out[1].scale, glm::vec3(1));
  // Morph weights are carried as they were.
  std::vector<float> weights(2);
  sample_weights(c->weights(), 1.5f, weights);
  EXPECT_FLOAT_EQ(weights[0], 0.75f);   // halfway from 0.5 to 1
  EXPECT_FLOAT_EQ(weights[1], 0.125f);  // halfway from 0.25 to 0
}

TEST(CompressedClip, AClipOfRestPoseOnlyStoresNoTrack) {
  const Skeleton s = chain();
  ClipBuilder b("still");
  const std::vector<float> t = {0.0f, 1.0f};
  const std::vector<glm::quat> q = {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0)};
  b.add_rotation(1, Interpolation::kLinear, t, q);
  const Clip clip = std::move(b).build(3).value();
  auto c = compress_clip(s, clip);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->tracks().size(), 0u);
  std::vector<Transform> out(3);
  CompressedSamplingCache cache(*c);
  sample_clip(*c, s.rest_local(), 0.5f, cache, out);
  EXPECT_EQ(out[1].translation, glm::vec3(0.5f, 0, 0));
}

// One translation track, x from 0 to 1: its range is [0, 1] and one bit per component maps the
// two keys exactly onto the range's ends; lerp gives the midpoint exactly.
TEST(CompressedClip, AKnownRangeMapsExactlyAtItsEnds) {
  const Skeleton s = single_joint();
  ClipBuilder b("line");
  const std::vector<float> t = {0.0f, 1.0f};
  const std::vector<glm::vec3> v = {glm::vec3(0), glm::vec3(1, 0, 0)};
  b.add_translation(0, Interpolation::kLinear, t, v);
  const Clip clip = std::move(b).build(1).value();
  auto c = compress_clip(s, clip);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->animated_track_count(), 1u);
  EXPECT_EQ(c->sample_count(), 2u);
  EXPECT_EQ(c->bit_rate(0, 0), 1u);
  std::vector<Transform> out(1);
  CompressedSamplingCache cache(*c);
  sample_clip(*c, s.rest_local(), 0.0f, cache, out);
  EXPECT_EQ(out[0].translation, glm::vec3(0));
  sample_clip(*c, s.rest_local(), 1.0f, cache, out);
  EXPECT_EQ(out[0].translation, glm::vec3(1, 0, 0));
  sample_clip(*c, s.rest_local(), 0.5f, cache, out);
  EXPECT_EQ(out[0].translation, glm::vec3(0.5f, 0, 0));
}

// x = 0, 0.25, 1 at 0, 1, 2 s with a tolerance of 0.01: a translation error moves every virtual
// vertex by its length, so the rate is the smallest r with |round(0.25 (2^r - 1)) / (2^r - 1) -
// 0.25| <= 0.01: r = 2 gives 1/3 (0.083 off), 3 gives 2/7 (0.036), 4 gives 4/15 (0.017), 5 gives
// 8/31 (0.0081).
TEST(CompressedClip, TheBitRateIsTheLowestWithinTheTolerance) {
  const Skeleton s = single_joint();
  ClipBuilder b("steps");
  const std::vector<float> t = {0.0f, 1.0f, 2.0f};
  const std::vector<glm::vec3> v = {glm::vec3(0), glm::vec3(0.25f, 0, 0), glm::vec3(1, 0, 0)};
  b.add_translation(0, Interpolation::kLinear, t, v);
  const Clip clip = std::move(b).build(1).value();
  CompressionSettings settings;
  settings.tolerance = 0.01f;
  CompressionReport report;
  auto c = compress_clip(s, clip, settings, &report);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->bit_rate(0, 0), 5u);
  std::vector<Transform> out(1);
  CompressedSamplingCache cache(*c);
  sample_clip(*c, s.rest_local(), 1.0f, cache, out);
  EXPECT_FLOAT_EQ(out[0].translation.x, 8.0f / 31.0f);
  EXPECT_NEAR(report.error.max_m, 8.0f / 31.0f - 0.25f, 1e-6f);
}

TEST(CompressedClip, ErrorWithinTheToleranceOnKeysAndMidpoints) {
  const Skeleton s = chain();
  const Clip clip = chain_clip();
  for (const float tolerance : {1e-4f, 1e-3f}) {
    CompressionSettings settings;
    settings.tolerance = tolerance;
    CompressionReport report;
    auto c = compress_clip(s, clip, settings, &report);
    ASSERT_TRUE(c) << c.error().message;
    const ClipError e = measure_clip_error(s, s.rest_local(), clip, compressed_pose_sampler(*c, s.rest_local()),
                                           settings.virtual_vertex_distance, error_sample_times(clip));
    EXPECT_LE(e.max_m, tolerance);
    EXPECT_GT(e.max_m, 0.0f);
    EXPECT_EQ(report.raw_bytes, raw_key_bytes(clip));
    EXPECT_EQ(report.compressed_bytes, c->bytes().size());
  }
}

TEST(CompressedClip, RawKeyBytesCountTimesAndValuesAsFloat32) {
  // Two rotation keys (4 + 16 each), three translation keys (4 + 12), one cubic scale key
  // (4 + 3 * 12), two weight keys of three weights (4 + 12).
  ClipBuilder b("count");
  const std::vector<float> t2 = {0, 1}, t3 = {0, 1, 2}, t1 = {0};
  const std::vector<glm::quat> q = {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0)};
  const std::vector<glm::vec3> v3(3, glm::vec3(0)), cubic(3, glm::vec3(1));
  const std::vector<float> w(6, 0.0f);
  b.add_rotation(0, Interpolation::kLinear, t2, q);
  b.add_translation(0, Interpolation::kLinear, t3, v3);
  b.add_scale(0, Interpolation::kCubicSpline, t1, cubic);
  b.add_weights(0, 3, Interpolation::kLinear, t2, w);
  const Clip clip = std::move(b).build(1).value();
  EXPECT_EQ(raw_key_bytes(clip), 2u * 20 + 3u * 16 + 1u * 40 + 2u * 16);
}

TEST(CompressedClip, RawPoseBytesAreTenFloatsPerJointAndSample) {
  // ACL's raw size: 3 joints x 61 samples (2 s at 30 Hz) x 40 bytes, whatever is animated.
  const Skeleton s = chain();
  CompressionReport report;
  auto c = compress_clip(s, chain_clip(), {}, &report);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(report.source_samples, 61u);
  EXPECT_EQ(report.raw_pose_bytes, 3u * 61u * 40u);
  EXPECT_EQ(raw_pose_bytes(s, 61), 3u * 61u * 40u);
}

TEST(CompressedClip, AnOversampledClipIsStoredAtFewerSamples) {
  // A translation moving at constant speed, keyed at 120 Hz for 2 s: lerp between every 4th key
  // is exact, so the compressor keeps one sample in four (30 Hz), the coarsest it tries; the
  // same motion keyed with a kink every 1/40 s (a zig-zag of 2 cm at 1/40 s) keeps every key.
  const Skeleton s = single_joint();
  const auto make = [](bool zigzag) {
    ClipBuilder b("dense");
    std::vector<float> t;
    std::vector<glm::vec3> v;
    for (int k = 0; k <= 240; ++k) {
      t.push_back(static_cast<float>(k) / 120.0f);
      const float kink = zigzag && (k % 3 == 1) ? 0.02f : 0.0f;
      v.push_back(glm::vec3(0.5f * t.back(), kink, 0));
    }
    b.add_translation(0, Interpolation::kLinear, t, v);
    return std::move(b).build(1).value();
  };
  CompressionReport smooth, kinked;
  auto a = compress_clip(s, make(false), {}, &smooth);
  auto b = compress_clip(s, make(true), {}, &kinked);
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_FLOAT_EQ(a->samples_per_second(), 30.0f);
  EXPECT_EQ(a->sample_count(), 61u);
  EXPECT_FLOAT_EQ(b->samples_per_second(), 120.0f);
  EXPECT_EQ(b->sample_count(), 241u);
  EXPECT_FLOAT_EQ(smooth.samples_per_second, 30.0f);
  // Both are raw 241 samples of one joint for ACL's ratio.
  EXPECT_EQ(smooth.source_samples, 241u);
  EXPECT_EQ(kinked.source_samples, 241u);
  EXPECT_LE(smooth.error.max_m, CompressionSettings{}.tolerance);
  EXPECT_LE(kinked.error.max_m, CompressionSettings{}.tolerance);
}

TEST(CompressedClip, MorphWeightRunsAreStoredOnceAndSampleBitForBit) {
  // Two weights, keys at 0..5 s: (0, 1) three times then (0.5, 1) three times. Keys 1 and 4 lie
  // inside runs of equal keys, so the blob keeps 0, 2, 3 and 5; a second, constant track keeps
  // one key. Every sample equals the original's exactly.
  const Skeleton s = single_joint();
  ClipBuilder b("faces");
  const std::vector<float> t = {0, 1, 2, 3, 4, 5};
  const std::vector<float> runs = {0, 1, 0, 1, 0, 1, 0.5f, 1, 0.5f, 1, 0.5f, 1};
  const std::vector<float> flat(12, 0.25f);
  b.add_weights(0, 2, Interpolation::kLinear, t, runs);
  b.add_weights(1, 2, Interpolation::kLinear, t, flat);
  b.add_rotation(0, Interpolation::kLinear, t,
                 std::vector<glm::quat>(6, glm::angleAxis(0.3f, glm::vec3(0, 0, 1))));
  const Clip clip = std::move(b).build(1).value();
  auto c = compress_clip(s, clip);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->weights().weights_tracks().size(), 2u);
  EXPECT_EQ(c->weights().weights_tracks()[0].key_count, 4u);
  EXPECT_EQ(c->weights().weights_tracks()[1].key_count, 1u);
  for (int k = 0; k <= 60; ++k) {
    const float time = 0.0913f * static_cast<float>(k);
    std::vector<float> want(4), got(4);
    sample_weights(clip, time, want);
    sample_weights(c->weights(), time, got);
    EXPECT_EQ(want, got) << "at " << time;
  }
}

void expect_same_pose(std::span<const Transform> a, std::span<const Transform> b) {
  for (std::size_t j = 0; j < a.size(); ++j) {
    EXPECT_EQ(a[j].translation, b[j].translation) << j;
    EXPECT_EQ(a[j].scale, b[j].scale) << j;
    // q and -q are one rotation; the cursors may hold either.
    const glm::quat& p = a[j].rotation;
    const glm::quat& q = b[j].rotation;
    const bool same = p == q || p == -q;
    EXPECT_TRUE(same) << j << " " << rotation_distance(p, q);
  }
}

TEST(CompressedClip, ForwardBackwardAndRandomAccessAgree) {
  const Skeleton s = chain();
  const Clip clip = chain_clip();
  auto c = compress_clip(s, clip);
  ASSERT_TRUE(c) << c.error().message;
  // Forward in caller-owned storage, as a per-character block would hold it.
  std::vector<glm::vec4> storage(CompressedCursors::storage_size(*c));
  CompressedCursors forward = CompressedCursors::bind(*c, storage);
  std::vector<Transform> a(3), b(3);
  std::vector<float> times;
  for (float t = -0.1f; t < 2.2f; t += 1.0f / 60.0f) times.push_back(t);
  for (int i = 0; i < 40; ++i) times.push_back(2.1f - static_cast<float>(i) * 0.05f);  // backwards
  unsigned seed = 7;
  for (int i = 0; i < 40; ++i) {
    seed = seed * 1664525u + 1013904223u;
    times.push_back(static_cast<float>(seed >> 8) / static_cast<float>(1u << 24) * 2.0f);  // jumping
  }
  times.push_back(std::nanf(""));
  for (const float t : times) {
    sample_clip(*c, s.rest_local(), t, forward, a);
    CompressedSamplingCache fresh(*c);  // random access: nothing decoded yet
    sample_clip(*c, s.rest_local(), t, fresh, b);
    expect_same_pose(a, b);
  }
}

TEST(CompressedClip, DecompressedClipSamplesLikeTheCompressedOne) {
  const Skeleton s = chain();
  const Clip clip = chain_clip();
  auto c = compress_clip(s, clip);
  ASSERT_TRUE(c) << c.error().message;
  auto d = decompress_clip(*c);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_FLOAT_EQ(d->duration_s(), clip.duration_s());
  std::vector<Transform> a(3), b(3);
  CompressedSamplingCache cc(*c);
  SamplingCache dc(*d);
  for (std::uint32_t i = 0; i < c->sample_count(); ++i) {
    const float t = std::min(c->sample_time(i), c->duration_s());
    sample_clip(*c, s.rest_local(), t, cc, a);
    sample_clip(*d, s.rest_local(), t, dc, b);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_NEAR(glm::length(a[j].translation - b[j].translation), 0.0f, 1e-6f);
      EXPECT_LT(rotation_distance(a[j].rotation, b[j].rotation), 1e-6f);
    }
  }
}

// Samples that interpolation between their neighbours reproduces are not stored: of a clip of
// constant velocities only each segment's first sample and the clip's last are (the blob's masks
// say which); sampling interpolates across the gaps, within the tolerance at every key and
// midpoint, forward as at random, and decompress_clip gives one key per stored sample.
TEST(CompressedClip, SamplesInterpolationReproducesAreLeftOut) {
  const Skeleton s = chain();
  for (const bool irregular : {false, true}) {
    for (const std::uint32_t per_segment : {8u, 16u, 32u}) {
      SCOPED_TRACE(irregular ? "table of times" : "uniform");
      const Clip clip = linear_clip(irregular);
      CompressionSettings settings;
      settings.samples_per_segment = per_segment;
      CompressionReport report;
      auto c = compress_clip(s, clip, settings, &report);
      ASSERT_TRUE(c) << c.error().message;
      EXPECT_EQ(c->samples_per_second() == 0.0f, irregular);
      const std::uint32_t n = c->sample_count(), p = c->samples_per_segment();
      const bool last_alone = (n - 1) % p == 0;  // the last sample is a segment's first
      EXPECT_EQ(c->stored_sample_count(), c->segment_count() + (last_alone ? 0u : 1u)) << per_segment;
      for (std::uint32_t i = 0; i < n; ++i) EXPECT_EQ(c->sample_stored(i), i % p == 0 || i + 1 == n) << per_segment << " " << i;
      EXPECT_LE(report.error.max_m, settings.tolerance);
      const ClipError e = measure_clip_error(s, s.rest_local(), clip, compressed_pose_sampler(*c, s.rest_local()),
                                             settings.virtual_vertex_distance, error_sample_times(clip));
      EXPECT_LE(e.max_m, settings.tolerance) << per_segment;
      std::vector<Transform> a(3), b(3);
      CompressedSamplingCache forward(*c);
      for (float t = 0.0f; t < 1.6f; t += 1.0f / 240.0f) {
        sample_clip(*c, s.rest_local(), t, forward, a);
        CompressedSamplingCache fresh(*c);
        sample_clip(*c, s.rest_local(), t, fresh, b);
        for (std::size_t j = 0; j < 3; ++j) {
          EXPECT_EQ(a[j].translation, b[j].translation) << t;
          EXPECT_TRUE(a[j].rotation == b[j].rotation || a[j].rotation == -b[j].rotation) << t;
        }
        // The root at a constant velocity: exact between any two stored samples, to float rounding
        // and the quantisation (within the tolerance).
        const float tc = std::min(t, clip.duration_s());
        EXPECT_NEAR(a[0].translation.x, 0.1f * tc, 1e-4f) << t;
        EXPECT_NEAR(a[0].translation.y, 0.02f * tc, 1e-4f) << t;
      }
      // Backwards and jumping, with the same cursors.
      unsigned seed = 11;
      for (int i = 0; i < 80; ++i) {
        seed = seed * 1664525u + 1013904223u;
        const float t = i < 40 ? 1.55f - static_cast<float>(i) * 0.037f : static_cast<float>(seed >> 8) / static_cast<float>(1u << 24) * 1.6f;
        sample_clip(*c, s.rest_local(), t, forward, a);
        CompressedSamplingCache fresh(*c);
        sample_clip(*c, s.rest_local(), t, fresh, b);
        for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(a[j].translation, b[j].translation) << t;
      }
      auto d = decompress_clip(*c);
      ASSERT_TRUE(d) << d.error().message;
      for (const JointTrack& track : d->joint_tracks()) EXPECT_EQ(track.key_count, c->stored_sample_count());
    }
  }
}

TEST(CompressClip, RejectsUnusableSettings) {
  const Skeleton s = chain();
  const Clip clip = chain_clip();
  CompressionSettings bad;
  bad.tolerance = 0.0f;
  EXPECT_FALSE(compress_clip(s, clip, bad));
  bad = {};
  bad.virtual_vertex_distance = -1.0f;
  EXPECT_FALSE(compress_clip(s, clip, bad));
  bad = {};
  bad.samples_per_segment = 0;
  EXPECT_FALSE(compress_clip(s, clip, bad));
}

}  // namespace
}  // namespace sinew
