#include "test_character.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "sinew/render/offscreen_target.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::render::test {
namespace {

constexpr int kRingSides = 8;

Skeleton chain_skeleton(int joint_count, float segment_length) {
  std::vector<JointIndex> parents;
  std::vector<std::string> names;
  std::vector<Transform> rest;
  for (int j = 0; j < joint_count; ++j) {
    parents.push_back(static_cast<JointIndex>(j - 1));
    names.push_back("joint" + std::to_string(j));
    Transform t;
    t.translation = glm::vec3(0.0f, j == 0 ? 0.0f : segment_length, 0.0f);
    rest.push_back(t);
  }
  return std::move(Skeleton::create(std::move(parents), std::move(names), std::move(rest))).value();
}

void add_ring(Mesh& mesh, float y, float radius, glm::u16vec4 joints, glm::vec4 weights) {
  for (int s = 0; s < kRingSides; ++s) {
    const float angle = 2.0f * 3.14159265f * static_cast<float>(s) / kRingSides;
    const glm::vec3 out(std::cos(angle), 0.0f, std::sin(angle));
    mesh.positions.push_back(glm::vec3(0.0f, y, 0.0f) + radius * out);
    mesh.normals.push_back(out);
    mesh.uv0.emplace_back(static_cast<float>(s) / kRingSides, y);
    mesh.influences[0].joints.push_back(joints);
    mesh.influences[0].weights.push_back(weights);
  }
}

}  // namespace

TestCharacter make_chain_character(int joint_count, float segment_length, const glm::vec4& color_linear,
                                   float tube_radius) {
  TestCharacter character;
  character.skeleton = chain_skeleton(joint_count, segment_length);
  Skin skin;
  skin.name = "chain";
  for (int j = 0; j < joint_count; ++j) {
    skin.joints.push_back(static_cast<JointIndex>(j));
    skin.inverse_bind.push_back(
        glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -segment_length * static_cast<float>(j), 0.0f)));
  }
  character.skins.push_back(std::move(skin));

  Mesh mesh;
  mesh.name = "tube";
  mesh.skin = 0;
  mesh.influences.resize(1);
  const float radius = tube_radius > 0.0f ? tube_radius : segment_length * 0.35f + 0.02f;
  int rings = 0;
  for (int j = 0; j < joint_count; ++j) {
    const auto joint = static_cast<std::uint16_t>(j);
    add_ring(mesh, segment_length * static_cast<float>(j), radius, {joint, 0, 0, 0}, {1, 0, 0, 0});
    ++rings;
    if (j + 1 < joint_count) {
      add_ring(mesh, segment_length * (static_cast<float>(j) + 0.5f), radius,
               {joint, static_cast<std::uint16_t>(j + 1), 0, 0}, {0.5f, 0.5f, 0, 0});
      ++rings;
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < kRingSides; ++s) {
      const auto a = static_cast<std::uint32_t>(r * kRingSides + s);
      const auto b = static_cast<std::uint32_t>(r * kRingSides + (s + 1) % kRingSides);
      const std::uint32_t c = a + kRingSides;
      const std::uint32_t d = b + kRingSides;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  mesh.submeshes.push_back({0, static_cast<std::uint32_t>(mesh.indices.size()), 0});
  character.meshes.push_back(std::move(mesh));
  character.materials.push_back({"chain material", color_linear, -1, true});
  return character;
}

TestCharacter make_rigid_box_character(JointIndex rigid_joint) {
  TestCharacter character;
  Transform above;
  above.translation = glm::vec3(0.0f, 2.0f, 0.0f);
  character.skeleton = std::move(Skeleton::create({kNoJoint, 0}, {"base", "top"}, {Transform{}, above})).value();
  Mesh box;
  box.name = "box";
  box.rigid_joint = rigid_joint;
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const float sign = face % 2 == 0 ? 1.0f : -1.0f;
    glm::vec3 n(0.0f);
    n[axis] = sign;
    glm::vec3 u(0.0f);
    u[(axis + 1) % 3] = 1.0f;
    glm::vec3 v = glm::cross(n, u);
    const auto first = static_cast<std::uint32_t>(box.positions.size());
    for (int corner = 0; corner < 4; ++corner) {
      const float su = (corner & 1) ? 0.5f : -0.5f;
      const float sv = (corner & 2) ? 0.5f : -0.5f;
      box.positions.push_back(0.5f * n + su * u + sv * v);
      box.normals.push_back(n);
      box.uv0.emplace_back(su + 0.5f, sv + 0.5f);
    }
    box.indices.insert(box.indices.end(), {first, first + 1, first + 3, first, first + 3, first + 2});
  }
  box.submeshes.push_back({0, static_cast<std::uint32_t>(box.indices.size()), 0});
  character.meshes.push_back(std::move(box));
  character.materials.push_back({"box material", glm::vec4(0.2f, 0.6f, 0.9f, 1.0f), -1, false});
  return character;
}

std::vector<glm::mat4> bent_chain_pose(const Skeleton& skeleton, float bend_deg) {
  std::vector<Transform> local(skeleton.rest_local().begin(), skeleton.rest_local().end());
  for (std::size_t j = 1; j < local.size(); ++j) {
    local[j].rotation = glm::angleAxis(glm::radians(bend_deg), glm::vec3(0.0f, 0.0f, 1.0f));
  }
  std::vector<glm::mat4> model(local.size());
  local_to_model(skeleton.parents(), local, model);
  return model;
}

Image solid_image(const char* name, int width, int height, glm::u8vec4 rgba) {
  Image image;
  image.name = name;
  image.width = width;
  image.height = height;
  for (int i = 0; i < width * height; ++i) image.rgba8.insert(image.rgba8.end(), {rgba.x, rgba.y, rgba.z, rgba.w});
  return image;
}

Image render_shot(Renderer& renderer, RenderModel& model, std::span<const glm::mat4> model_from_joint,
                  const glm::mat4& world_from_model, const Bounds& bounds_world, const Shot& shot,
                  const std::span<const glm::mat4>* palettes, std::size_t palette_count) {
  auto target = OffscreenTarget::create(shot.width_px, shot.height_px, 4);
  const float aspect = static_cast<float>(shot.width_px) / static_cast<float>(shot.height_px);
  const OrbitCamera camera = frame_bounds(bounds_world, aspect, shot.yaw_deg, shot.pitch_deg);
  target->bind();
  renderer.begin_frame(shot.width_px, shot.height_px, camera.clip_from_world(aspect));
  if (palettes != nullptr) {
    renderer.draw_model(model, model_from_joint, std::span(palettes, palette_count), world_from_model, shot.draw);
  } else {
    renderer.draw_model(model, model_from_joint, world_from_model, shot.draw);
  }
  return target->read_pixels();
}

}  // namespace sinew::render::test
