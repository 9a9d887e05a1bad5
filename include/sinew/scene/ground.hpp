// The ground of a World, for foot placement: a height query along world +Y (docs/scene.md,
// "Ground"). AnimationComponent samples it under each foot-placement leg's ankle every frame and
// writes the graph's ground parameters (model space) before the update.
#pragma once

#include <functional>

#include <glm/vec3.hpp>

namespace sinew::scene {

// The ground under a world position: the point straight below/above it (same x, z) and the
// surface's unit normal there, world space.
struct GroundSample {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0};
};

class Ground {
 public:
  virtual ~Ground() = default;
  // Called from animation ticks, possibly on several threads at once: must be const and safe.
  virtual GroundSample sample(double x, double z) const = 0;
};

// The plane through `point` with normal `normal` (normalised; must not be horizontal).
class PlaneGround final : public Ground {
 public:
  PlaneGround(const glm::dvec3& point, const glm::dvec3& normal);
  GroundSample sample(double x, double z) const override;

 private:
  glm::dvec3 point_;
  glm::dvec3 normal_;
};

// y = height(x, z), the normal from central differences over `step` (world units).
class HeightFieldGround final : public Ground {
 public:
  explicit HeightFieldGround(std::function<double(double, double)> height, double step = 1e-3);
  GroundSample sample(double x, double z) const override;

 private:
  std::function<double(double, double)> height_;
  double step_;
};

}  // namespace sinew::scene
