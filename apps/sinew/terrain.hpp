// A ground file (docs/scene.md, "Terrain"): a floor with steps and ramps in metres, for
// `sinew graph run --ground` and `sinew view --ground`; the scene's TerrainGround in asset units
// and a mesh of it for drawing.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sinew/render/model_desc.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/scene/terrain_ground.hpp"

namespace sinew::cli {

// The smoothing `graph run` and `view` use with a ground (docs/scene.md, "Terrain"). The legs'
// ground is not smoothed: smoothing it over 0.04 s moved planted toes on the steps (0.19 against
// 0.016 cm/s mean, 9.4 against 0.35 cm/s at most, on examples/pab-locomotion-terrain.json); a
// swing foot crossing a step's edge then goes up to it in one frame.
inline constexpr double kGroundLegHalfLife_s = 0.0;
inline constexpr double kGroundActorHalfLife_s = 0.1;
inline constexpr std::size_t kMaxTerrainPatches = 1024;

struct Terrain {
  std::shared_ptr<const scene::TerrainGround> ground;  // asset units
  // What draws it: one rigid mesh on a one-joint skeleton (the floor and every patch's top and sides).
  Skeleton skeleton;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  render::ModelDesc model() const { return {&skeleton, {}, meshes, materials, {}}; }
};

// Parses a ground file's text; `file` names it in errors; lengths are metres, scaled by
// 1 / meters_per_unit into the asset's units.
Result<Terrain> parse_terrain(const std::string& text, const std::string& file, double meters_per_unit);
Result<Terrain> load_terrain(const std::filesystem::path& file, double meters_per_unit);

// The floor square's half size around the origin, asset units (the patches' extent plus 50 m).
double terrain_floor_half_extent(const scene::TerrainGround& ground, double meters_per_unit);

}  // namespace sinew::cli
