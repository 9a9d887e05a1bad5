#include "sinew/render/debug_draw.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::render {

void DebugDraw::clear() {
  lines_.clear();
  points_.clear();
}

void DebugDraw::line(const glm::vec3& a_world, const glm::vec3& b_world, const glm::vec4& color_linear) {
  lines_.push_back({a_world, color_linear});
  lines_.push_back({b_world, color_linear});
}

void DebugDraw::point(const glm::vec3& p_world, const glm::vec4& color_linear) {
  points_.push_back({p_world, color_linear});
}

void add_skeleton(DebugDraw& draw, const Skeleton& skeleton,
                  std::span<const glm::mat4> model_from_joint, const glm::mat4& world_from_model,
                  const SkeletonStyle& style) {
  const std::size_t count = std::min(skeleton.joint_count(), model_from_joint.size());
  const auto joint_world = [&](std::size_t j) {
    return glm::vec3(world_from_model * model_from_joint[j][3]);
  };
  const auto parents = skeleton.parents();
  for (std::size_t j = 0; j < count; ++j) {
    const bool selected = static_cast<JointIndex>(j) == style.selected;
    if (parents[j] != kNoJoint) {
      draw.line(joint_world(static_cast<std::size_t>(parents[j])), joint_world(j),
                selected ? style.selected_color : style.bone_color);
    }
    draw.point(joint_world(j), selected ? style.selected_color : style.joint_color);
  }
}

void add_grid(DebugDraw& draw, const glm::vec3& center_world, float half_extent, float spacing,
              float height_world, const glm::vec4& color_linear) {
  if (spacing <= 0.0f || half_extent <= 0.0f) return;
  const int steps = static_cast<int>(std::floor(half_extent / spacing));
  const float extent = static_cast<float>(steps) * spacing;
  // Snap the grid to multiples of its spacing so it stays put while the model moves.
  const float cx = std::round(center_world.x / spacing) * spacing;
  const float cz = std::round(center_world.z / spacing) * spacing;
  for (int i = -steps; i <= steps; ++i) {
    const float offset = static_cast<float>(i) * spacing;
    const glm::vec4 color = i == 0 ? color_linear * glm::vec4(2.0f, 2.0f, 2.0f, 1.0f) : color_linear;
    draw.line({cx + offset, height_world, cz - extent}, {cx + offset, height_world, cz + extent}, color);
    draw.line({cx - extent, height_world, cz + offset}, {cx + extent, height_world, cz + offset}, color);
  }
}

void add_bounds(DebugDraw& draw, const Bounds& bounds_world, const glm::vec4& color_linear) {
  if (bounds_world.empty()) return;
  const glm::vec3& lo = bounds_world.min;
  const glm::vec3& hi = bounds_world.max;
  const auto corner = [&](int i) {
    return glm::vec3((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
  };
  for (int i = 0; i < 8; ++i) {
    for (int axis_bit : {1, 2, 4}) {
      if ((i & axis_bit) == 0) draw.line(corner(i), corner(i | axis_bit), color_linear);
    }
  }
}

void add_ground_grid(DebugDraw& draw, const Bounds& bounds_world) {
  if (bounds_world.empty()) return;
  const glm::vec3 size = bounds_world.size();
  const float half_extent = std::max({size.x, size.z, size.y * 0.5f}) * 0.9f;
  // 1, 2 or 5 times a power of ten, about a tenth of the extent.
  const float raw = std::max(half_extent / 5.0f, 1e-6f);
  const float decade = std::pow(10.0f, std::floor(std::log10(raw)));
  const float mantissa = raw / decade;
  const float spacing = decade * (mantissa < 2.0f ? 1.0f : mantissa < 5.0f ? 2.0f : 5.0f);
  add_grid(draw, bounds_world.center(), half_extent, spacing, bounds_world.min.y);
}

void add_following_grid(DebugDraw& draw, const Bounds& model_bounds, const glm::vec3& position_world,
                        std::optional<float> height_world, const glm::vec4& color_linear) {
  if (model_bounds.empty()) return;
  const glm::vec3 size = model_bounds.size();
  const float extent = std::max({size.x, size.z, size.y * 0.5f});
  const float raw = std::max(extent / 5.0f, 1e-6f);  // about a fifth of the character's size
  const float decade = std::pow(10.0f, std::floor(std::log10(raw)));
  const float mantissa = raw / decade;
  const float spacing = decade * (mantissa < 2.0f ? 1.0f : mantissa < 5.0f ? 2.0f : 5.0f);
  const glm::vec3 center = model_bounds.center() + position_world;
  const glm::vec3 snapped(std::round(center.x / spacing) * spacing, 0.0f, std::round(center.z / spacing) * spacing);
  add_grid(draw, snapped, 2.0f * extent, spacing, height_world.value_or(model_bounds.min.y + position_world.y), color_linear);
}

}  // namespace sinew::render
