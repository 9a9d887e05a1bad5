// A small character built in code for the scene tests: a two-joint skeleton, two "ramp" clips,
// one skin over both joints and a one-triangle mesh, plus graphs built with the GraphBuilder.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/skin.hpp"
#include "sinew/scene/character.hpp"

namespace sinew::scene::test {

// Clip `name` moves the root to (clip time, height, 0) over `duration_s` seconds and turns the
// child joint a little, so palettes change with time.
inline Clip make_ramp(const std::string& name, float duration_s, float height) {
  ClipBuilder builder(name);
  const float times[] = {0.0f, duration_s};
  const glm::vec3 root[] = {{0.0f, height, 0.0f}, {duration_s, height, 0.0f}};
  builder.add_translation(0, Interpolation::kLinear, times, root);
  const glm::quat child[] = {glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
                             glm::angleAxis(0.5f, glm::vec3(0.0f, 0.0f, 1.0f))};
  builder.add_rotation(1, Interpolation::kLinear, times, child);
  Result<Clip> clip = std::move(builder).build(2);
  if (!clip) throw std::runtime_error(clip.error().message);
  return std::move(clip).value();
}

struct Rig {
  Skeleton skeleton;
  std::vector<Clip> clips;
  std::vector<Skin> skins;
  std::vector<Mesh> meshes;

  CharacterAssets assets() const { return {&skeleton, clips, skins, meshes, {}, {}, {}}; }
};

inline Rig make_rig() {
  Rig rig;
  Transform child_rest;
  child_rest.translation = {0.0f, 1.0f, 0.0f};
  rig.skeleton = std::move(Skeleton::create({kNoJoint, 0}, {"root", "child"}, {Transform{}, child_rest})).value();
  rig.clips.push_back(make_ramp("A", 1.0f, 1.0f));
  rig.clips.push_back(make_ramp("B", 2.0f, 2.0f));
  std::vector<glm::mat4> rest_model(2);
  local_to_model(rig.skeleton.parents(), rig.skeleton.rest_local(), rest_model);
  rig.skins.push_back(Skin{"skin", {0, 1}, {glm::inverse(rest_model[0]), glm::inverse(rest_model[1])}});
  Mesh mesh;
  mesh.name = "tri";
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}};
  mesh.influences.push_back({{{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}},
                             {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}}});
  mesh.indices = {0, 1, 2};
  mesh.submeshes = {{0, 3, -1}};
  mesh.skin = 0;
  rig.meshes.push_back(std::move(mesh));
  return rig;
}

inline std::shared_ptr<const graph::Definition> compile_or_throw(const graph::GraphDesc& desc) {
  Result<graph::Definition> def = graph::compile(desc, "test-graph");
  if (!def) throw std::runtime_error(def.error().message);
  return std::make_shared<const graph::Definition>(std::move(def).value());
}

// speed (float) and jump (trigger); states "a" (clip A) and "b" (clip B); each jump toggles.
inline std::shared_ptr<const graph::Definition> toggle_graph(bool strafes = false, bool velocity = false) {
  graph::GraphBuilder g;
  g.parameter("speed", graph::ParamType::kFloat).parameter("jump", graph::ParamType::kTrigger);
  if (strafes) g.parameter("travel_angle", graph::ParamType::kFloat);
  if (velocity) g.parameter("velocity", graph::ParamType::kVec3);
  graph::MachineDesc& m = g.machine("m");
  graph::add_state(m, "a", graph::clip_motion("A"));
  graph::add_state(m, "b", graph::clip_motion("B"));
  graph::add_transition(m, "a", "b", "jump", 0.0);
  graph::add_transition(m, "b", "a", "jump", 0.0);
  g.root(graph::machine_motion("m"));
  return compile_or_throw(g.desc());
}

}  // namespace sinew::scene::test
