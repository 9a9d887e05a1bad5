// The motion database's checks and layout, and the search: hand-computed distances and the tie
// rule, then the box search against brute force on 10,000 random queries over random databases
// (with continuing frames, transition costs and tag filters), and that a query allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sinew/runtime/motion_database.hpp"
#include "sinew/runtime/motion_search.hpp"

#include "count_allocations.hpp"

namespace sinew {
namespace {

// `frames` frames of one root_velocity channel (2 dims) plus one trajectory_position channel
// with `offsets` offsets; raw features from `raw` (frames x dims); mean 0 and scale 1 unless given.
MotionDatabaseDesc desc_of(std::size_t frames, std::size_t offsets, std::vector<float> raw, std::uint32_t clips = 1) {
  MotionDatabaseDesc d;
  d.root_joint = "root";
  d.channels.push_back({"root_velocity", MotionChannelKind::kRootVelocity, "", {}, 1.0f, "root_velocity", 0, 2});
  std::vector<float> off;
  for (std::size_t i = 0; i < offsets; ++i) off.push_back(0.5f * static_cast<float>(i + 1));
  d.channels.push_back({"trajectory", MotionChannelKind::kTrajectoryPosition, "", off, 1.0f, "trajectory", 2,
                        static_cast<std::uint32_t>(2 * offsets)});
  const std::size_t dims = 2 + 2 * offsets;
  d.mean.assign(dims, 0.0f);
  d.scale.assign(dims, 1.0f);
  const std::size_t per_clip = (frames + clips - 1) / clips;
  for (std::uint32_t c = 0; c < clips; ++c) d.clips.push_back({"clip" + std::to_string(c), 10.0f, static_cast<std::uint32_t>(per_clip + 2)});
  for (std::size_t f = 0; f < frames; ++f) d.frames.push_back({static_cast<std::uint32_t>(f / per_clip), static_cast<std::uint32_t>(f % per_clip), 0});
  d.raw_features = std::move(raw);
  return d;
}

TEST(MotionDatabase, RejectsBadDescriptions) {
  auto expect_error = [](MotionDatabaseDesc d, const std::string& part) {
    Result<MotionDatabase> db = MotionDatabase::create(std::move(d));
    ASSERT_FALSE(db.ok()) << part;
    EXPECT_NE(db.error().message.find(part), std::string::npos) << db.error().message;
  };
  const std::vector<float> raw(3 * 4, 0.5f);
  EXPECT_TRUE(MotionDatabase::create(desc_of(3, 1, raw)).ok());
  {
    auto d = desc_of(3, 1, raw);
    d.raw_features[5] = std::numeric_limits<float>::quiet_NaN();
    expect_error(d, "frame 1: feature 1 is not finite");
  }
  {
    auto d = desc_of(3, 1, raw);
    d.scale[3] = 0.0f;
    expect_error(d, "scale 3");
  }
  {
    auto d = desc_of(3, 1, raw);
    d.channels[1].dims = 3;
    expect_error(d, "channel 1 ('trajectory')");
  }
  {
    auto d = desc_of(3, 1, raw);
    d.frames[2].key = d.frames[1].key;
    expect_error(d, "frame 2: out of order");
  }
  {
    auto d = desc_of(3, 1, raw);
    d.frames[0].tags = 1;
    expect_error(d, "frame 0: tag bits");
  }
  {
    auto d = desc_of(3, 1, raw);
    d.raw_features.pop_back();
    expect_error(d, "features: 11 floats for 3 frames of 4 dims");
  }
}

TEST(MotionDatabase, NormalisesAndLaysOutBlocksAndBoxes) {
  // 20 frames of 4 dims: raw value of frame f, dim d = f + 10 d; mean 1 per dim, scale 0.5.
  std::vector<float> raw;
  for (int f = 0; f < 20; ++f)
    for (int d = 0; d < 4; ++d) raw.push_back(static_cast<float>(f + 10 * d));
  auto desc = desc_of(20, 1, raw);
  desc.mean.assign(4, 1.0f);
  desc.scale.assign(4, 0.5f);
  Result<MotionDatabase> db = MotionDatabase::create(desc);
  ASSERT_TRUE(db.ok()) << db.error().message;
  EXPECT_EQ(db->dims(), 4u);
  EXPECT_EQ(db->block_count(), 2u);
  EXPECT_FLOAT_EQ(db->features(3)[2], (3.0f + 20.0f - 1.0f) * 0.5f);
  // Block 1 holds frames 16..19 and repeats frame 19 after them.
  EXPECT_FLOAT_EQ(db->block_features(1)[2 * 16 + 0], db->features(16)[2]);
  EXPECT_FLOAT_EQ(db->block_features(1)[2 * 16 + 7], db->features(19)[2]);
  EXPECT_EQ(db->large_box_count(), 1u);
  EXPECT_FLOAT_EQ(db->box_min(0, 1), db->features(0)[1]);
  EXPECT_FLOAT_EQ(db->box_max(0, 1), db->features(15)[1]);
  EXPECT_FLOAT_EQ(db->box_min(1, 1), db->features(16)[1]);
  EXPECT_FLOAT_EQ(db->large_box_min(0, 1), db->features(0)[1]);
  EXPECT_FLOAT_EQ(db->large_box_max(0, 1), db->features(19)[1]);
  // Lanes past the last box are far from everything.
  EXPECT_FLOAT_EQ(db->small_box_lanes_min(0)[1 * 8 + 2], 3e38f);
  EXPECT_FLOAT_EQ(db->large_box_lanes_max(0)[3 * 8 + 1], 3e38f);
  // A raw query is normalised like the frames; a NaN component is named.
  std::vector<float> q(4);
  EXPECT_FALSE(db->normalise(db->raw_features(7), q).has_value());
  for (int d = 0; d < 4; ++d) EXPECT_EQ(q[d], db->features(7)[d]);
  std::vector<float> bad(db->raw_features(7).begin(), db->raw_features(7).end());
  bad[3] = std::numeric_limits<float>::infinity();
  const auto error = db->normalise(bad, q);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->message, "motion query: channel 'trajectory' component 1 is not finite");
}

TEST(MotionDatabase, NextFrameStopsAtClipEnds) {
  auto desc = desc_of(6, 1, std::vector<float>(6 * 4, 1.0f), 2);  // clip 0: keys 0..2, clip 1: keys 0..2
  desc.frames[1].key = 1;
  desc.frames[2].key = 3;  // a gap: key 2 excluded
  Result<MotionDatabase> db = MotionDatabase::create(desc);
  ASSERT_TRUE(db.ok()) << db.error().message;
  EXPECT_EQ(db->next_frame(0), 1u);
  EXPECT_EQ(db->next_frame(1), kNoMotionFrame);  // key 2 is not searchable
  EXPECT_EQ(db->next_frame(2), kNoMotionFrame);  // the next frame is another clip's
  EXPECT_EQ(db->next_frame(5), kNoMotionFrame);
  EXPECT_EQ(db->frame_of(0, 3), 2u);
  EXPECT_EQ(db->frame_of(0, 2), kNoMotionFrame);
  EXPECT_EQ(db->frame_of(1, 2), 5u);
}

TEST(MotionSearch, HandComputedDistancesAndTies) {
  // Three frames of 4 dims; the query (1, 0, 0, 0).
  const std::vector<float> raw = {0, 0, 0, 0,   // distance 1
                                  1, 0, 0, 1,   // distance 1 (ties with frame 0)
                                  1, 0.5f, 0, 0};  // distance 0.25
  Result<MotionDatabase> db = MotionDatabase::create(desc_of(3, 1, raw));
  ASSERT_TRUE(db.ok());
  const std::vector<float> q = {1, 0, 0, 0};
  EXPECT_FLOAT_EQ(motion_distance(*db, q, 0), 1.0f);
  EXPECT_FLOAT_EQ(motion_distance(*db, q, 2), 0.25f);
  std::vector<float> parts(2);
  motion_channel_costs(*db, q, 1, parts);
  EXPECT_FLOAT_EQ(parts[0], 0.0f);
  EXPECT_FLOAT_EQ(parts[1], 1.0f);
  for (auto search : {&search_brute_force}) {
    MotionMatch m = search(*db, q, {});
    EXPECT_EQ(m.frame, 2u);
    EXPECT_FLOAT_EQ(m.cost, 0.25f);
  }
  EXPECT_EQ(search_boxes(*db, q, {}).frame, 2u);
  // Continuing from frame 1 with a transition cost of 0.75: frame 2 costs 1.0, frame 1 costs 1.0
  // as well; frame 0 costs 1.75. The tie goes to the lower index: frame 1.
  MotionSearchOptions o;
  o.continuing_frame = 1;
  o.transition_cost = 0.75f;
  EXPECT_EQ(search_brute_force(*db, q, o).frame, 1u);
  EXPECT_EQ(search_boxes(*db, q, o).frame, 1u);
  EXPECT_FLOAT_EQ(search_boxes(*db, q, o).cost, 1.0f);
  // Continuing from frame 2: nothing beats it.
  o.continuing_frame = 2;
  EXPECT_EQ(search_boxes(*db, q, o).frame, 2u);
  EXPECT_FLOAT_EQ(search_boxes(*db, q, o).cost, 0.25f);
  // Excluding frame 2 by transition cost 0 and query (0.5, 0, 0, 0.5): frames 0 and 1 both at 0.5; 0 wins.
  const std::vector<float> mid = {0.5f, 0, 0, 0.5f};
  MotionDatabaseDesc d = desc_of(3, 1, raw);
  Result<MotionDatabase> db2 = MotionDatabase::create(d);
  EXPECT_EQ(search_brute_force(*db2, mid, {}).frame, 0u);
  EXPECT_EQ(search_boxes(*db2, mid, {}).frame, 0u);
  // A NaN query or transition cost finds nothing.
  const std::vector<float> nan_q = {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0};
  EXPECT_EQ(search_boxes(*db, nan_q, {}).frame, kNoMotionFrame);
  EXPECT_EQ(search_brute_force(*db, nan_q, {}).frame, kNoMotionFrame);
  MotionSearchOptions nan_cost;
  nan_cost.transition_cost = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(search_boxes(*db, q, nan_cost).frame, kNoMotionFrame);
  EXPECT_EQ(search_brute_force(*db, q, nan_cost).frame, kNoMotionFrame);
  nan_cost.transition_cost = -0.5f;  // negative: refused too
  EXPECT_EQ(search_boxes(*db, q, nan_cost).frame, kNoMotionFrame);
}

TEST(MotionSearch, TagFilters) {
  std::vector<float> raw(40 * 4);
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<float>(i % 7);
  auto d = desc_of(40, 1, raw);
  d.tag_names = {"crouch", "jump"};
  for (std::size_t f = 0; f < 40; ++f) d.frames[f].tags = (f >= 20 ? 1u : 0u) | (f % 5 == 0 ? 2u : 0u);
  Result<MotionDatabase> db = MotionDatabase::create(d);
  ASSERT_TRUE(db.ok());
  const std::vector<float> q = {0, 1, 2, 3};
  MotionSearchOptions o;
  o.required_tags = 1;
  o.forbidden_tags = 2;
  const MotionMatch exact = search_brute_force(*db, q, o);
  ASSERT_NE(exact.frame, kNoMotionFrame);
  EXPECT_GE(exact.frame, 20u);
  EXPECT_NE(exact.frame % 5, 0u);
  EXPECT_EQ(search_boxes(*db, q, o).frame, exact.frame);
  o.required_tags = 3;
  o.forbidden_tags = 1;  // contradictory: nothing
  EXPECT_EQ(search_boxes(*db, q, o).frame, kNoMotionFrame);
  EXPECT_EQ(search_brute_force(*db, q, o).frame, kNoMotionFrame);
}

// Random walks (so that runs of frames are close, like mocap) with random queries: near frames,
// far from all, exact copies of frames, and duplicated frames (ties).
TEST(MotionSearch, BoxesEqualBruteForceOnTenThousandQueries) {
  std::mt19937 rng(24);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int queries = 0;
  std::uint64_t skipped = 0, costed = 0;
  for (const std::size_t offsets : {3u, 12u}) {
    const std::size_t frames = offsets == 3 ? 5000 : 1237;
    const std::size_t dims = 2 + 2 * offsets;
    std::vector<float> raw(frames * dims);
    std::vector<float> x(dims, 0.0f);
    for (std::size_t f = 0; f < frames; ++f) {
      if (f % 400 == 0)
        for (float& v : x) v = 3.0f * normal(rng);  // a new "clip"
      for (float& v : x) v += 0.1f * normal(rng);
      for (std::size_t d = 0; d < dims; ++d) raw[f * dims + d] = x[d];
      if (f % 97 == 5 && f > 40)  // an exact duplicate of a frame in an earlier block
        for (std::size_t d = 0; d < dims; ++d) raw[f * dims + d] = raw[(f - 40) * dims + d];
    }
    auto desc = desc_of(frames, offsets, raw, 3);
    desc.tag_names = {"a", "b"};
    for (std::size_t f = 0; f < frames; ++f) desc.frames[f].tags = static_cast<std::uint32_t>((f / 300) % 4);
    for (std::size_t d = 0; d < dims; ++d) desc.scale[d] = 0.5f + unit(rng);
    Result<MotionDatabase> db = MotionDatabase::create(desc);
    ASSERT_TRUE(db.ok()) << db.error().message;
    std::vector<float> q(dims);
    for (int i = 0; i < 5000; ++i) {
      const auto near = static_cast<std::uint32_t>(rng() % frames);
      const int kind = i % 4;
      for (std::size_t d = 0; d < dims; ++d) {
        const float base = db->features(near)[d];
        q[d] = kind == 0 ? base : kind == 1 ? base + 0.05f * normal(rng) : kind == 2 ? base + normal(rng) : 4.0f * normal(rng);
      }
      MotionSearchOptions o;
      if (i % 3 != 0) o.continuing_frame = db->next_frame(near);
      o.transition_cost = (i % 5) == 0 ? 0.0f : 0.02f * static_cast<float>(i % 7);
      if (i % 8 == 0) {
        // Continuing a duplicate at no transition cost: its twin 40 frames earlier ties at 0 and wins.
        const auto dup = static_cast<std::uint32_t>(97 * (1 + rng() % (frames / 97 - 1)) + 5);
        for (std::size_t d = 0; d < dims; ++d) q[d] = db->features(dup)[d];
        o.continuing_frame = dup;
        o.transition_cost = 0.0f;
        ASSERT_EQ(search_brute_force(*db, q, o).frame, dup - 40);
      }
      if (i % 11 == 0) o.required_tags = 1;
      if (i % 13 == 0) o.forbidden_tags = 2;
      MotionSearchStats stats;
      const MotionMatch exact = search_brute_force(*db, q, o);
      const MotionMatch boxes = search_boxes(*db, q, o, &stats);
      ASSERT_EQ(boxes.frame, exact.frame) << "query " << i << " offsets " << offsets;
      ASSERT_EQ(boxes.cost, exact.cost) << "query " << i;
      skipped += stats.blocks_skipped + 4u * stats.large_boxes_skipped;
      costed += stats.blocks_costed;
      ++queries;
    }
  }
  EXPECT_EQ(queries, 10000);
  EXPECT_GT(skipped, costed);  // the boxes do cull (most blocks, on these walks)
}

TEST(MotionSearch, AQueryAllocatesNothing) {
  std::vector<float> raw(300 * 8);
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = std::sin(0.01f * static_cast<float>(i));
  Result<MotionDatabase> db = MotionDatabase::create(desc_of(300, 3, raw));
  ASSERT_TRUE(db.ok());
  const std::vector<float> q(8, 0.1f);
  std::vector<float> parts(2);
  std::vector<float> normalised(8);
  MotionSearchOptions o;
  o.continuing_frame = 17;
  o.transition_cost = 0.1f;
  const std::size_t before = sinew::test::g_allocations.load();
  const MotionMatch a = search_boxes(*db, q, o);
  const MotionMatch b = search_brute_force(*db, q, o);
  motion_channel_costs(*db, q, a.frame, parts);
  const bool normalised_ok = !db->normalise(db->raw_features(3), normalised).has_value();
  EXPECT_EQ(sinew::test::g_allocations.load(), before);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_TRUE(normalised_ok);
}

}  // namespace
}  // namespace sinew
