// Events (notifies) on clips: the crossing rule of docs/graph-format.md, "Events", against lists
// worked out by hand on the ramp rig (A: 1 s, B: 2 s, C: 0.5 s).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sinew/graph/load.hpp"
#include "test_rig.hpp"

namespace sinew::graph::test {
namespace {

constexpr double kTimeTolerance_s = 1e-9;

struct Fired {
  std::string name;
  double clip_time_s;
  double offset_s;
  float weight;
  std::string clip;
};

std::vector<Fired> fired(const Instance& instance) {
  std::vector<Fired> out;
  const Definition& def = instance.definition();
  for (const FiredEvent& e : instance.events()) {
    out.push_back({def.event_names()[e.event], e.clip_time_s, e.offset_s, e.weight, def.clips()[e.clip_node].clip});
  }
  return out;
}

// The names of the last update's events, in firing order.
std::vector<std::string> names(const Instance& instance) {
  std::vector<std::string> out;
  for (const Fired& f : fired(instance)) out.push_back(f.name);
  return out;
}

EventDesc event(std::string name, double time_s, std::optional<double> min_weight = std::nullopt) {
  return {std::move(name), time_s, min_weight};
}

// The root plays clip A as given, with `events` on A.
std::shared_ptr<const Binding> clip_graph(const Rig& rig, MotionDesc clip, std::vector<EventDesc> events) {
  GraphBuilder g;
  g.root(std::move(clip));
  g.clip_settings("A").events = std::move(events);
  return bind_or_die(g.desc(), rig);
}

void expect_offsets(const Instance& instance, const std::vector<double>& offsets_s) {
  const auto list = fired(instance);
  ASSERT_EQ(list.size(), offsets_s.size());
  for (std::size_t i = 0; i < list.size(); ++i) EXPECT_NEAR(list[i].offset_s, offsets_s[i], kTimeTolerance_s) << i;
}

TEST(Events, ForwardPlayFiresEachCrossingOnceHalfOpenAtTheStart) {
  const Rig rig = make_rig();
  Instance instance(clip_graph(rig, clip_motion("A"), {event("b", 0.75), event("a", 0.25)}));
  ASSERT_EQ(instance.definition().event_names().size(), 2u);
  EXPECT_EQ(instance.definition().event_names()[0], "b");  // first appearance order
  instance.update(0.0);  // entry at 0: nothing authored at 0
  EXPECT_TRUE(instance.events().empty());
  instance.update(0.25);  // (0, 0.25]: the end is included
  EXPECT_EQ(names(instance), std::vector<std::string>{"a"});
  expect_offsets(instance, {0.25});
  EXPECT_DOUBLE_EQ(fired(instance)[0].clip_time_s, 0.25);
  EXPECT_EQ(fired(instance)[0].clip, "A");
  instance.update(0.5);  // (0.25, 0.75]: 0.25 is not crossed again
  EXPECT_EQ(names(instance), std::vector<std::string>{"b"});
  expect_offsets(instance, {0.5});
  instance.update(0.1);  // (0.75, 0.85]
  EXPECT_TRUE(instance.events().empty());
}

TEST(Events, SeveralWrapsInOneUpdateFireOncePerWrapInOrder) {
  // A (1 s) at speed 1.5, event at 0.25, one update of 1.7 s: the playhead moves 2.55 s of clip
  // time, from 0 to 2.55 on the unfolded line, crossing 0.25, 1.25 and 2.25: three times, at
  // graph offsets 0.25 / 1.5, 1.25 / 1.5 and 2.25 / 1.5.
  const Rig rig = make_rig();
  Instance instance(clip_graph(rig, clip_motion("A", PlayMode::kLoop, 1.5), {event("step", 0.25)}));
  instance.update(1.7);
  EXPECT_EQ(names(instance), (std::vector<std::string>{"step", "step", "step"}));
  expect_offsets(instance, {0.25 / 1.5, 1.25 / 1.5, 2.25 / 1.5});
  for (const Fired& f : fired(instance)) EXPECT_DOUBLE_EQ(f.clip_time_s, 0.25);
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.55, 1e-12);
  EXPECT_EQ(instance.clip(0).events.looped, 2u);
}

TEST(Events, AnEventAtTheStartFiresOnEntryAndAtEveryWrap) {
  const Rig rig = make_rig();
  Instance instance(clip_graph(rig, clip_motion("A"), {event("down", 0.0)}));
  instance.update(0.0);  // the first update after entry includes the start position
  EXPECT_EQ(names(instance), std::vector<std::string>{"down"});
  expect_offsets(instance, {0.0});
  instance.update(0.5);
  EXPECT_TRUE(instance.events().empty());
  instance.update(0.5);  // (0.5, 1.0]: the wrap reaches clip time 0 (= 1.0 on the unfolded line)
  EXPECT_EQ(names(instance), std::vector<std::string>{"down"});
  expect_offsets(instance, {0.5});
  instance.update(0.0);  // standing on it: not a crossing
  EXPECT_TRUE(instance.events().empty());
  // Entering at start_time = the event's time fires it in the first update, however long.
  Instance mid(clip_graph(rig, clip_motion("A", PlayMode::kLoop, 1.0, 0.25), {event("e", 0.25)}));
  mid.update(0.1);
  EXPECT_EQ(names(mid), std::vector<std::string>{"e"});
  expect_offsets(mid, {0.0});
  mid.update(0.1);
  EXPECT_TRUE(mid.events().empty());
}

TEST(Events, ReversePlayIsHalfOpenTheOtherWay) {
  // Speed -1 from 0.5: [0, 0.5) then [-0.5, 0) on the unfolded line (images 0.75 - 1 = -0.25 and
  // 0.5 - 1 = -0.5), each reverse list in decreasing clip time.
  const Rig rig = make_rig();
  Instance instance(
      clip_graph(rig, clip_motion("A", PlayMode::kLoop, -1.0, 0.5), {event("q", 0.25), event("m", 0.5), event("t", 0.75)}));
  instance.update(0.0);  // entry at 0.5: "m" is exactly there
  EXPECT_EQ(names(instance), std::vector<std::string>{"m"});
  instance.update(0.5);  // [0, 0.5)
  EXPECT_EQ(names(instance), std::vector<std::string>{"q"});
  expect_offsets(instance, {0.25});
  instance.update(0.5);  // [-0.5, 0): 0.75 at offset 0.25, then 0.5 at offset 0.5
  EXPECT_EQ(names(instance), (std::vector<std::string>{"t", "m"}));
  expect_offsets(instance, {0.25, 0.5});
}

TEST(Events, PingPongFiresOnTheWayThereAndBackWithOneFiringPerBounce) {
  // A (1 s) ping-pong: forward 0 -> 1, back 1 -> 0 (unfolded 1 -> 2). Events at 0 (a bounce),
  // 0.75 and 1.0 (the other bounce). One update of 2 s from the entry: 0.75, 1.0 (once), 0.75 on
  // the way back (unfolded 1.25), 0 again at the bounce (unfolded 2.0).
  const Rig rig = make_rig();
  Instance instance(
      clip_graph(rig, clip_motion("A", PlayMode::kPingPong), {event("z", 0.0), event("x", 0.75), event("end", 1.0)}));
  instance.update(0.0);
  EXPECT_EQ(names(instance), std::vector<std::string>{"z"});
  instance.update(2.0);
  EXPECT_EQ(names(instance), (std::vector<std::string>{"x", "end", "x", "z"}));
  expect_offsets(instance, {0.75, 1.0, 1.25, 2.0});
  instance.update(1.125);  // back at 0 going forward: (0, 1.125] crosses 0.75 (x) and 1.0 (end)
  EXPECT_EQ(names(instance), (std::vector<std::string>{"x", "end"}));
  expect_offsets(instance, {0.75, 1.0});
  instance.update(0.25);  // on the way back, unfolded (1.125, 1.375]: 1.25 = x
  EXPECT_EQ(names(instance), std::vector<std::string>{"x"});
  expect_offsets(instance, {0.125});
}

TEST(Events, OnceClipsFireTheEndOnceAndNothingAfter) {
  const Rig rig = make_rig();
  Instance instance(clip_graph(rig, clip_motion("A", PlayMode::kOnce), {event("mid", 0.5), event("end", 1.0)}));
  instance.update(0.6);
  EXPECT_EQ(names(instance), std::vector<std::string>{"mid"});
  instance.update(0.6);  // clamps at 1.0: the end is reached, 0.4 s into the update
  EXPECT_EQ(names(instance), std::vector<std::string>{"end"});
  expect_offsets(instance, {0.4});
  instance.update(1.0);
  EXPECT_TRUE(instance.events().empty());
  instance.reset();  // entered again: plays again
  instance.update(2.0);
  EXPECT_EQ(names(instance), (std::vector<std::string>{"mid", "end"}));
  // Entered at its end: the end event fires in the first update, once.
  Instance at_end(clip_graph(rig, clip_motion("A", PlayMode::kOnce, 1.0, 1.0), {event("end", 1.0)}));
  at_end.update(0.1);
  EXPECT_EQ(names(at_end), std::vector<std::string>{"end"});
  at_end.update(0.1);
  EXPECT_TRUE(at_end.events().empty());
  // Backwards once from the end: 0 is reached and fires.
  Instance back(clip_graph(rig, clip_motion("A", PlayMode::kOnce, -2.0, 1.0), {event("start", 0.0), event("mid", 0.5)}));
  back.update(1.0);
  EXPECT_EQ(names(back), (std::vector<std::string>{"mid", "start"}));
  expect_offsets(back, {0.25, 0.5});
}

// a (clip A) fades to b (clip B) over 1 s when `go` fires.
std::shared_ptr<const Binding> fade_graph(const Rig& rig, FadeSource source, double default_min_weight = 0.5) {
  GraphBuilder g;
  g.parameter("go", ParamType::kTrigger);
  MachineDesc& m = g.machine("m");
  add_state(m, "a", clip_motion("A"));
  add_state(m, "b", clip_motion("B"));
  add_transition(m, "a", "b", "go", 1.0).source = source;
  g.root(machine_motion("m"));
  GraphDesc desc = std::move(g).take();
  desc.event_min_weight = default_min_weight;
  desc.clip_settings.push_back({});
  desc.clip_settings.back().clip = "A";
  desc.clip_settings.back().events = {event("a_early", 0.1), event("a_always", 0.5, 0.0)};
  desc.clip_settings.push_back({});
  desc.clip_settings.back().clip = "B";
  desc.clip_settings.back().events = {event("b_early", 0.1), event("b_late", 0.6)};
  return bind_or_die(desc, rig);
}

TEST(Events, InsideAFadeOnlyClipsAtOrAboveTheThresholdFire) {
  // The fade starts in update(0) (b entered, weight 0). update(0.2): b has weight 0.2 (b_early at
  // 0.1 stays silent), the playing source a 0.8 (a_early fires). update(0.4): b 0.6 (b_late at
  // 0.6 fires), a 0.4 (a_always has min_weight 0 and fires; listed after b: current state first).
  const Rig rig = make_rig();
  Instance instance(fade_graph(rig, FadeSource::kPlay));
  instance.fire(0);
  instance.update(0.0);
  EXPECT_TRUE(instance.events().empty());
  instance.update(0.2);
  ASSERT_EQ(names(instance), std::vector<std::string>{"a_early"});
  EXPECT_FLOAT_EQ(fired(instance)[0].weight, 0.8f);
  instance.update(0.4);
  ASSERT_EQ(names(instance), (std::vector<std::string>{"b_late", "a_always"}));
  EXPECT_FLOAT_EQ(fired(instance)[0].weight, 0.6f);
  EXPECT_FLOAT_EQ(fired(instance)[1].weight, 0.4f);
  EXPECT_EQ(fired(instance)[0].clip, "B");
}

TEST(Events, AFrozenFadeSourceFiresNothing) {
  const Rig rig = make_rig();
  Instance instance(fade_graph(rig, FadeSource::kFreeze));
  instance.fire(0);
  instance.update(0.0);
  instance.update(0.2);  // b at 0.2 weight: below the threshold; a is a snapshot
  EXPECT_TRUE(instance.events().empty());
  instance.update(0.4);
  EXPECT_EQ(names(instance), std::vector<std::string>{"b_late"});
}

TEST(Events, DuringAnInertializedTransitionOnlyTheTargetFires) {
  // a -> b inertialized over 1 s: b has the whole weight from the switch, a is not updated (even
  // its min_weight 0 event stays silent).
  const Rig rig = make_rig();
  GraphBuilder g;
  g.parameter("go", ParamType::kTrigger);
  MachineDesc& m = g.machine("m");
  add_state(m, "a", clip_motion("A"));
  add_state(m, "b", clip_motion("B"));
  add_transition(m, "a", "b", "go", 1.0).blend = TransitionBlend::kInertialize;
  g.root(machine_motion("m"));
  g.clip_settings("A").events = {event("a_always", 0.1, 0.0)};
  g.clip_settings("B").events = {event("b_early", 0.1)};
  Instance instance(bind_or_die(g.desc(), rig));
  instance.fire(0);
  instance.update(0.0);
  instance.update(0.2);
  ASSERT_EQ(names(instance), std::vector<std::string>{"b_early"});
  EXPECT_FLOAT_EQ(fired(instance)[0].weight, 1.0f);
}

TEST(Events, TheGraphDefaultThresholdApplies) {
  const Rig rig = make_rig();
  Instance instance(fade_graph(rig, FadeSource::kPlay, 0.0));  // every playing clip with weight > 0
  instance.fire(0);
  instance.update(0.0);
  instance.update(0.2);
  EXPECT_EQ(names(instance), (std::vector<std::string>{"b_early", "a_early"}));
  EXPECT_FLOAT_EQ(fired(instance)[0].weight, 0.2f);
}

TEST(Events, SyncedBlendSpaceSamplesFireAlongThePhase) {
  // Samples A (1 s, at 0) and B (2 s, at 1), no markers: one phase interval per cycle, the cycle
  // lasting sum(weight x duration). x = 0.5: weights 0.5 / 0.5, a 1.5 s cycle; update(0.8) moves
  // the phase 0 -> 0.8 / 1.5 = 0.5333: A 0 -> 0.5333 (crosses 0.5), B 0 -> 1.0667 (crosses 1.0),
  // both at weight 0.5 and graph offset 0.75. x = 0.25: weights 0.75 / 0.25, a 1.25 s cycle;
  // update(0.5) moves the phase by 0.4: A 0.5333 -> 0.9333 crosses 0.9 (weight 0.75, fires), B
  // 1.0667 -> 1.8667 crosses 1.5 (weight 0.25, silent).
  const Rig rig = make_rig();
  GraphBuilder g;
  g.parameter("x", ParamType::kFloat, 0.5);
  BlendSpaceDesc& line = g.blend_space("line", {"x"});
  add_sample(line, clip_motion("A"), {0.0});
  add_sample(line, clip_motion("B"), {1.0});
  g.root(blend_space_motion("line"));
  g.clip_settings("A").events = {event("a_half", 0.5), event("a_late", 0.9)};
  g.clip_settings("B").events = {event("b_half", 1.0), event("b_late", 1.5)};
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.0);
  EXPECT_TRUE(instance.events().empty());
  instance.update(0.8);
  ASSERT_EQ(names(instance), (std::vector<std::string>{"a_half", "b_half"}));
  expect_offsets(instance, {0.75, 0.75});
  EXPECT_FLOAT_EQ(fired(instance)[0].weight, 0.5f);
  instance.set_number(0, 0.25);
  instance.update(0.5);
  ASSERT_EQ(names(instance), std::vector<std::string>{"a_late"});
  EXPECT_FLOAT_EQ(fired(instance)[0].weight, 0.75f);
  EXPECT_NEAR(fired(instance)[0].offset_s, (0.9 - 0.8 / 1.5) / 0.4 * 0.5, 1e-9);
}

