// The whole chain of examples/pab-locomotion-warped.json (contacts, two foot locks over an
// orientation warp over a stride warp over the locomotion machine) on a scripted path of speed,
// requested-speed and travel-angle steps, against the poses recorded from the chain as it was
// before its nodes computed the model matrices of only the joints they read (commit 7836588, which
// recomputed the whole skeleton's up to four times a frame): every recorded joint's model position
// within 1e-3 cm of the file's, every 6th frame of 10 s at 60 fps, the actor's travel too. The
// script is checked to reach every branch the optimisation touched (locked and releasing legs,
// the lock's and the stride warp's pelvis drops, strides scaled up and down, a turned pelvis).
// With SINEW_WRITE_CHAIN_POSES=FILE the test writes FILE instead (how tests/data/ got it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "node_state_as.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/foot_locks.hpp"
#include "sinew/graph/nodes/orientation_warps.hpp"
#include "sinew/graph/nodes/stride_warps.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace {

using namespace sinew;
using namespace sinew::graph;
using nlohmann::json;

const std::string kSource = SINEW_SOURCE_DIR;
const std::string kPoses = kSource + "/tests/data/pab-warped-chain-poses.json";
constexpr double kDt = 1.0 / 60.0;
constexpr int kFrames = 600;
constexpr int kEvery = 6;
constexpr double kToleranceCm = 1e-3;  // the file keeps 1e-4 cm

// The joints the chain moves or carries: the legs to the toe tips, the pelvis, the spine to the head
// and the hands (whose positions carry the spine's counter-turn).
const char* const kJoints[] = {"Hips", "Pelvis", "Spine", "Spine1", "Spine2", "Spine3", "Head", "Bip01 HeadNub",
                               "Lefthand", "RightHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftFootThumb1",
                               "Bip01 L Toe0Nub", "RightUpLeg", "RightLeg", "RightFoot", "RightFootThumb1",
                               "Bip01 R Toe0Nub"};

// The script: speed (m/s, the blend space's), requested speed over it, travel angle (degrees).
double speed_at(double t) { return t < 0.5 ? 0.0 : t < 3.0 ? 1.5 : t < 5.5 ? 3.0 : t < 7.5 ? 4.5 : 2.0; }
double requested_factor_at(double t) { return t < 4.0 ? 1.3 : t < 7.0 ? 0.75 : 1.25; }
double angle_at(double t) { return t < 2.0 ? 0.0 : t < 4.5 ? 45.0 : t < 6.5 ? -90.0 : t < 9.0 ? 30.0 : 0.0; }

double rounded(double x) { return std::round(x * 1e4) / 1e4; }

using sinew::graph::test::node_state_as;

