// Motion-matching features and schema (docs/motion-matching.md): every channel's raw value on two
// hand-made clips whose features are known in closed form, the normalisation numbers worked out by
// hand, the searchable-frame rule, tags and excluded ranges, and the schema and build errors (a
// missing joint, a channel without variance) naming the file and the JSON pointer.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sinew/import/motion_schema_file.hpp"
#include "sinew/offline/motion_database_build.hpp"

namespace sinew {
namespace {

constexpr float kTol = 2e-5f;
constexpr double kPi = 3.14159265358979323846;

// root(0) -> hips(1, 1 m above) -> foot(2, at (0.2, -0.9, 0.1) from the hips).
Skeleton test_skeleton() {
  std::vector<Transform> rest(3);
  rest[1].translation = {0.0f, 1.0f, 0.0f};
  rest[2].translation = {0.2f, -0.9f, 0.1f};
  return Skeleton::create({kNoJoint, 0, 1}, {"root", "hips", "foot"}, rest).value();
}

glm::quat yaw(double radians) { return glm::angleAxis(static_cast<float>(radians), glm::vec3(0, 1, 0)); }

// 21 keys at 10 Hz (0..2 s). "straight": the root faces +X (yaw 90 degrees) and moves along +X at
// 2 m/s. "turn": the root stays at the origin and turns 9 degrees per key. In both the hips bob:
// y = 1 + 0.05 (k mod 2).
std::vector<Clip> test_clips() {
  std::vector<float> times;
  std::vector<glm::vec3> straight_root, zero, hips;
  std::vector<glm::quat> facing_x, turning;
  for (int k = 0; k <= 20; ++k) {
    times.push_back(static_cast<float>(k / 10.0));
    straight_root.push_back({2.0f * static_cast<float>(k / 10.0), 0.0f, 0.0f});
    zero.push_back(glm::vec3(0.0f));
    hips.push_back({0.0f, 1.0f + 0.05f * static_cast<float>(k % 2), 0.0f});
    facing_x.push_back(yaw(kPi / 2));
    turning.push_back(yaw(k * 9.0 * kPi / 180.0));
  }
  std::vector<Clip> clips;
  ClipBuilder a("straight");
  a.add_translation(0, Interpolation::kLinear, times, straight_root);
  a.add_rotation(0, Interpolation::kLinear, times, facing_x);
  a.add_translation(1, Interpolation::kLinear, times, hips);
  clips.push_back(std::move(a).build(3).value());
  ClipBuilder b("turn");
  b.add_translation(0, Interpolation::kLinear, times, zero);
  b.add_rotation(0, Interpolation::kLinear, times, turning);
  b.add_translation(1, Interpolation::kLinear, times, hips);
  clips.push_back(std::move(b).build(3).value());
  return clips;
}

const char* kSchema = R"({
  "version": 1, "sample_rate_hz": 10, "root": "root", "skip_first_keys": 1,
  "channels": [
    {"name": "foot_position", "type": "bone_position", "joint": "foot", "group": "feet"},
    {"name": "foot_velocity", "type": "bone_velocity", "joint": "foot"},
    {"name": "trajectory_position", "type": "trajectory_position", "offsets_s": [-0.5, 0.5]},
    {"name": "trajectory_direction", "type": "trajectory_direction", "offsets_s": [-0.5, 0.5]},
    {"name": "root_velocity", "type": "root_velocity", "weight": 2}
  ]
})";

MotionDatabase build(const std::string& schema_text) {
  Result<MotionSchema> schema = parse_motion_schema(schema_text, "test.json");
  EXPECT_TRUE(schema.ok()) << schema.error().message;
  const std::vector<Clip> clips = test_clips();
  Result<MotionDatabase> db = build_motion_database(*schema, test_skeleton(), clips);
  EXPECT_TRUE(db.ok()) << db.error().message;
  return std::move(db).value();
}

void expect_near(std::span<const float> got, std::vector<float> want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], kTol) << what << " [" << i << "]";
}