TEST(Events, SyncGroupMembersFireOnTheirMoveAfterTheTree) {
  // A (1 s) and B (2 s) blended 50 / 50, both in group "g": T = 0.5 x 1 + 0.5 x 2 = 1.5 s, so
  // update(0.8) moves the phase 0 -> 0.5333: A 0 -> 0.5333 crosses 0.5, B 0 -> 1.0667 crosses
  // 1.0, both at weight 0.5, offset 0.75, in recorded order (the blend's from, then its to).
  const Rig rig = make_rig();
  GraphBuilder g;
  g.parameter("w", ParamType::kFloat, 0.5);
  MotionDesc a = clip_motion("A"), b = clip_motion("B");
  a.sync_group = b.sync_group = "g";
  g.blend("ab", "w", 0.0, 1.0, a, b);
  g.root(blend_motion("ab"));
  g.clip_settings("A").events = {event("a_half", 0.5), event("a_late", 0.9)};
  g.clip_settings("B").events = {event("b_half", 1.0)};
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.0);
  EXPECT_TRUE(instance.events().empty());
  instance.update(0.8);
  ASSERT_EQ(names(instance), (std::vector<std::string>{"a_half", "b_half"}));
  expect_offsets(instance, {0.75, 0.75});
  EXPECT_FLOAT_EQ(fired(instance)[0].weight, 0.5f);
}

