// Blend spaces against hand-computed weights, the shared phase, marker alignment, transition
// sync and the load errors.
#include <gtest/gtest.h>

#include "locomotion_rig.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::graph::test {
namespace {

constexpr float kTolerance = 1e-5f;

std::vector<float> weights(const Instance& instance, std::size_t space = 0) {
  const auto w = instance.blend_space_weights(space);
  return {w.begin(), w.end()};
}

void expect_weights(const Instance& instance, std::vector<float> expected) {
  const std::vector<float> got = weights(instance);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], kTolerance) << "sample " << i;
}

TEST(BlendSpace, OneDimensionInterpolatesBetweenNeighboursAndClampsOutside) {
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat);
  // Written out of order: weights follow positions, not file order.
  BlendSpaceDesc& s = g.blend_space("move", {"speed"});
  add_sample(s, clip_motion("Run"), {3.0});
  add_sample(s, clip_motion("Walk"), {0.0});
  add_sample(s, clip_motion("Sprint"), {1.0});
  s.sync = false;
  g.root(blend_space_motion("move"));
  Instance instance(bind_or_die(g.desc(), rig));
  const std::pair<double, std::vector<float>> cases[] = {
      {-1.0, {0.0f, 1.0f, 0.0f}}, {0.0, {0.0f, 1.0f, 0.0f}}, {0.25, {0.0f, 0.75f, 0.25f}},
      {1.0, {0.0f, 0.0f, 1.0f}},  {2.0, {0.5f, 0.0f, 0.5f}},  {5.0, {1.0f, 0.0f, 0.0f}}};
  for (const auto& [x, expected] : cases) {
    instance.set_number(0, x);
    instance.update(0.01);
    SCOPED_TRACE(x);
    expect_weights(instance, expected);
  }
}

// Samples at the corners of the unit square: Bowyer-Watson in sample order makes the triangles
// (0,0)(1,0)(0,1) and (1,0)(1,1)(0,1) (the fourth point lies on the first triangle's circle).
GraphBuilder square() {
  GraphBuilder g;
  g.parameter("x", ParamType::kFloat).parameter("y", ParamType::kFloat);
  BlendSpaceDesc& s = g.blend_space("grid", {"x", "y"});
  add_sample(s, clip_motion("Walk"), {0.0, 0.0});
  add_sample(s, clip_motion("Run"), {1.0, 0.0});
  add_sample(s, clip_motion("Turn"), {0.0, 1.0});
  add_sample(s, clip_motion("Sprint"), {1.0, 1.0});
  g.root(blend_space_motion("grid"));
  return g;
}

TEST(BlendSpace, TwoDimensionsUseBarycentricsInsideAndTheNearestEdgeOutside) {
  const Rig rig = make_locomotion_rig();
  const GraphBuilder g = square();
  Instance instance(bind_or_die(g.desc(), rig));
  const auto& layout = instance.binding().blend_space_layout(0);
  ASSERT_EQ(layout.triangles.size(), 2u);
  const struct {
    double x, y;
    std::vector<float> w;
  } cases[] = {
      {0.25, 0.25, {0.5f, 0.25f, 0.25f, 0.0f}},
      {0.75, 0.75, {0.0f, 0.25f, 0.25f, 0.5f}},
      {0.5, 0.5, {0.0f, 0.5f, 0.5f, 0.0f}},     // on the shared edge
      {2.0, 0.5, {0.0f, 0.5f, 0.0f, 0.5f}},     // outside, nearest the right edge
      {-1.0, -2.0, {1.0f, 0.0f, 0.0f, 0.0f}},   // outside, nearest the corner
      {0.2, 1.5, {0.0f, 0.0f, 0.8f, 0.2f}},     // above the top edge
  };
  for (const auto& c : cases) {
    instance.set_number(0, c.x);
    instance.set_number(1, c.y);
    instance.update(0.01);
    SCOPED_TRACE(std::to_string(c.x) + ", " + std::to_string(c.y));
    expect_weights(instance, c.w);
  }
}

