// Characters built in code for render tests: a skinned tube over a chain of joints (any length,
// 300 joints included), a rigid box, materials and images, and a headless render helper.
#pragma once

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/render/camera.hpp"
#include "sinew/render/model_desc.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::render::test {

struct TestCharacter {
  Skeleton skeleton;
  std::vector<Skin> skins;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Image> images;
  ModelDesc desc() const { return {&skeleton, skins, meshes, materials, images}; }
};

// A chain of `joint_count` joints along +Y, `segment_length` apart, skinned by a square tube:
// one ring of vertices per joint fully weighted to it, and a ring halfway between joints shared
// half and half; `tube_radius` 0 picks one from the segment length. One material (base colour
// `color_linear`), no texture.
TestCharacter make_chain_character(int joint_count, float segment_length, const glm::vec4& color_linear,
                                   float tube_radius = 0.0f);

// A unit box (+-0.5) with no skin, rigidly attached to joint `rigid_joint` of a two-joint
// skeleton (joint 1 is 2 units above joint 0).
TestCharacter make_rigid_box_character(JointIndex rigid_joint);

// Model-space pose of a chain bent by `bend_deg` about Z at every joint.
std::vector<glm::mat4> bent_chain_pose(const Skeleton& skeleton, float bend_deg);

// A solid RGBA8 image of `width` x `height` pixels.
Image solid_image(const char* name, int width, int height, glm::u8vec4 rgba);

struct Shot {
  int width_px = 320;
  int height_px = 240;
  float yaw_deg = 0.0f;
  float pitch_deg = 0.0f;
  DrawOptions draw;
};

// Draws `model` posed by `model_from_joint` into a fresh 4x MSAA offscreen target framed on
// `bounds_world`, and reads it back. The headless context must be current. With `palettes`
// (`palette_count` of them), the draw takes those instead of computing its own.
Image render_shot(Renderer& renderer, RenderModel& model, std::span<const glm::mat4> model_from_joint,
                  const glm::mat4& world_from_model, const Bounds& bounds_world, const Shot& shot,
                  const std::span<const glm::mat4>* palettes = nullptr, std::size_t palette_count = 0);

}  // namespace sinew::render::test