TEST(MotionFeatures, SearchableFramesAndTheirKeys) {
  const MotionDatabase db = build(kSchema);
  // 21 keys, key 0 skipped; offsets of 5 keys each way: keys 6..15 of each clip.
  ASSERT_EQ(db.frame_count(), 20u);
  ASSERT_EQ(db.dims(), 16u);
  EXPECT_EQ(db.frames()[0].clip, 0u);
  EXPECT_EQ(db.frames()[0].key, 6u);
  EXPECT_EQ(db.frames()[9].key, 15u);
  EXPECT_EQ(db.frames()[10].clip, 1u);
  EXPECT_EQ(db.frames()[10].key, 6u);
  EXPECT_EQ(db.desc().clips[0].key_count, 21u);
  EXPECT_EQ(db.next_frame(9), kNoMotionFrame);
  EXPECT_EQ(db.next_frame(3), 4u);
}

TEST(MotionFeatures, RawValuesInTheGroundFrame) {
  const MotionDatabase db = build(kSchema);
  const float s9 = static_cast<float>(std::sin(9.0 * kPi / 180.0));
  const float r2 = static_cast<float>(std::sqrt(0.5));
  for (std::uint32_t f = 0; f < db.frame_count(); ++f) {
    const auto raw = db.raw_features(f);
    const bool straight = db.frames()[f].clip == 0;
    const float foot_y = 0.1f + 0.05f * static_cast<float>(db.frames()[f].key % 2);
    const std::string what = "frame " + std::to_string(f);
    // The foot in the root's own axes: (side, up, forward) = its rest offset from the root.
    expect_near(raw.subspan(0, 3), {0.2f, foot_y, 0.1f}, what + " foot_position");
    // Straight: 2 m/s forward. Turning 90 deg/s about the origin: the chord of +-1 key, times 10 / 2:
    // (2 z sin 9deg, 0, -2 x sin 9deg) * 5 with (x, z) = (0.2, 0.1).
    expect_near(raw.subspan(3, 3), straight ? std::vector<float>{0, 0, 2} : std::vector<float>{s9, 0, -2 * s9}, what + " foot_velocity");
    // Ground point 0.5 s back and ahead: 1 m behind / ahead when straight, none when turning.
    expect_near(raw.subspan(6, 4), straight ? std::vector<float>{0, -1, 0, 1} : std::vector<float>{0, 0, 0, 0}, what + " trajectory_position");
    // Facing 0.5 s back and ahead: unchanged, or 45 degrees to either side: (sin dθ, cos dθ).
    expect_near(raw.subspan(10, 4), straight ? std::vector<float>{0, 1, 0, 1} : std::vector<float>{-r2, r2, r2, r2},
                what + " trajectory_direction");
    expect_near(raw.subspan(14, 2), straight ? std::vector<float>{0, 2} : std::vector<float>{0, 0}, what + " root_velocity");
  }
}

TEST(MotionFeatures, NormalisationByGroupScale) {
  const MotionDatabase db = build(kSchema);
  const auto& mean = db.desc().mean;
  const auto& scale = db.desc().scale;
  // root_velocity: (0, 2) ten times and (0, 0) ten times: means (0, 1), deviations (0, 1), group
  // scale 0.5, weight 2: scale 4 per dim; normalised (0, +-4).
  EXPECT_NEAR(mean[15], 1.0f, kTol);
  EXPECT_NEAR(scale[14], 4.0f, 1e-4f);
  EXPECT_NEAR(scale[15], 4.0f, 1e-4f);
  EXPECT_NEAR(db.features(0)[15], 4.0f, 1e-4f);
  EXPECT_NEAR(db.features(10)[15], -4.0f, 1e-4f);
  // foot_position (group "feet"): y is 0.1 or 0.15 half the time (deviation 0.025), x and z do not
  // vary: group scale 0.025 / 3, scale 120.
  EXPECT_NEAR(mean[1], 0.125f, kTol);
  EXPECT_NEAR(scale[0], 120.0f, 0.01f);
  EXPECT_NEAR(scale[2], 120.0f, 0.01f);
  // trajectory_direction: deviations 0.35355, 0.14645, 0.35355, 0.14645: group scale 0.25.
  EXPECT_NEAR(scale[10], 4.0f, 1e-4f);
  EXPECT_NEAR(mean[10], -0.5f * static_cast<float>(std::sqrt(0.5)), kTol);
  // The rule, for every value: normalised = (raw - mean) * scale in float.
  for (std::uint32_t f = 0; f < db.frame_count(); ++f)
    for (std::uint32_t d = 0; d < db.dims(); ++d) EXPECT_EQ(db.features(f)[d], (db.raw_features(f)[d] - mean[d]) * scale[d]);
}

