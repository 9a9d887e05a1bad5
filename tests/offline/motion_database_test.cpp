// Motion databases of real mocap (the two O3DE clips in assets/O3DEMotionMatching): the searchable
// frames, features recomputed here from sampled poses, the box search against brute force on
// 10,000 recorded queries; and the database file: read back bit for bit, and every kind of bad
// file (truncated, another version, another skeleton, not a database, a NaN feature) named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "o3de_database.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/import/motion_database_file.hpp"
#include "sinew/import/native.hpp"
#include "sinew/runtime/motion_search.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/import/motion_schema_file.hpp"
#include "sinew/offline/motion_database_build.hpp"

namespace sinew {
namespace {

using test::kDir;
using test::kSchemaFile;
using test::O3de;
using test::o3de;

TEST(MotionDatabaseO3de, SearchableFramesOfEachClip) {
  const O3de& d = o3de();
  ASSERT_EQ(d.asset.clips.size(), 2u);
  EXPECT_EQ(d.db.dims(), 27u);
  // Key 0 skipped, one key before for the differences, 60 keys (1 s) ahead for the trajectory:
  // keys 2 .. K - 61 of each clip.
  std::size_t expected = 0;
  for (const Clip& c : d.asset.clips) {
    const std::uint32_t keys = motion_key_count(c, 60.0f);
    EXPECT_EQ(keys, static_cast<std::uint32_t>(std::floor((c.duration_s() + 1e-4) * 60.0)) + 1);
    expected += keys - 62;
  }
  EXPECT_EQ(d.db.frame_count(), expected);
  EXPECT_EQ(d.db.frames()[0].key, 2u);
  EXPECT_GT(d.db.frame_count(), 4800u);  // 35.8 s + 47.1 s at 60 Hz
}

// The features of sampled frames, recomputed from poses sampled here, by the formulas of
// docs/motion-matching.md written out again (positions, central differences, ground frame).
TEST(MotionDatabaseO3de, FeaturesRecomputedFromPoses) {
  const O3de& d = o3de();
  const Skeleton& sk = d.asset.skeleton;
  const JointIndex root = sk.find("root"), lfoot = sk.find("L_foot_JNT"), pelvis = sk.find("C_pelvis_JNT");
  std::vector<Transform> local(sk.joint_count());
  std::vector<glm::mat4> model(sk.joint_count());
  SamplingCache cache;
  auto model_at = [&](std::uint32_t clip, std::uint32_t key) {
    sample_clip(d.asset.clips[clip], sk.rest_local(), static_cast<float>(key / 60.0), cache, local);
    local_to_model(sk.parents(), local, model);
    return model;
  };
  for (const std::uint32_t frame : {0u, 777u, 2500u, d.db.frame_count() - 1}) {
    const MotionFrame& fr = d.db.frames()[frame];
    const std::vector<glm::mat4> now = model_at(fr.clip, fr.key);
    const std::vector<glm::mat4> before = model_at(fr.clip, fr.key - 1);
    const std::vector<glm::mat4> after = model_at(fr.clip, fr.key + 1);
    const std::vector<glm::mat4> ahead = model_at(fr.clip, fr.key + 60);  // offset 1.0 s
    const glm::vec3 origin(now[root][3].x, 0, now[root][3].z);
    glm::vec3 forward = glm::vec3(now[root][2]);
    forward.y = 0;
    forward = glm::normalize(forward);
    const glm::vec3 side(forward.z, 0, -forward.x);
    auto to_ground = [&](glm::vec3 v) { return glm::vec3(glm::dot(v, side), v.y, glm::dot(v, forward)); };
    const auto raw = d.db.raw_features(frame);
    const glm::vec3 foot = to_ground(glm::vec3(now[lfoot][3]) - origin);
    const glm::vec3 hips_velocity = to_ground((glm::vec3(after[pelvis][3]) - glm::vec3(before[pelvis][3])) * 30.0f);
    const glm::vec3 ahead_origin(ahead[root][3].x, 0, ahead[root][3].z);
    const glm::vec3 trajectory = to_ground(ahead_origin - origin);
    glm::vec3 ahead_forward = glm::vec3(ahead[root][2]);
    ahead_forward.y = 0;
    const glm::vec3 direction = to_ground(glm::normalize(ahead_forward));
    const std::string what = "frame " + std::to_string(frame);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(raw[i], foot[i], 1e-3) << what;           // cm
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(raw[12 + i], hips_velocity[i], 0.05) << what;  // cm/s
    EXPECT_NEAR(raw[19], trajectory.x, 1e-3) << what;
    EXPECT_NEAR(raw[20], trajectory.z, 1e-3) << what;
    EXPECT_NEAR(raw[25], direction.x, 1e-5) << what;
    EXPECT_NEAR(raw[26], direction.z, 1e-5) << what;
  }
}

// Recorded queries: the pose of a frame with the trajectory of the frame after it (playing on),
// of a frame 0.5 s later, or of any other frame (a new desired path), continuing from the next
// frame with several transition costs.
TEST(MotionDatabaseO3de, BoxesEqualBruteForceOnTenThousandRecordedQueries) {
  const MotionDatabase& db = o3de().db;
  std::mt19937 rng(2024);
  std::vector<float> q(db.dims());
  std::uint64_t costed = 0;
  for (int i = 0; i < 10000; ++i) {
    const auto pose = static_cast<std::uint32_t>(rng() % db.frame_count());
    const std::uint32_t next = db.next_frame(pose);
    std::uint32_t trajectory = static_cast<std::uint32_t>(rng() % db.frame_count());
    if (i % 3 == 0 && next != kNoMotionFrame) trajectory = next;
    if (i % 3 == 1 && pose + 30 < db.frame_count()) trajectory = pose + 30;
    for (std::uint32_t d = 0; d < db.dims(); ++d) q[d] = d >= 15 ? db.features(trajectory)[d] : db.features(pose)[d];
    MotionSearchOptions o;
    o.continuing_frame = next;
    o.transition_cost = static_cast<float>(i % 4) * 0.5f;
    MotionSearchStats stats;
    const MotionMatch exact = search_brute_force(db, q, o);
    const MotionMatch fast = search_boxes(db, q, o, &stats);
    ASSERT_EQ(fast.frame, exact.frame) << "query " << i;
    ASSERT_EQ(fast.cost, exact.cost) << "query " << i;
    costed += stats.blocks_costed;
  }
  EXPECT_LT(costed, std::uint64_t{10000} * db.block_count() / 10);  // under a tenth of the blocks costed
}

std::vector<std::byte> file_bytes(const MotionDatabase& db, const Skeleton& sk) {
  Result<std::vector<std::byte>> bytes = encode_motion_database(db, sk);
  EXPECT_TRUE(bytes.ok()) << bytes.error().message;
  return std::move(bytes).value();
}

// The payload offset of the motion-database section.
std::size_t payload_offset(std::span<const std::byte> bytes) {
  Result<NativeContainer> c = parse_native_container(bytes, "x");
  for (const NativeSection& s : c->sections) {
    if (s.kind == static_cast<std::uint32_t>(NativeSectionKind::kMotionDatabase)) return s.offset;
  }
  ADD_FAILURE() << "no section";
  return 0;
}

TEST(MotionDatabaseFile, ReadsBackBitForBit) {
  const O3de& d = o3de();
  const std::string path = ::testing::TempDir() + "o3de_two.mmdb";
  Result<std::size_t> written = write_motion_database(path, d.db, d.asset.skeleton);
  ASSERT_TRUE(written.ok()) << written.error().message;
  Result<MotionDatabase> back = read_motion_database(path, &d.asset.skeleton);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->frame_count(), d.db.frame_count());
  EXPECT_EQ(std::memcmp(back->features(0).data(), d.db.features(0).data(), sizeof(float) * d.db.dims() * d.db.frame_count()), 0);
  EXPECT_EQ(std::memcmp(back->raw_features(0).data(), d.db.raw_features(0).data(), sizeof(float) * d.db.dims() * d.db.frame_count()), 0);
  EXPECT_EQ(back->desc().mean, d.db.desc().mean);
  EXPECT_EQ(back->desc().scale, d.db.desc().scale);
  EXPECT_EQ(back->channels()[6].offsets_s, d.db.channels()[6].offsets_s);
  EXPECT_EQ(back->desc().clips[1].name, d.db.desc().clips[1].name);
  EXPECT_EQ(back->frames()[100].key, d.db.frames()[100].key);
  const auto q = d.db.features(1234);
  EXPECT_EQ(search_boxes(*back, q).frame, search_boxes(d.db, q).frame);
  // The file is a .sinew file: its skeleton reads back with import_native.
  Result<Asset> as_sinew = import_native(path);
  ASSERT_TRUE(as_sinew.ok()) << as_sinew.error().message;
  EXPECT_EQ(as_sinew->skeleton.joint_count(), 182u);
  EXPECT_TRUE(as_sinew->warnings.empty());
  // root_forward (version 2) round-trips.
  MotionDatabaseDesc turned = d.db.desc();
  turned.root_forward = {0.6f, 0.0f, 0.8f};
  Result<MotionDatabase> turned_db = MotionDatabase::create(std::move(turned));
  ASSERT_TRUE(turned_db.ok()) << turned_db.error().message;
  ASSERT_TRUE(write_motion_database(path, *turned_db, d.asset.skeleton).ok());
  Result<MotionDatabase> turned_back = read_motion_database(path, &d.asset.skeleton);
  ASSERT_TRUE(turned_back.ok()) << turned_back.error().message;
  EXPECT_EQ(turned_back->desc().root_forward, glm::vec3(0.6f, 0.0f, 0.8f));
  // Not a unit vector: refused by create (and so on load), naming the field.
  MotionDatabaseDesc long_forward = d.db.desc();
  long_forward.root_forward = {1.0f, 0.0f, 1.0f};
  Result<MotionDatabase> refused = MotionDatabase::create(std::move(long_forward));
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("root_forward: not a unit vector"), std::string::npos) << refused.error().message;
}

