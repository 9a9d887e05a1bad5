// DebugDraw: lines and points in world space collected on the CPU, drawn by Renderer::draw_debug.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "sinew/render/bounds.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::render {

struct DebugVertex {
  glm::vec3 position_world{0.0f};
  glm::vec4 color_linear{1.0f};  // linear RGBA
};

class DebugDraw {
 public:
  void clear();
  void line(const glm::vec3& a_world, const glm::vec3& b_world, const glm::vec4& color_linear);
  void point(const glm::vec3& p_world, const glm::vec4& color_linear);

  std::span<const DebugVertex> line_vertices() const { return lines_; }  // pairs
  std::span<const DebugVertex> point_vertices() const { return points_; }
  bool empty() const { return lines_.empty() && points_.empty(); }

 private:
  std::vector<DebugVertex> lines_;
  std::vector<DebugVertex> points_;
};

struct SkeletonStyle {
  glm::vec4 bone_color{1.0f, 0.55f, 0.05f, 1.0f};
  glm::vec4 joint_color{1.0f, 0.95f, 0.2f, 1.0f};
  glm::vec4 selected_color{0.1f, 0.9f, 1.0f, 1.0f};
  JointIndex selected = kNoJoint;  // drawn in selected_color
};

// A line from each joint to its parent and a point per joint; `model_from_joint` has one matrix
// per skeleton joint.
void add_skeleton(DebugDraw& draw, const Skeleton& skeleton,
                  std::span<const glm::mat4> model_from_joint, const glm::mat4& world_from_model,
                  const SkeletonStyle& style = {});

// A square grid in the plane y = `height_world` around `center_world`: lines every `spacing`
// world units out to `half_extent` on each side.
void add_grid(DebugDraw& draw, const glm::vec3& center_world, float half_extent, float spacing,
              float height_world, const glm::vec4& color_linear = {0.09f, 0.095f, 0.11f, 1.0f});

// The twelve edges of `bounds_world`.
void add_bounds(DebugDraw& draw, const Bounds& bounds_world,
                const glm::vec4& color_linear = {0.2f, 0.8f, 0.3f, 1.0f});

// A grid under `bounds_world` sized to it, with a spacing of a round number of world units.
void add_ground_grid(DebugDraw& draw, const Bounds& bounds_world);

// A grid that stays put in the world around a character that moves (lines snapped to the
// spacing, so it is seen to walk over them while a camera follows it): sized to `model_bounds`
// (model space), centred under `position_world`, at `height_world` (default: the bounds' lowest
// point placed at the position).
void add_following_grid(DebugDraw& draw, const Bounds& model_bounds, const glm::vec3& position_world,
                        std::optional<float> height_world = std::nullopt,
                        const glm::vec4& color_linear = {0.09f, 0.095f, 0.11f, 1.0f});

}  // namespace sinew::render
