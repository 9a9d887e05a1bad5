// Contacts (docs/graph-format.md, "Contacts"): the derivation rule on hand-built clips whose
// ranges are computed here from the documented grid, authored ranges overriding it, the curve of a
// blend as the clip-weighted mean, and the errors for bad contact settings.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/contacts.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace {

using namespace sinew;
using namespace sinew::graph;

Skeleton one_joint() { return std::move(Skeleton::create({kNoJoint}, {"toe"}, {Transform{}})).value(); }

// The joint at `values[i]` at `times[i]`, linear between.
Clip path_clip(const std::string& name, std::vector<float> times, std::vector<glm::vec3> values) {
  ClipBuilder builder(name);
  builder.add_translation(0, Interpolation::kLinear, times, values);
  return std::move(std::move(builder).build(1)).value();
}

std::vector<std::array<double, 2>> derive(const Clip& clip, const ContactRuleDesc& rule, double meters_per_unit = 1.0) {
  const Skeleton s = one_joint();
  return derive_contact_ranges(clip, s.rest_local(), s.parents(), 0, rule, meters_per_unit);
}

// Still for 0.5 s, then 1 m in 0.5 s (2 m/s). Grid: N = 60, h = 1/60; samples 0..30 are at the
// origin, so the forward speed is 0 for k = 0..29 and 2 m/s from k = 30: planted k = 0..29, the
// range [0, 29.5 h] (a run's range reaches half a step past its last sample).
TEST(Contacts, DerivedFromTheSpeedOnTheDocumentedGrid) {
  const Clip clip = path_clip("step", {0.0f, 0.5f, 1.0f}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 1}});
  const auto ranges = derive(clip, ContactRuleDesc{});
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_DOUBLE_EQ(ranges[0][0], 0.0);
  EXPECT_NEAR(ranges[0][1], 29.5 / 60.0, 1e-9);
  // In centimetres the same motion is 0.02 m/s: planted throughout, one range [0, d].
  const auto cm = derive(clip, ContactRuleDesc{}, 0.01);
  ASSERT_EQ(cm.size(), 1u);
  EXPECT_NEAR(cm[0][1], 1.0, 1e-9);
}

// Lifted 10 cm from 0.2 to 0.4 s (slowly: 0.5 m/s up and down is above 0.15 but the threshold is
// raised to 1 m/s here), so only the height band splits the clip: samples with y > 0.05 m are out.
TEST(Contacts, TheHeightBandAndTheMinimumRun) {
  const Clip clip = path_clip("lift", {0.0f, 0.2f, 0.3f, 0.4f, 1.0f}, {{0, 0, 0}, {0, 0, 0}, {0, 0.1f, 0}, {0, 0, 0}, {0, 0, 0}});
  ContactRuleDesc rule;
  rule.speed_threshold_m_s = 2.0;
  rule.height_band_m = 0.055;
  rule.min_run_s = 0.0;
  // y(t) = (t - 0.2) for t in [0.2, 0.3], (0.4 - t) after: y <= 0.055 for t <= 0.255 and t >= 0.345,
  // i.e. samples k <= 15 and k >= 21 (t_k = k / 60).
  const auto ranges = derive(clip, rule);
  ASSERT_EQ(ranges.size(), 2u) << (ranges.empty() ? 0.0 : ranges[0][1] * 60.0);
  EXPECT_NEAR(ranges[0][1], 15.5 / 60.0, 1e-9);
  EXPECT_NEAR(ranges[1][0], 20.5 / 60.0, 1e-9);
  EXPECT_NEAR(ranges[1][1], 1.0, 1e-9);
  // A middle run shorter than min_run is dropped; runs touching the clip's ends are kept.
  const Clip blip = path_clip("blip", {0.0f, 0.2f, 0.25f, 0.3f, 0.35f, 1.0f},
                              {{0, 0.2f, 0}, {0, 0.2f, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0.2f, 0}, {0, 0.2f, 0}});
  rule.min_run_s = 0.2;
  rule.height_band_m = 0.01;
  EXPECT_TRUE(derive(blip, rule).empty());
  rule.min_run_s = 0.05;
  const auto kept = derive(blip, rule);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NEAR(kept[0][0], 14.5 / 60.0, 1e-9);  // samples 15..18 (t = 0.25..0.3; y <= 0.01 from t = 0.2475)
}

TEST(Contacts, ReadingACurveIncludesTheEnds) {
  const std::vector<std::array<float, 2>> ranges{{0.1f, 0.2f}, {0.5f, 0.5f}};
  EXPECT_EQ(contact_at(ranges, 0.0), 0.0f);
  EXPECT_EQ(contact_at(ranges, static_cast<double>(0.1f)), 1.0f);
  EXPECT_EQ(contact_at(ranges, 0.15), 1.0f);
  EXPECT_EQ(contact_at(ranges, static_cast<double>(0.2f)), 1.0f);
  EXPECT_EQ(contact_at(ranges, 0.3), 0.0f);
  EXPECT_EQ(contact_at(ranges, static_cast<double>(0.5f)), 1.0f);
  EXPECT_EQ(contact_at(ranges, 0.9), 0.0f);
}

struct ContactRig {
  Skeleton skeleton = one_joint();
  std::vector<Clip> clips;
};