TEST(BlendSpace, SyncedSamplesShareOnePhaseWithABlendedCycleLength) {
  // Walk (1 s) and Run (2 s) at half weight each: one cycle takes 1.5 s.
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat, 0.5);
  BlendSpaceDesc& s = g.blend_space("move", {"speed"});
  add_sample(s, clip_motion("Walk"), {0.0});
  add_sample(s, clip_motion("Run"), {1.0});
  g.root(blend_space_motion("move"));
  extract(g, "Walk");
  extract(g, "Run");
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.75);
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.5, 1e-9);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 1.0, 1e-9);
  // Root motion: walk moved 0.5 m, run 2 m, half each: 1.25 m.
  EXPECT_NEAR(instance.root_motion().translation.z, 1.25f, kTolerance);
  // Across a wrap: 0.75 + 1.2 = 1.95 s = 1.3 cycles: phase 0.3.
  instance.update(1.2);
  EXPECT_NEAR(instance.clip(0).player.normalized_time(), 0.3, 1e-9);
  EXPECT_NEAR(instance.clip(1).player.normalized_time(), 0.3, 1e-9);
  // 0.8 of a cycle: walk 0.8 m, run 3.2 m.
  EXPECT_NEAR(instance.root_motion().translation.z, 0.5f * 0.8f + 0.5f * 3.2f, 1e-4f);
  // Only walk: its own length.
  instance.set_number(0, 0.0);
  instance.update(0.1);
  EXPECT_NEAR(instance.clip(0).player.normalized_time(), 0.4, 1e-9);
  EXPECT_NEAR(instance.clip(1).player.normalized_time(), 0.4, 1e-9);
}

TEST(BlendSpace, MarkersAlignFollowersMarkerToMarker) {
  // Walk (1 s): L at 0.1, R at 0.6. Run (2 s): L at 0.5, R at 1.0. Half weight each: the L->R
  // interval lasts 0.5 s (0.5 and 0.5), R->L 1 s (0.5 and 1.5).
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat, 0.5);
  BlendSpaceDesc& s = g.blend_space("move", {"speed"});
  add_sample(s, clip_motion("Walk"), {0.0});
  add_sample(s, clip_motion("Run"), {1.0});
  g.root(blend_space_motion("move"));
  g.clip_settings("Walk").markers = {{"L", 0.1}, {"R", 0.6}};
  g.clip_settings("Run").markers = {{"R", 1.0}, {"L", 0.5}};
  Instance instance(bind_or_die(g.desc(), rig));
  // Start: walk at 0 s is 0.8 of the way from R (0.6) to L (1.1); run there: 1.0 + 0.8 * 1.5 = 2.2 -> 0.2.
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.0, 1e-9);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 0.2, 1e-9);
  instance.update(0.2);  // the rest of R->L (0.2 of 1 s): both on L
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.1, 1e-9);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 0.5, 1e-9);
  instance.update(0.25);  // half of L->R
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.35, 1e-9);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 0.75, 1e-9);
  instance.update(0.25 + 0.5);  // to R, then half of R->L
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.85, 1e-9);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 1.75, 1e-9);
}

TEST(BlendSpace, TransitionSyncStartsTheTargetAtTheSourcePhase) {
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("go", ParamType::kBool);
  MachineDesc& m = g.machine("m");
  add_state(m, "walk", clip_motion("Walk"));
  add_state(m, "run", clip_motion("Run"));
  add_transition(m, "walk", "run", "go", 0.2).sync = true;
  g.root(machine_motion("m"));
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.3);
  instance.set_bool(0, true);
  instance.update(0.1);  // walk at 0.4, then the switch: run starts at 0.4 of its 2 s
  EXPECT_NEAR(instance.clip(1).player.time_s(), 0.8, 1e-9);
  // With markers on both: marker to marker.
  g.clip_settings("Walk").markers = {{"L", 0.1}, {"R", 0.6}};
  g.clip_settings("Run").markers = {{"L", 0.5}, {"R", 1.0}};
  Instance marked(bind_or_die(g.desc(), rig));
  marked.update(0.3);  // walk 0.3: 0.4 of L->R
  marked.set_bool(0, true);
  marked.update(0.05);  // walk 0.35: half of L->R, run at 0.75
  EXPECT_NEAR(marked.clip(1).player.time_s(), 0.75, 1e-9);
}

