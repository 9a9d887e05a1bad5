// A small biped for the IK node tests: pelvis at (0, 1.1, 0), two straight legs of 0.5 + 0.5 down
// to ankles 0.1 above the floor (y = 0), an arm of 0.3 + 0.3 from a shoulder at (0.2, 1.6, 0)
// along +x with the elbow bent 30 degrees about +y, a neck and a head at (0, 1.8, 0) facing +z.
// One clip, "Stand", holds the rest pose; clip "Sway" moves the pelvis along x over 1 s.
#pragma once

#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skeleton.hpp"

// Its own namespace: other rigs (layer_rig.hpp) name joints kSpine, kHead too.
namespace sinew::graph::test::ikrig {

enum IkJoint : JointIndex {
  kPelvis, kHipL, kKneeL, kAnkleL, kHipR, kKneeR, kAnkleR, kSpine, kShoulder, kElbow, kWrist, kNeck, kHead, kTail,
  kIkJointCount
};

struct IkRig {
  Skeleton skeleton;
  std::vector<Clip> clips;
};

inline IkRig make_ik_rig() {
  const auto t = [](float x, float y, float z) {
    Transform tr;
    tr.translation = {x, y, z};
    return tr;
  };
  std::vector<Transform> rest = {t(0, 1.1f, 0), t(0.1f, 0, 0), t(0, -0.5f, 0), t(0, -0.5f, 0), t(-0.1f, 0, 0),
                                 t(0, -0.5f, 0), t(0, -0.5f, 0), t(0, 0.2f, 0), t(0.2f, 0.3f, 0), t(0.3f, 0, 0),
                                 t(0.3f, 0, 0), t(0, 0.4f, 0), t(0, 0.1f, 0), t(0, -0.2f, -0.2f)};
  rest[kElbow].rotation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0));
  IkRig rig;
  rig.skeleton = std::move(Skeleton::create({kNoJoint, kPelvis, kHipL, kKneeL, kPelvis, kHipR, kKneeR, kPelvis,
                                             kSpine, kShoulder, kElbow, kSpine, kNeck, kPelvis},
                                            {"pelvis", "hip.L", "knee.L", "ankle.L", "hip.R", "knee.R", "ankle.R",
                                             "spine", "shoulder", "elbow", "wrist", "neck", "head", "tail"},
                                            rest))
                     .value();
  const float times[] = {0.0f, 1.0f};
  {
    ClipBuilder stand("Stand");
    const glm::vec3 values[] = {{0, 1.1f, 0}, {0, 1.1f, 0}};
    stand.add_translation(kPelvis, Interpolation::kLinear, times, values);
    rig.clips.push_back(std::move(std::move(stand).build(kIkJointCount)).value());
  }
  {
    ClipBuilder sway("Sway");
    const glm::vec3 values[] = {{0, 1.1f, 0}, {0.2f, 1.1f, 0}};
    sway.add_translation(kPelvis, Interpolation::kLinear, times, values);
    rig.clips.push_back(std::move(std::move(sway).build(kIkJointCount)).value());
  }
  return rig;
}

// A version 2 graph with the given parameters and IK arrays (JSON text without braces) whose root
// is `root` (a motion object).
inline std::string ik_graph(const std::string& parameters, const std::string& arrays, const std::string& root) {
  return R"({"format": "sinew-graph", "version": 2, "parameters": [)" + parameters + "], " + arrays +
         R"(, "root": )" + root + "}";
}

inline Result<std::shared_ptr<const Binding>> load_ik_binding(const std::string& text, const IkRig& rig) {
  Result<Definition> def = load_definition_from_string(text, "ik.json");
  if (!def.ok()) return def.error();
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  Result<Binding> binding = Binding::bind(shared, rig.skeleton, rig.clips);
  if (!binding.ok()) return binding.error();
  return std::make_shared<const Binding>(std::move(binding).value());
}

// Model-space matrices of the instance's current output.
inline std::vector<glm::mat4> model_pose(Instance& instance, std::vector<Transform>* local_out = nullptr) {
  const Skeleton& skeleton = instance.binding().skeleton();
  std::vector<Transform> local(skeleton.joint_count());
  instance.evaluate(local);
  std::vector<glm::mat4> model(skeleton.joint_count());
  local_to_model(skeleton.parents(), local, model);
  if (local_out != nullptr) *local_out = local;
  return model;
}

inline glm::vec3 position(const std::vector<glm::mat4>& model, JointIndex j) { return glm::vec3(model[j][3]); }

}  // namespace sinew::graph::test::ikrig