Result<Binding> bind_text(const std::string& text, const ContactRig& run) {
  Result<Definition> def = load_definition_from_string(text, "contacts.json");
  if (!def.ok()) return def.error();
  return Binding::bind(std::make_shared<const Definition>(std::move(def).value()), run.skeleton, run.clips);
}

std::string blend_graph(const std::string& contacts_a, const std::string& extra = "") {
  return R"({"format": "sinew-graph", "version": 2,
    "contacts": {"feet": [{"name": "left", "joint": "toe"}]},
    "clips": [{"clip": "A", "contacts": {"left": )" + contacts_a + R"(}}, {"clip": "B", "contacts": {"left": []}})" + extra + R"(],
    "parameters": [{"name": "w", "type": "float", "default": 0.3}],
    "blends": [{"name": "b", "parameter": "w", "range": [0, 1], "from": {"clip": "A"}, "to": {"clip": "B"}}],
    "root": {"blend": "b"}})";
}

// The output's curve is sum w_i c_i / sum w_i: A on over [0, 0.5] with weight 0.7, B off.
TEST(Contacts, ABlendsCurveIsTheClipWeightedMean) {
  ContactRig run;
  run.clips.push_back(path_clip("A", {0.0f, 1.0f}, {{0, 0, 0}, {0, 0, 1}}));
  run.clips.push_back(path_clip("B", {0.0f, 1.0f}, {{0, 0, 0}, {0, 0, 0}}));
  Result<Binding> bound = bind_text(blend_graph("[[0, 0.5]]"), run);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  auto binding = std::make_shared<const Binding>(std::move(bound).value());
  ASSERT_EQ(binding->definition().curve_names().size(), 1u);
  EXPECT_EQ(binding->definition().curve_names()[0], "left");
  // B's authored empty list overrides its derived curve (B never moves: derived, it is on throughout).
  EXPECT_TRUE(binding->contact_ranges(1, 0).empty());
  Instance instance(binding);
  std::vector<Transform> pose(1);
  instance.update(0.25);
  instance.evaluate(pose);
  ASSERT_EQ(instance.curves().size(), 1u);
  EXPECT_NEAR(instance.curves()[0], 0.7f, 1e-6f);
  instance.update(0.5);  // A at 0.75: off
  instance.evaluate(pose);
  EXPECT_EQ(instance.curves()[0], 0.0f);
  float now = -1.0f;
  instance.curves_now(std::span<float>(&now, 1));
  EXPECT_EQ(now, 0.0f);
}

void expect_error(const std::string& text, const std::string& message) {
  ContactRig run;
  run.clips.push_back(path_clip("A", {0.0f, 1.0f}, {{0, 0, 0}, {0, 0, 1}}));
  run.clips.push_back(path_clip("B", {0.0f, 1.0f}, {{0, 0, 0}, {0, 0, 0}}));
  Result<Binding> bound = bind_text(text, run);
  ASSERT_FALSE(bound.ok());
  EXPECT_EQ(bound.error().message, message);
}

TEST(Contacts, BadSettingsNameTheirPointer) {
  expect_error(blend_graph("[[0.5, 0.2]]"), "contacts.json: /clips/0/contacts/left/0: a range is [start, end] with 0 <= start <= end (clip seconds)");
  expect_error(blend_graph("[[0.1, 0.3], [0.2, 0.4]]"), "contacts.json: /clips/0/contacts/left/1: ranges must be in increasing order and must not overlap");
  expect_error(blend_graph("[[0.1, 1.5]]"), "contacts.json: /clips/0/contacts/left/0: the range ends at 1.500000 s, past the end of clip 'A' (1.000000 s)");
  expect_error(blend_graph("[0.1]"), "contacts.json: /clips/0/contacts/left/0: expected a range [start, end] in clip seconds");
  std::string right = blend_graph("[]");
  const std::string b_left = R"({"clip": "B", "contacts": {"left")";
  right.replace(right.find(b_left), b_left.size(), R"({"clip": "B", "contacts": {"right")");
  expect_error(right, "contacts.json: /clips/1/contacts/right: unknown contact foot 'right' (declare it in /contacts/feet)");
  const std::string base = blend_graph("[]");
  auto with_rule = [&](const std::string& rule) {
    std::string text = base;
    text.replace(text.find(R"("feet": [)"), 0, rule + ", ");
    return text;
  };
  expect_error(with_rule(R"("speed_threshold": 0)"), "contacts.json: /contacts/speed_threshold: speed_threshold must be a number > 0 (m/s)");
  expect_error(with_rule(R"("height_band": -1)"), "contacts.json: /contacts/height_band: height_band must be a number >= 0 (m)");
  expect_error(with_rule(R"("min_run": -1)"), "contacts.json: /contacts/min_run: min_run must be a number >= 0 (s)");
  expect_error(with_rule(R"("speed_per_travel_speed": 11)"), "contacts.json: /contacts/speed_per_travel_speed: speed_per_travel_speed must be in [0, 10]");
  std::string bad_joint = base;
  bad_joint.replace(bad_joint.find(R"("joint": "toe")"), 14, R"("joint": "heel")");
  expect_error(bad_joint, "contacts.json: /contacts/feet/0/joint: unknown joint 'heel'");
  std::string v1 = base;
  v1.replace(v1.find(R"("version": 2)"), 12, R"("version": 1)");
  ContactRig run;
  EXPECT_FALSE(bind_text(v1, run).ok());
}

}  // namespace