TEST(MotionDatabaseFile, BadFilesAreNamed) {
  const O3de& d = o3de();
  const std::vector<std::byte> good = file_bytes(d.db, d.asset.skeleton);
  auto error_of = [&](std::span<const std::byte> bytes, const Skeleton* sk = nullptr) {
    Result<MotionDatabase> db = decode_motion_database(bytes, "db.mmdb", sk);
    return db ? std::string("ok") : db.error().message;
  };
  EXPECT_EQ(error_of(good, &d.asset.skeleton), "ok");
  // Truncated.
  const std::string cut = error_of(std::span(good).first(good.size() / 2));
  EXPECT_NE(cut.find("db.mmdb: header file_bytes: "), std::string::npos) << cut;
  EXPECT_NE(cut.find("(truncated?)"), std::string::npos) << cut;
  EXPECT_NE(error_of(std::span(good).first(20)).find("shorter than the 32-byte header"), std::string::npos);
  // Truncated inside the section, the header patched to match: the section's own sizes fail.
  {
    std::vector<std::byte> b(good.begin(), good.end() - 4000);
    const std::uint64_t size = b.size();
    std::memcpy(b.data() + 24, &size, 8);
    // The section table's size of the last section (the database): shrink it by 4000 too.
    Result<NativeContainer> c = parse_native_container(good, "x");
    const std::size_t entry = 32 + 24 * (c->sections.size() - 1);
    std::uint64_t section_size = 0;
    std::memcpy(&section_size, b.data() + entry + 16, 8);
    section_size -= 4000;
    std::memcpy(b.data() + entry + 16, &section_size, 8);
    const std::string e = error_of(b);
    EXPECT_NE(e.find("db.mmdb: section 1 (motion database, payload at byte "), std::string::npos) << e;
    EXPECT_NE(e.find("features: "), std::string::npos) << e;
  }
  // Another payload version.
  {
    std::vector<std::byte> b = good;
    const std::uint32_t v = 1;  // version 1 had no root_forward
    std::memcpy(b.data() + payload_offset(good), &v, 4);
    const std::string e = error_of(b);
    EXPECT_NE(e.find("version: 1 (this reader reads motion database version 2; rebuild it with sinew mm build)"), std::string::npos) << e;
  }
  // Another container version.
  {
    std::vector<std::byte> b = good;
    b[8] = std::byte{7};
    EXPECT_EQ(error_of(b), "db.mmdb: header version_major: 7 (this reader reads version 1.x)");
  }
  // Another skeleton.
  {
    std::vector<Transform> rest(3);
    const Skeleton other = Skeleton::create({kNoJoint, 0, 1}, {"root", "hips", "foot"}, rest).value();
    const std::string e = error_of(good, &other);
    EXPECT_NE(e.find("db.mmdb: made for another skeleton (182 joints, fingerprint "), std::string::npos) << e;
    EXPECT_NE(e.find("this one has 3 joints"), std::string::npos) << e;
    // Same joint count, one name changed.
    Skeleton renamed_source = d.asset.skeleton;
    std::vector<std::string> names(renamed_source.names().begin(), renamed_source.names().end());
    names[12] = "R_foot";
    const Skeleton renamed = Skeleton::create(std::vector<JointIndex>(renamed_source.parents().begin(), renamed_source.parents().end()), names,
                                              std::vector<Transform>(renamed_source.rest_local().begin(), renamed_source.rest_local().end()))
                                 .value();
    EXPECT_NE(error_of(good, &renamed).find("made for another skeleton (182 joints"), std::string::npos);
  }
  // A .sinew file that is not a database.
  {
    Asset a;
    a.skeleton = d.asset.skeleton;
    NativeWriteOptions o;
    o.meshes = false;
    Result<std::vector<std::byte>> plain = encode_native(a, o);
    EXPECT_EQ(error_of(*plain), "db.mmdb: sections: no motion database section (a .sinew file, but not a motion database)");
  }
  // A NaN feature.
  {
    std::vector<std::byte> b = good;
    const float nan = std::nanf("");
    std::memcpy(b.data() + b.size() - 8, &nan, 4);
    const std::string e = error_of(b);
    // Read as a float of the file: named by its index among the features, (frames - 1) x dims + 25.
    const std::string index = std::to_string(std::size_t{d.db.frame_count() - 1} * d.db.dims() + 25);
    EXPECT_NE(e.find("db.mmdb: section 1 (motion database, payload at byte "), std::string::npos) << e;
    EXPECT_NE(e.find("features: value " + index + " is NaN (every number must be finite)"), std::string::npos) << e;
  }
  // A NaN root_forward (payload: version, rate, joint count, fingerprint, "root" as 4 + 4 bytes).
  {
    std::vector<std::byte> b = good;
    const float nan = std::nanf("");
    std::memcpy(b.data() + payload_offset(good) + 28, &nan, 4);
    const std::string e = error_of(b);
    EXPECT_NE(e.find("root_forward: is NaN (every number must be finite)"), std::string::npos) << e;
    // The builder's own: +Z, read back.
    EXPECT_EQ(d.db.desc().root_forward, glm::vec3(0.0f, 0.0f, 1.0f));
  }
  // A frame count past the bytes: named before anything is allocated.
  {
    std::vector<std::byte> b = good;
    // Find frame_count: it precedes 12 x frames + 4 x frames x dims bytes at the end.
    const std::size_t tail = 12 * d.db.frame_count() + 4 * std::size_t{d.db.frame_count()} * d.db.dims();
    const std::uint32_t huge = 0xFFFFFFF0u;
    std::memcpy(b.data() + b.size() - tail - 4, &huge, 4);
    const std::string e = error_of(b);
    EXPECT_NE(e.find("frame_count: 4294967280 elements of 12 bytes need"), std::string::npos) << e;
  }
  // Files on disk: missing, a folder.
  EXPECT_NE(read_motion_database("/nonexistent/x.mmdb").error().message.find("/nonexistent/x.mmdb: cannot read it"), std::string::npos);
  EXPECT_NE(read_motion_database(kDir).error().message.find("is a folder, not a motion database file"), std::string::npos);
}

}  // namespace
}  // namespace sinew
