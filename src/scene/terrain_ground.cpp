#include "sinew/scene/terrain_ground.hpp"

#include <utility>

#include <glm/geometric.hpp>

namespace sinew::scene {
namespace {

bool contains(const TerrainPatch& p, double x, double z) {
  return x >= p.x_min && x < p.x_max && z >= p.z_min && z < p.z_max;
}

// The patch's rise per world unit along its axis.
double slope(const TerrainPatch& p) {
  const double length = p.along == TerrainPatch::Axis::kX ? p.x_max - p.x_min : p.z_max - p.z_min;
  return length > 0.0 ? (p.height_end - p.height_start) / length : 0.0;
}

}  // namespace

TerrainGround::TerrainGround(double floor_height, std::vector<TerrainPatch> patches)
    : floor_height_(floor_height), patches_(std::move(patches)) {}

double patch_height(const TerrainPatch& p, double x, double z) {
  const double along = p.along == TerrainPatch::Axis::kX ? x - p.x_min : z - p.z_min;
  return p.height_start + slope(p) * along;
}

glm::dvec3 patch_normal(const TerrainPatch& p) {
  const double k = slope(p);
  return p.along == TerrainPatch::Axis::kX ? glm::normalize(glm::dvec3(-k, 1.0, 0.0))
                                           : glm::normalize(glm::dvec3(0.0, 1.0, -k));
}

GroundSample TerrainGround::sample(double x, double z) const {
  double best = floor_height_;
  const TerrainPatch* top = nullptr;
  for (const TerrainPatch& p : patches_) {
    if (!contains(p, x, z)) continue;
    const double h = patch_height(p, x, z);
    if (h > best) {
      best = h;
      top = &p;
    }
  }
  return {glm::dvec3(x, best, z), top != nullptr ? patch_normal(*top) : glm::dvec3(0.0, 1.0, 0.0)};
}

}  // namespace sinew::scene