TEST(BlendSpace, SmoothingDampsTheInputs) {
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat);
  BlendSpaceDesc& s = g.blend_space("move", {"speed"});
  add_sample(s, clip_motion("Walk"), {0.0});
  add_sample(s, clip_motion("Run"), {1.0});
  s.smoothing_s = 0.5;
  g.root(blend_space_motion("move"));
  Instance instance(bind_or_die(g.desc(), rig));
  instance.set_number(0, 1.0);
  instance.update(0.5);  // 1 - exp(-1)
  EXPECT_NEAR(instance.blend_space(0).input[0], 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(weights(instance)[1], static_cast<float>(1.0 - std::exp(-1.0)), kTolerance);
}

TEST(BlendSpace, PositionsDerivedFromRootMotionVelocity) {
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat, 1.5);
  BlendSpaceDesc& s = g.blend_space("move", {"speed"});
  add_sample(s, clip_motion("Walk"), {0.0}).position[0].source = AxisValueDesc::Source::kSpeed;   // 1 m/s
  add_sample(s, clip_motion("Run"), {0.0}).position[0].source = AxisValueDesc::Source::kSpeed;    // 2 m/s
  add_sample(s, clip_motion("Sprint"), {0.0}).position[0].source = AxisValueDesc::Source::kSpeed; // 6 m/s
  g.root(blend_space_motion("move"));
  for (const char* clip : {"Walk", "Run", "Sprint"}) g.clip_settings(clip).root_motion = RootMotionMode::kInPlace;
  Instance instance(bind_or_die(g.desc(), rig));
  const auto& layout = instance.binding().blend_space_layout(0);
  EXPECT_NEAR(layout.positions[0][0], 1.0, 1e-6);
  EXPECT_NEAR(layout.positions[1][0], 2.0, 1e-6);
  EXPECT_NEAR(layout.positions[2][0], 6.0, 1e-6);
  expect_weights(instance, {0.5f, 0.5f, 0.0f});
}