TEST(MotionFeatures, ChannelGroupsShareOneScale) {
  // foot_velocity and root_velocity in one group: 5 dims whose deviations are (over the 20
  // frames) x: sin9 / 2, y: 0, z: |2 - (-2 sin9)| / 2, root x: 0, root z: 1.
  std::string schema = kSchema;
  schema.replace(schema.find(R"("joint": "foot"},)"), 17, R"("joint": "foot", "group": "velocity"},)");
  schema.replace(schema.find(R"("weight": 2})"), 12, R"("weight": 2, "group": "velocity"})");
  const MotionDatabase db = build(schema);
  const double s9 = std::sin(9.0 * kPi / 180.0);
  const double group_scale = (s9 / 2 + 0 + (2 + 2 * s9) / 2 + 0 + 1) / 5;
  EXPECT_NEAR(db.desc().scale[3], 1.0 / group_scale, 1e-4);
  EXPECT_NEAR(db.desc().scale[14], 2.0 / group_scale, 1e-4);
}

TEST(MotionFeatures, TagsAndExcludedRanges) {
  std::string schema = kSchema;
  schema.insert(schema.rfind('}'), R"(, "tags": [{"tag": "fast", "clip": "straight", "from_s": 0, "to_s": 100},
                                              {"tag": "late", "from_s": 1.3, "to_s": 2}],
     "exclude": [{"clip": "turn", "from_s": 0.9, "to_s": 1.0}])");
  const MotionDatabase db = build(schema);
  // Keys 9 and 10 of "turn" (0.9 s and 1.0 s, inclusive) are gone.
  ASSERT_EQ(db.frame_count(), 18u);
  EXPECT_EQ(db.desc().tag_names, (std::vector<std::string>{"fast", "late"}));
  EXPECT_EQ(db.frames()[0].tags, 1u);                 // straight key 6
  EXPECT_EQ(db.frames()[7].tags, 3u);                 // straight key 13 (1.3 s)
  EXPECT_EQ(db.frames()[10].key, 6u);                 // turn
  EXPECT_EQ(db.frames()[12].key, 8u);
  EXPECT_EQ(db.frames()[13].key, 11u);
  EXPECT_EQ(db.frames()[12].tags, 0u);
  EXPECT_EQ(db.next_frame(12), kNoMotionFrame);      // key 9 is excluded
  EXPECT_EQ(db.frame_of(1, 11), 13u);
}

