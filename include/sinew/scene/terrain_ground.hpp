// A Ground made of a floor and axis-aligned patches (steps and ramps), for walking over uneven
// ground in the viewer and in `sinew graph run --ground` (docs/scene.md, "Terrain").
#pragma once

#include <vector>

#include "sinew/scene/ground.hpp"

namespace sinew::scene {

// A rectangle of the XZ plane, [x_min, x_max) x [z_min, z_max) (world units), whose top is at
// `height_start` at the start of its `along` axis and `height_end` at its end, linear between: a
// step has equal heights, a ramp different ones.
struct TerrainPatch {
  enum class Axis { kX, kZ };
  double x_min = 0.0, x_max = 0.0, z_min = 0.0, z_max = 0.0;
  double height_start = 0.0, height_end = 0.0;
  Axis along = Axis::kX;
};

// The ground at (x, z) is the highest of the floor (y = floor_height, normal +Y) and every patch
// that contains (x, z); the first in the list wins a tie. Its normal is that surface's.
class TerrainGround final : public Ground {
 public:
  TerrainGround(double floor_height, std::vector<TerrainPatch> patches);
  GroundSample sample(double x, double z) const override;

  double floor_height() const { return floor_height_; }
  const std::vector<TerrainPatch>& patches() const { return patches_; }

 private:
  double floor_height_;
  std::vector<TerrainPatch> patches_;
};

// The height of `patch`'s top at (x, z) (no containment test) and its unit normal.
double patch_height(const TerrainPatch& patch, double x, double z);
glm::dvec3 patch_normal(const TerrainPatch& patch);

}  // namespace sinew::scene