TEST(WarpedChainPoses, EqualThoseOfTheWholeSkeletonPath) {
  Result<Asset> asset = import_asset(kSource + "/assets/PabLocomotion/skeleton.fbx");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const Result<Asset> clips = import_asset(kSource + "/assets/PabLocomotion/locomotions.fbx");
  ASSERT_TRUE(clips.ok()) << clips.error().message;
  ASSERT_FALSE(add_clips_from(*asset, *clips).has_value());
  std::ifstream file(kSource + "/examples/pab-locomotion-warped.json");
  std::stringstream text;
  text << file.rdbuf();
  Result<Definition> def = load_definition_from_string(text.str(), "pab-locomotion-warped.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset->skeleton, asset->clips);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const auto binding = std::make_shared<const Binding>(std::move(bound).value());
  const Skeleton& skeleton = binding->skeleton();
  std::vector<JointIndex> joints;
  for (const char* name : kJoints) {
    joints.push_back(skeleton.find(name));
    ASSERT_NE(joints.back(), kNoJoint) << name;
  }
  const NodeIndex lock = foot_locks_nodes(binding->definition())[0].node;
  const NodeIndex stride = stride_warps_nodes(binding->definition())[0].node;
  const NodeIndex turn = orientation_warps_nodes(binding->definition())[0].node;

  Instance instance(binding);
  const Definition& d = binding->definition();
  std::vector<Transform> local(skeleton.joint_count());
  std::vector<glm::mat4> model(skeleton.joint_count());
  ActorMotion actor;
  json frames = json::array();
  bool locked = false, releasing = false, lock_drop = false, stride_drop = false, longer = false, shorter = false,
       turned = false;
  for (int frame = 1; frame <= kFrames; ++frame) {
    const double t = (frame - 1) * kDt;
    instance.set_number(*d.find_parameter("speed"), speed_at(t));
    instance.set_number(*d.find_parameter("requested_speed"), speed_at(t) * requested_factor_at(t));
    instance.set_number(*d.find_parameter("travel_angle"), angle_at(t));
    instance.update(kDt);
    actor.apply(instance.root_motion());
    instance.evaluate(local);
    const auto l = node_state_as<FootLocksState>(instance, lock);
    for (std::size_t k = 0; k < 2; ++k) {
      locked = locked || l.legs[k].phase == FootLockPhase::kLocked;
      releasing = releasing || l.legs[k].phase == FootLockPhase::kReleasing;
    }
    lock_drop = lock_drop || l.pelvis_drop > 0.0f;
    const auto s = node_state_as<StrideWarpsState>(instance, stride);
    stride_drop = stride_drop || s.pelvis_drop > 0.0f;
    longer = longer || s.applied_scale > 1.01f;
    shorter = shorter || s.applied_scale < 0.99f;
    turned = turned || std::abs(node_state_as<OrientationWarpsState>(instance, turn).applied_rad) > 0.1f;
    if (frame % kEvery != 0) continue;
    local_to_model(skeleton.parents(), local, model);
    json positions = json::array();
    for (JointIndex j : joints) {
      const glm::vec3 p(model[static_cast<std::size_t>(j)][3]);
      positions.push_back({rounded(p.x), rounded(p.y), rounded(p.z)});
    }
    frames.push_back({{"frame", frame},
                      {"actor", {rounded(actor.position.x), rounded(actor.position.y), rounded(actor.position.z)}},
                      {"positions", std::move(positions)}});
  }
  EXPECT_TRUE(locked && releasing && lock_drop && stride_drop && longer && shorter && turned)
      << "the script no longer reaches every branch: locked " << locked << ", releasing " << releasing
      << ", lock drop " << lock_drop << ", stride drop " << stride_drop << ", longer " << longer << ", shorter "
      << shorter << ", turned " << turned;

  if (const char* out = std::getenv("SINEW_WRITE_CHAIN_POSES")) {
    const json what = "model positions (cm) of the joints below, every 6th frame at 60 fps, "
                      "tests/graph/warped_chain_poses_test.cpp's script on examples/pab-locomotion-warped.json";
    std::ofstream file_out(out);
    file_out << "{\"what\": " << what.dump() << ",\n\"joints\": " << json(kJoints).dump() << ",\n\"frames\": [\n";
    for (std::size_t f = 0; f < frames.size(); ++f) file_out << frames[f].dump() << (f + 1 < frames.size() ? ",\n" : "\n");
    file_out << "]}\n";
    GTEST_SKIP() << "wrote " << out;
  }
  std::ifstream stored_file(kPoses);
  ASSERT_TRUE(stored_file.good()) << kPoses;
  const json stored = json::parse(stored_file);
  ASSERT_EQ(stored["frames"].size(), frames.size());
  double worst = 0.0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const json& want = stored["frames"][f];
    const json& got = frames[f];
    ASSERT_EQ(want["frame"], got["frame"]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(got["actor"][c].get<double>(), want["actor"][c].get<double>(), kToleranceCm) << "frame " << got["frame"];
    }
    for (std::size_t j = 0; j < joints.size(); ++j) {
      for (int c = 0; c < 3; ++c) {
        const double error = std::abs(got["positions"][j][c].get<double>() - want["positions"][j][c].get<double>());
        worst = std::max(worst, error);
        EXPECT_LE(error, kToleranceCm) << kJoints[j] << " at frame " << got["frame"] << ", axis " << c;
      }
    }
  }
  std::printf("largest difference from the recorded poses: %.5f cm\n", worst);
}

}  // namespace
