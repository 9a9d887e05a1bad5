// CrowdRenderer: the instanced skinning shader and the per-instance texture buffer.
#include "sinew/render/crowd_renderer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "mesh_upload.hpp"
#include "shader_program.hpp"
#include "shader_sources.hpp"

namespace sinew::render {
namespace {

}  // namespace

struct CrowdRenderer::State {
  GlObject program;
  int clip_from_world = -1;
  int instance_stride = -1;
  int palette_offset = -1;
  int base_color_factor = -1;
  GlObject instance_buffer;
  GlObject instance_texture;
  std::size_t max_texels = 0;
  const RenderModel* model = nullptr;
  std::size_t stride = 0;               // matrices per instance: 1 + the skins' joints
  std::vector<std::size_t> skin_offset;  // per skin: its palette's first matrix within an instance
  std::vector<glm::vec4> staging;        // every instance's block, back to back: 3 rows per matrix
  std::vector<bool> drawable;            // per mesh of the model, for the draw
  CrowdStats stats;
};

CrowdRenderer::CrowdRenderer(std::unique_ptr<State> state) : state_(std::move(state)) {}
CrowdRenderer::CrowdRenderer(CrowdRenderer&&) noexcept = default;
CrowdRenderer& CrowdRenderer::operator=(CrowdRenderer&&) noexcept = default;
CrowdRenderer::~CrowdRenderer() = default;

Result<CrowdRenderer> CrowdRenderer::create() {
  auto state = std::make_unique<State>();
  auto program = detail::build_program(
      {"crowd shader (instanced, texture buffer palettes)", detail::kCrowdVertexShader, {}, detail::kMeshFragmentShader, {}});
  if (!program) return program.error();
  state->program = std::move(*program);
  const GlObject& p = state->program;
  state->clip_from_world = detail::uniform_location(p, "u_clip_from_world");
  state->instance_stride = detail::uniform_location(p, "u_instance_stride");
  state->palette_offset = detail::uniform_location(p, "u_palette_offset");
  state->base_color_factor = detail::uniform_location(p, "u_base_color_factor");
  glUseProgram(p.get());
  glUniform1i(detail::uniform_location(p, "u_instance_texels"), detail::kPaletteTextureUnit);
  glUniform1i(detail::uniform_location(p, "u_base_color_texture"), detail::kBaseColorTextureUnit);
  // The Renderer's lights, so a crowd looks like single draws.
  detail::set_mesh_lights(p);
  glUseProgram(0);

  state->max_texels = detail::gl_limit(GL_MAX_TEXTURE_BUFFER_SIZE);
  state->instance_buffer = GlObject::generate(GlKind::kBuffer);
  state->instance_texture = GlObject::generate(GlKind::kTexture);
  glBindBuffer(GL_TEXTURE_BUFFER, state->instance_buffer.get());
  glBufferData(GL_TEXTURE_BUFFER, sizeof(glm::mat4), nullptr, GL_STREAM_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, state->instance_texture.get());
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, state->instance_buffer.get());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  return CrowdRenderer(std::move(state));
}

void CrowdRenderer::begin(const RenderModel& model) {
  State& s = *state_;
  s.model = &model;
  s.skin_offset.clear();
  s.stride = 1;
  for (const Skin& skin : model.skins()) {
    s.skin_offset.push_back(s.stride);
    s.stride += skin.joints.size();
  }
  s.staging.clear();
}

bool CrowdRenderer::add(const glm::mat4& world_from_model, std::span<const glm::mat4> palettes) {
  State& s = *state_;
  if (s.model == nullptr || palettes.size() + 1 != s.stride) return false;
  const auto push_rows = [&s](const glm::mat4& m) {
    for (int r = 0; r < 3; ++r) s.staging.emplace_back(m[0][r], m[1][r], m[2][r], m[3][r]);
  };
  push_rows(world_from_model);
  for (const glm::mat4& palette : palettes) push_rows(world_from_model * palette);
  return true;
}

std::size_t CrowdRenderer::instance_count() const {
  return state_->stride > 0 ? state_->staging.size() / (3 * state_->stride) : 0;
}

const CrowdStats& CrowdRenderer::stats() const { return state_->stats; }

void CrowdRenderer::draw(const glm::mat4& clip_from_world) {
  State& s = *state_;
  s.stats = {};
  if (s.model == nullptr) return;
  const RenderModel& model = *s.model;
  const std::size_t count = instance_count();
  s.stats.instances = count;
  std::vector<bool>& drawable = s.drawable;
  drawable.clear();
  for (const MeshBuffers& mesh : model.meshes()) {
    const bool ok = mesh.buffer_holds_bind_pose && (mesh.skin >= 0 || mesh.rigid_joint == kNoJoint) &&
                    mesh.skin < static_cast<int>(s.skin_offset.size());
    if (!ok) ++s.stats.skipped_meshes;
    drawable.push_back(ok);
  }
  if (count == 0 || s.stride * 3 > s.max_texels) {
    if (count > 0) s.stats.skipped_meshes = model.meshes().size();  // one instance exceeds the buffer
    s.model = nullptr;
    return;
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glUseProgram(s.program.get());
  glUniformMatrix4fv(s.clip_from_world, 1, GL_FALSE, glm::value_ptr(clip_from_world));
  glUniform1i(s.instance_stride, static_cast<GLint>(s.stride));
  const std::size_t per_batch = s.max_texels / (3 * s.stride);
  for (std::size_t first = 0; first < count; first += per_batch) {
    const std::size_t n = std::min(per_batch, count - first);
    glBindBuffer(GL_TEXTURE_BUFFER, s.instance_buffer.get());
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(n * 3 * s.stride * sizeof(glm::vec4)),
                 s.staging.data() + first * 3 * s.stride, GL_STREAM_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    ++s.stats.buffer_uploads;
    glActiveTexture(GL_TEXTURE0 + detail::kPaletteTextureUnit);
    glBindTexture(GL_TEXTURE_BUFFER, s.instance_texture.get());
    glActiveTexture(GL_TEXTURE0 + detail::kBaseColorTextureUnit);
    for (std::size_t m = 0; m < model.meshes().size(); ++m) {
      if (!drawable[m]) continue;
      const MeshBuffers& mesh = model.meshes()[m];
      glUniform1i(s.palette_offset,
                  mesh.skin >= 0 ? static_cast<GLint>(s.skin_offset[static_cast<std::size_t>(mesh.skin)]) : -1);
      glBindVertexArray(mesh.vertex_array.get());
      for (const Submesh& submesh : mesh.submeshes) {
        if (submesh.index_count == 0) continue;
        detail::use_submesh_material(model.materials(), submesh, s.base_color_factor);
        glDrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(submesh.index_count), GL_UNSIGNED_INT,
                                reinterpret_cast<const void*>(static_cast<std::uintptr_t>(submesh.first_index) *
                                                              sizeof(std::uint32_t)),
                                static_cast<GLsizei>(n));
        ++s.stats.draw_calls;
      }
    }
  }
  glBindVertexArray(0);
  glUseProgram(0);
  s.model = nullptr;
}

}  // namespace sinew::render
