#include "sinew/scene/character.hpp"

#include <utility>

#include "sinew/graph/binding.hpp"
#include "sinew/render/model_desc.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene {
namespace {

bool has_param(const graph::Definition& def, const char* name, graph::ParamType type) {
  const auto index = def.find_parameter(name);
  return index && def.parameters()[*index].type == type;
}
bool has_trigger(const graph::Definition& def, const char* name) { return has_param(def, name, graph::ParamType::kTrigger); }

}  // namespace

Result<Character> spawn_character(World& world, std::string name, const CharacterAssets& assets,
                                  std::shared_ptr<const graph::Definition> definition,
                                  const CharacterOptions& options) {
  if (assets.skeleton == nullptr) return Error{"spawn_character '" + name + "': no skeleton"};
  if (definition == nullptr) return Error{"spawn_character '" + name + "': no graph definition"};
  InputMap map = options.input;
  const char* gestures[kActionButtons] = {"wave", "punch"};
  for (std::size_t a = 0; a < kActionButtons; ++a) {
    if (map.action_triggers[a].empty() && has_trigger(*definition, gestures[a])) {
      map.action_triggers[a] = gestures[a];
    }
  }
  // A graph with a float "travel_angle" (an orientation warp's angle) strafes by keys.
  // A stride-warped graph (examples/pab-locomotion-warped.json) is asked for the keys' speed too.
  if (map.requested_speed_parameter.empty() && has_param(*definition, "requested_speed", graph::ParamType::kFloat)) {
    map.requested_speed_parameter = "requested_speed";
  }
  if (map.travel_angle_parameter.empty() && has_param(*definition, "travel_angle", graph::ParamType::kFloat)) {
    map.travel_angle_parameter = "travel_angle";
  }
  Result<InputBinding> input_binding = bind_input(*definition, map);
  if (!input_binding) return input_binding.error();
  Result<graph::Binding> binding = graph::Binding::bind(std::move(definition), *assets.skeleton, assets.clips, assets.meshes, assets.motion_databases);
  if (!binding) return binding.error();
  auto shared = std::make_shared<const graph::Binding>(std::move(binding).value());

  Actor& actor = world.spawn(std::move(name));
  Character c;
  c.actor = &actor;
  // Added in the order scene, animation, input, mesh: each takes the ones it reads. The phases,
  // not this order, decide that input runs before the animation it drives.
  c.scene = &actor.add<SceneComponent>(options.world_from_actor, options.axes);
  c.animation = &actor.add<AnimationComponent>(std::move(shared));
  c.input = &actor.add<InputComponent>(*c.animation, c.scene, map, *input_binding);
  render::ModelDesc model;
  model.skeleton = assets.skeleton;
  model.skins = assets.skins;
  model.meshes = assets.meshes;
  model.materials = assets.materials;
  model.images = assets.images;
  c.mesh = &actor.add<SkeletalMeshComponent>(*c.animation, c.scene, model);
  return c;
}

Character character_of(Actor& actor) {
  Character c;
  c.actor = &actor;
  c.scene = actor.find<SceneComponent>();
  c.input = actor.find<InputComponent>();
  c.animation = actor.find<AnimationComponent>();
  c.mesh = actor.find<SkeletalMeshComponent>();
  return c;
}

}  // namespace sinew::scene