TEST(Events, ASyncedTransitionJumpsWithoutFiring) {
  // a (A) -> b (B) with "sync": b starts at a's phase. a at 0.75 s (phase 0.75) -> b enters at
  // 1.5 s: B's event at 1.0, jumped over, does not fire; its event at 1.5, where b starts, does
  // in b's first update (entry includes the start position).
  const Rig rig = make_rig();
  GraphBuilder g;
  g.parameter("go", ParamType::kTrigger);
  MachineDesc& m = g.machine("m");
  add_state(m, "a", clip_motion("A"));
  add_state(m, "b", clip_motion("B"));
  add_transition(m, "a", "b", "go", 0.0).sync = true;
  g.root(machine_motion("m"));
  g.clip_settings("B").events = {event("jumped", 1.0), event("landed", 1.5)};
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.75);
  instance.fire(0);
  instance.update(0.0);  // cut to b at 1.5 s
  EXPECT_TRUE(instance.events().empty());
  EXPECT_DOUBLE_EQ(instance.clip(1).player.time_s(), 1.5);
  instance.update(0.25);
  EXPECT_EQ(names(instance), std::vector<std::string>{"landed"});
}

TEST(Events, PastTheCapacityEventsAreCountedNotStored) {
  // One event bound: capacity max(16, 4 x 1) = 16. 100 s at speed 1 crosses 0.25 a hundred times.
  const Rig rig = make_rig();
  Instance instance(clip_graph(rig, clip_motion("A"), {event("e", 0.25)}));
  EXPECT_EQ(instance.event_capacity(), 16u);
  instance.update(100.0);
  ASSERT_EQ(instance.events().size(), 16u);
  EXPECT_EQ(instance.dropped_events(), 84u);
  EXPECT_NEAR(instance.events()[15].offset_s, 15.25, 1e-9);  // the first 16 are kept
  instance.update(0.5);
  EXPECT_EQ(instance.events().size(), 1u);
  EXPECT_EQ(instance.dropped_events(), 0u);
  // A huge step counts without looping over every wrap; dt is clamped to 86400 s (limits.hpp).
  instance.update(1.0e12);
  EXPECT_EQ(instance.events().size(), 16u);
  EXPECT_NEAR(static_cast<double>(instance.dropped_events()), 86400.0 - 16.0, 2.0);
  // No events bound: no buffer.
  GraphBuilder plain;
  plain.root(clip_motion("A"));
  EXPECT_EQ(Instance(bind_or_die(plain.desc(), rig)).event_capacity(), 0u);
}

