// The thesis's demo character for the scene tests: RobotExpressive (imported here, in the test
// only) with examples/robot-locomotion.json.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/scene/character.hpp"

namespace sinew::scene::test {

struct Robot {
  Asset asset;
  std::shared_ptr<const graph::Definition> graph;

  CharacterAssets assets() const {
    return {&asset.skeleton, asset.clips, asset.skins, asset.meshes, asset.materials, asset.images, asset.motion_databases};
  }
};

inline Robot load_robot() {
  Robot robot;
  Result<Asset> asset = import_asset(std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb");
  if (!asset) throw std::runtime_error(asset.error().message);
  robot.asset = std::move(asset).value();
  Result<graph::Definition> def =
      graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json");
  if (!def) throw std::runtime_error(def.error().message);
  robot.graph = std::make_shared<const graph::Definition>(std::move(def).value());
  return robot;
}

}  // namespace sinew::scene::test