TEST(MotionFeatures, BuildErrorsNameTheFieldOrChannel) {
  const std::vector<Clip> clips = test_clips();
  auto build_error = [&](const std::string& text) {
    Result<MotionSchema> schema = parse_motion_schema(text, "s.json");
    if (!schema) return schema.error().message;
    Result<MotionDatabase> db = build_motion_database(*schema, test_skeleton(), clips);
    return db ? std::string("built") : db.error().message;
  };
  std::string missing = kSchema;
  missing.replace(missing.find(R"("joint": "foot"},)"), 17, R"("joint": "toe"},)");
  EXPECT_EQ(build_error(missing), "s.json: /channels/1/joint: no joint named 'toe' in the skeleton (3 joints)");
  std::string bad_root = kSchema;
  bad_root.replace(bad_root.find(R"("root": "root")"), 14, R"("root": "pelvis")");
  EXPECT_EQ(build_error(bad_root), "s.json: /root: no joint named 'pelvis' in the skeleton (3 joints)");
  // The root's own position in its ground frame is always (0, 0, 0).
  const std::string still = R"({"version": 1, "sample_rate_hz": 10, "root": "root",
    "channels": [{"name": "hips_velocity", "type": "bone_velocity", "joint": "hips"},
                 {"name": "root_position", "type": "bone_position", "joint": "root"}]})";
  const std::string error = build_error(still);
  EXPECT_NE(error.find("s.json: /channels/1: channel 'root_position' (group 'root_position') has no variance"), std::string::npos) << error;
  // Grouped with a channel that varies, it builds.
  std::string grouped = still;
  grouped.replace(grouped.find(R"("joint": "root"})"), 16, R"("joint": "root", "group": "g"})");
  grouped.replace(grouped.find(R"("joint": "hips"})"), 16, R"("joint": "hips", "group": "g"})");
  EXPECT_EQ(build_error(grouped), "built");
  std::string clip_range = kSchema;
  clip_range.insert(clip_range.rfind('}'), R"(, "exclude": [{"clip": "jog", "from_s": 0, "to_s": 1}])");
  EXPECT_EQ(build_error(clip_range), "s.json: /exclude/0/clip: no clip named 'jog' among the 2 clips");
  // Offsets longer than the clips leave nothing to search.
  std::string long_offsets = kSchema;
  long_offsets.replace(long_offsets.find("[-0.5, 0.5]"), 11, "[-1.5, 1.5]");
  EXPECT_NE(build_error(long_offsets).find("no searchable frame"), std::string::npos);
}

TEST(MotionSchema, ParseErrorsGiveTheJsonPointer) {
  auto error = [](const std::string& text) {
    Result<MotionSchema> s = parse_motion_schema(text, "s.json");
    return s ? std::string("ok") : s.error().message;
  };
  const std::string ch = R"("channels": [{"name": "v", "type": "root_velocity"}])";
  EXPECT_EQ(error(R"({"version": 1, "root": "r", )" + ch + "}"), "ok");
  EXPECT_EQ(error(R"({"version": 2, "root": "r", )" + ch + "}"), "s.json: /version: 2.000000 (this reader reads version 1)");
  EXPECT_EQ(error(R"({"version": 1, )" + ch + "}"), "s.json: : missing \"root\"");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "channels": []})"), "s.json: /channels: a schema needs a non-empty array of channels");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "channels": [{"name": "v", "type": "speed"}]})"),
            "s.json: /channels/0/type: 'speed' is not a channel type (bone_position, bone_velocity, trajectory_position, "
            "trajectory_direction, root_velocity)");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "channels": [{"name": "v", "type": "root_velocity", "weight": -1}]})"),
            "s.json: /channels/0/weight: must be a number in (0, 1e6]");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "channels": [{"name": "p", "type": "bone_position"}]})"),
            "s.json: /channels/0: missing \"joint\"");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "channels": [{"name": "t", "type": "trajectory_position", "offsets_s": [0.5, "x"]}]})"),
            "s.json: /channels/0/offsets_s/1: must be a number of seconds in [-60, 60]");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "channels": [{"name": "v", "type": "root_velocity"}, {"name": "v", "type": "root_velocity"}]})"),
            "s.json: /channels/1/name: 'v' names /channels/0 too");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "colour": 3, )" + ch + "}"),
            "s.json: /colour: unknown field (expected one of channels, exclude, root, root_forward, sample_rate_hz, skip_first_keys, tags, version)");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "root_forward": [0, 0, 0], )" + ch + "}"), "s.json: /root_forward: must be a non-zero finite vector");
  EXPECT_EQ(error(R"({"version": 1, "root": "r", "exclude": [{"from_s": 2, "to_s": 1}], )" + ch + "}"), "s.json: /exclude/0/to_s: is before from_s");
  EXPECT_EQ(error("{\"version\": 1,"), "s.json: invalid JSON at byte 15: parse error at line 1, column 15: syntax error while parsing object key - unexpected end of input; expected string literal");
}

}  // namespace
}  // namespace sinew