TEST(Events, TheFastestStepIsBoundedByConstruction) {
  // Issue 25: speed -2.5e47 hung the sweep. The bounds: |speed| <= 1000, dt <= 86400 s (larger
  // is clamped, NaN is 0), and each sweep visits at most capacity + 3 periods. At the limits, a
  // 1 s clip crosses 8.64e7 periods in one update: 16 kept, the rest counted, in milliseconds.
  const Rig rig = make_rig();
  for (PlayMode mode : {PlayMode::kLoop, PlayMode::kPingPong}) {
    for (double speed : {1000.0, -1000.0}) {
      Instance instance(clip_graph(rig, clip_motion("A", mode, speed), {event("e", 0.25)}));
      instance.update(1.0e300);
      ASSERT_EQ(instance.events().size(), 16u) << speed;
      const double crossings = 8.64e7;  // loop: 0.25 once per 1 s; ping-pong: twice per 2 s (0.25, 1.75)
      EXPECT_NEAR(static_cast<double>(instance.dropped_events()), crossings - 16.0, 4.0) << speed;
      EXPECT_GE(instance.clip(0).player.time_s(), 0.0);
      EXPECT_LE(instance.clip(0).player.time_s(), 1.0);
      instance.update(std::numeric_limits<double>::quiet_NaN());  // 0: nothing crossed
      EXPECT_EQ(instance.events().size(), 0u);
    }
  }
}

