// The thesis's demo character as an actor: scene transform, input, animation graph and skeletal
// mesh, built from runtime data and a graph Definition. The app wires the asset in (the scene
// module does not import files).
#pragma once

#include <memory>
#include <span>
#include <string>

#include "sinew/graph/definition.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/motion_database.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/skin.hpp"
#include "sinew/runtime/transform.hpp"
#include "sinew/scene/actor.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/scene_component.hpp"

namespace sinew::scene {

class World;
class AnimationComponent;
class SkeletalMeshComponent;

// Borrowed runtime data of one character; everything must outlive the actor. From an imported
// sinew::Asset: {&asset.skeleton, asset.clips, asset.skins, asset.meshes, asset.materials,
// asset.images}.
struct CharacterAssets {
  const Skeleton* skeleton = nullptr;
  std::span<const Clip> clips;
  std::span<const Skin> skins;
  std::span<const Mesh> meshes;
  std::span<const Material> materials;
  std::span<const Image> images;
  std::span<const NamedMotionDatabase> motion_databases;  // for a graph's "motion_matchers" (Binding::bind)
};

struct CharacterOptions {
  Transform world_from_actor;  // where it starts
  SceneAxes axes;
  InputMap input;  // action_triggers left empty are filled with "wave" and "punch" when the graph
                   // has such triggers (the robot graph does), an empty travel_angle_parameter
                   // with "travel_angle" when the graph has that float parameter
};

// The actor and its four components (added in the order scene, animation, input, mesh).
struct Character {
  Actor* actor = nullptr;
  SceneComponent* scene = nullptr;
  InputComponent* input = nullptr;
  AnimationComponent* animation = nullptr;
  SkeletalMeshComponent* mesh = nullptr;
};

// Binds `definition` to the assets' skeleton and clips, resolves the input map, then spawns the
// actor. Errors (an unknown clip, a missing parameter) come from the graph's binding or from
// bind_input, and nothing is spawned.
Result<Character> spawn_character(World& world, std::string name, const CharacterAssets& assets,
                                  std::shared_ptr<const graph::Definition> definition,
                                  const CharacterOptions& options = {});

// The four components of an actor spawned by spawn_character (nullptr where one is missing).
Character character_of(Actor& actor);

}  // namespace sinew::scene