TEST(BlendSpace, LoadErrorsNameTheField) {
  const auto error_of = [](const std::string& text) {
    Result<Definition> def = load_definition_from_string(text, "bs.json");
    return def.ok() ? std::string("OK") : def.error().message;
  };
  const std::string head = R"({"format":"sinew-graph","version":2,"parameters":[{"name":"x","type":"float"},{"name":"y","type":"float"}],)";
  EXPECT_EQ(error_of(head + R"("blend_spaces":[{"name":"s","parameters":["x","y"],"samples":[{"clip":"a","position":[0,0]},{"clip":"b","position":[1,0]}]}],"root":{"blend_space":"s"}})"),
            "bs.json: /blend_spaces/0/samples: a 2D blend space needs at least 3 samples");
  EXPECT_EQ(error_of(head + R"("blend_spaces":[{"name":"s","parameters":["x"],"samples":[{"clip":"a","position":0},{"clip":"b","position":[1,2]}]}],"root":{"blend_space":"s"}})"),
            "bs.json: /blend_spaces/0/samples/1/position: expected 1 value(s), one per parameter");
  EXPECT_EQ(error_of(head + R"("blend_spaces":[{"name":"s","parameters":["z"],"samples":[{"clip":"a","position":0},{"clip":"b","position":1}]}],"root":{"blend_space":"s"}})"),
            "bs.json: /blend_spaces/0/parameters/0: unknown parameter 'z'");
  EXPECT_EQ(error_of(head + R"("blend_spaces":[{"name":"s","parameters":["x"],"samples":[{"clip":"a","position":"fast"},{"clip":"b","position":1}]}],"root":{"blend_space":"s"}})"),
            "bs.json: /blend_spaces/0/samples/0/position: unknown value 'fast' (expected a number, 'speed', 'velocity_x', 'velocity_z' or 'turn_rate')");
  EXPECT_EQ(error_of(head + R"("blend_spaces":[{"name":"s","parameters":["x"],"samples":[{"clip":"a","position":0,"mode":"once"},{"clip":"b","position":1}]}],"root":{"blend_space":"s"}})"),
            "bs.json: /blend_spaces/0/samples/0/mode: samples of a synced blend space loop (set \"sync\": false to play them otherwise)");
  EXPECT_EQ(error_of(R"({"format":"sinew-graph","version":1,"blend_spaces":[],"root":{"clip":"a"}})"),
            "bs.json: /blend_spaces: 'blend_spaces' needs \"version\": 2");
  EXPECT_EQ(error_of(R"({"format":"sinew-graph","version":2,"clips":[{"clip":"a","root_motion":"fly"}],"root":{"clip":"a"}})"),
            "bs.json: /clips/0/root_motion: unknown value 'fly' (expected 'none', 'in_place', 'extract')");
  EXPECT_EQ(error_of(R"({"format":"sinew-graph","version":2,"clips":[{"clip":"a","markers":[{"name":"L","time":-1}]}],"root":{"clip":"a"}})"),
            "bs.json: /clips/0/markers/0/time: marker time must be a number >= 0 (seconds)");
}

TEST(BlendSpace, BindErrorsForCollinearDuplicateAndMismatchedMarkers) {
  const Rig rig = make_locomotion_rig();
  const auto bind_error = [&](const GraphBuilder& g) {
    Result<Definition> def = compile(g.desc(), "bs.json");
    if (!def.ok()) return def.error().message;
    Result<Binding> b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), rig.skeleton, rig.clips);
    return b.ok() ? std::string("OK") : b.error().message;
  };
  GraphBuilder line;
  line.parameter("x", ParamType::kFloat).parameter("y", ParamType::kFloat);
  BlendSpaceDesc& l = line.blend_space("s", {"x", "y"});
  add_sample(l, clip_motion("Walk"), {0.0, 0.0});
  add_sample(l, clip_motion("Run"), {1.0, 1.0});
  add_sample(l, clip_motion("Sprint"), {2.0, 2.0});
  line.root(blend_space_motion("s"));
  EXPECT_EQ(bind_error(line), "bs.json: /blend_spaces/0/samples: the samples of a 2D blend space must not all lie on one line");
  GraphBuilder dup = square();
  const_cast<BlendSpaceDesc&>(dup.desc().blend_spaces[0]).samples[3].position[0].value = 0.0;
  const_cast<BlendSpaceDesc&>(dup.desc().blend_spaces[0]).samples[3].position[1].value = 1.0;
  EXPECT_EQ(bind_error(dup), "bs.json: /blend_spaces/0/samples/3/position: samples 2 and 3 are at the same position");
  GraphBuilder marked;
  marked.parameter("x", ParamType::kFloat);
  BlendSpaceDesc& m = marked.blend_space("s", {"x"});
  add_sample(m, clip_motion("Walk"), {0.0});
  add_sample(m, clip_motion("Run"), {1.0});
  marked.root(blend_space_motion("s"));
  marked.clip_settings("Walk").markers = {{"L", 0.1}, {"R", 0.6}};
  marked.clip_settings("Run").markers = {{"L", 0.5}};
  EXPECT_EQ(bind_error(marked), "bs.json: /blend_spaces/0/samples/1: markers of clip 'Run' do not match sample 0's (sample 0 has 'L', 'R')");
}

}  // namespace
}  // namespace sinew::graph::test