TEST(Events, CopyStateCarriesTheLastEvents) {
  const Rig rig = make_rig();
  const auto binding = clip_graph(rig, clip_motion("A"), {event("e", 0.25)});
  Instance a(binding), b(binding);
  a.update(0.5);
  b.copy_state_from(a);
  EXPECT_EQ(names(b), std::vector<std::string>{"e"});
  b.update(0.5);  // continues from 0.5: nothing until 1.25
  EXPECT_TRUE(b.events().empty());
}

std::string bind_error(const GraphDesc& desc, const Rig& rig) {
  Result<Definition> def = compile(desc, "g.json");
  if (!def) return def.error().message;
  Result<Binding> b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), rig.skeleton, rig.clips);
  return b ? "" : b.error().message;
}

TEST(Events, ErrorsNameTheJsonPointer) {
  const Rig rig = make_rig();
  const auto graph_with = [](std::string clip, std::vector<EventDesc> events, double default_weight = 0.5) {
    GraphBuilder g;
    g.root(clip_motion("A"));
    g.clip_settings(std::move(clip)).events = std::move(events);
    GraphDesc desc = std::move(g).take();
    desc.event_min_weight = default_weight;
    return desc;
  };
  EXPECT_EQ(bind_error(graph_with("A", {event("ok", 0.5), event("late", 1.5)}), rig),
            "g.json: /clips/0/events/1/time: event time 1.500000 s is past the end of clip 'A' (1.000000 s)");
  EXPECT_EQ(bind_error(graph_with("A", {event("end", 1.0 + 5e-7)}), rig), "");  // within 1e-6 s: the end
  EXPECT_EQ(bind_error(graph_with("Nope", {event("e", 0.1)}), rig), "g.json: /clips/0/clip: unknown clip 'Nope'");
  EXPECT_EQ(bind_error(graph_with("A", {event("e", -0.1)}), rig),
            "g.json: /clips/0/events/0/time: event time must be a number >= 0 (seconds)");
  EXPECT_EQ(bind_error(graph_with("A", {event("", 0.1)}), rig), "g.json: /clips/0/events/0/name: empty event name");
  EXPECT_EQ(bind_error(graph_with("A", {event("e", 0.1, -1.0)}), rig),
            "g.json: /clips/0/events/0/min_weight: a weight threshold must be a number >= 0");
  EXPECT_EQ(bind_error(graph_with("A", {}, std::nan("")), rig),
            "g.json: /event_min_weight: a weight threshold must be a number >= 0");
}

