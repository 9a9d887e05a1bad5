#include "sinew/scene/ground.hpp"

#include <cassert>
#include <utility>

#include <glm/geometric.hpp>

namespace sinew::scene {

PlaneGround::PlaneGround(const glm::dvec3& point, const glm::dvec3& normal)
    : point_(point), normal_(glm::normalize(normal)) {
  assert(normal_.y > 1e-9);
}

GroundSample PlaneGround::sample(double x, double z) const {
  // (p - point) . n = 0 with p = (x, y, z).
  const double y = point_.y - ((x - point_.x) * normal_.x + (z - point_.z) * normal_.z) / normal_.y;
  return {glm::dvec3(x, y, z), normal_};
}

HeightFieldGround::HeightFieldGround(std::function<double(double, double)> height, double step)
    : height_(std::move(height)), step_(step) {
  assert(step_ > 0.0);
}

GroundSample HeightFieldGround::sample(double x, double z) const {
  const double dx = (height_(x + step_, z) - height_(x - step_, z)) / (2.0 * step_);
  const double dz = (height_(x, z + step_) - height_(x, z - step_)) / (2.0 * step_);
  return {glm::dvec3(x, height_(x, z), z), glm::normalize(glm::dvec3(-dx, 1.0, -dz))};
}

}  // namespace sinew::scene