TEST(Events, LoadedFromJson) {
  const auto load = [](const std::string& text) -> std::string {
    Result<Definition> def = load_definition_from_string(text, "g.json");
    return def ? "" : def.error().message;
  };
  const std::string head = R"({"format": "sinew-graph", "version": 2, "root": {"clip": "A"}, )";
  EXPECT_EQ(load(head + R"("event_min_weight": 0.25, "clips": [{"clip": "A", "events": [{"name": "s", "time": 0.5, "min_weight": 0.1}]}]})"), "");
  EXPECT_EQ(load(head + R"("clips": [{"clip": "A", "events": [{"name": "s", "time": 0.5, "weight": 1}]}]})"),
            "g.json: /clips/0/events/0/weight: unknown key 'weight'");
  EXPECT_EQ(load(head + R"("clips": [{"clip": "A", "events": [{"time": 0.5}]}]})"),
            "g.json: /clips/0/events/0: missing key 'name'");
  EXPECT_EQ(load(R"({"format": "sinew-graph", "version": 1, "root": {"clip": "A"}, "event_min_weight": 0.5})"),
            "g.json: /event_min_weight: 'event_min_weight' needs \"version\": 2");
  Result<Definition> def = load_definition_from_string(
      head + R"("event_min_weight": 0.25, "clips": [{"clip": "A", "events": [{"name": "s", "time": 0.5}, {"name": "t", "time": 0.7, "min_weight": 0.9}]}]})",
      "g.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  EXPECT_EQ(def->event_min_weight(), 0.25);
  const Rig rig = make_rig();
  Result<Binding> b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), rig.skeleton, rig.clips);
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(b->events(0).size(), 2u);
  EXPECT_EQ(b->events(0)[0].min_weight, 0.25);
  EXPECT_EQ(b->events(0)[1].min_weight, 0.9);
}

}  // namespace
}  // namespace sinew::graph::test
