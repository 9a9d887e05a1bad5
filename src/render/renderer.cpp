#include "sinew/render/renderer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "mesh_upload.hpp"
#include "morph_buffer.hpp"
#include "palette_buffer.hpp"
#include "shader_program.hpp"
#include "shader_sources.hpp"
#include "texture_upload.hpp"

namespace sinew::render {
namespace {

struct MeshProgram {
  GlObject program;
  int world_from_model = -1;
  int clip_from_world = -1;
  int skinned = -1;
  int dual_quaternion = -1;
  int stretch = -1;
  int base_color_factor = -1;
  int morph_count = -1;
  int morph_vertex_count = -1;
  int morph_target = -1;
  int morph_weight = -1;
};

struct DebugProgram {
  GlObject program;
  int clip_from_world = -1;
  int viewport_px = -1;
  int width_px = -1;
};

Result<MeshProgram> build_mesh_program(bool palette_in_uniform_block, std::size_t uniform_joints) {
  detail::ShaderSources sources{
      palette_in_uniform_block ? "mesh shader (uniform block palette)"
                               : "mesh shader (texture buffer palette)",
      detail::kMeshVertexShader, {}, detail::kMeshFragmentShader, {}};
  sources.feedback_varying = "v_position_model";
  sources.defines = "#define MORPH_TARGETS " + std::to_string(detail::kMaxGpuMorphTargets) + "\n";
  if (palette_in_uniform_block) {
    sources.defines += "#define PALETTE_IN_UNIFORM_BLOCK\n#define PALETTE_JOINTS " +
                       std::to_string(std::max<std::size_t>(uniform_joints, 1)) + "\n";
  }
  auto program = detail::build_program(sources);
  if (!program) return program.error();
  MeshProgram mesh{std::move(*program)};
  const GlObject& p = mesh.program;
  mesh.world_from_model = detail::uniform_location(p, "u_world_from_model");
  mesh.clip_from_world = detail::uniform_location(p, "u_clip_from_world");
  mesh.skinned = detail::uniform_location(p, "u_skinned");
  mesh.dual_quaternion = detail::uniform_location(p, "u_dual_quaternion");
  mesh.stretch = detail::uniform_location(p, "u_stretch");
  mesh.base_color_factor = detail::uniform_location(p, "u_base_color_factor");
  mesh.morph_count = detail::uniform_location(p, "u_morph_count");
  mesh.morph_vertex_count = detail::uniform_location(p, "u_morph_vertex_count");
  mesh.morph_target = detail::uniform_location(p, "u_morph_target");
  mesh.morph_weight = detail::uniform_location(p, "u_morph_weight");
  glUseProgram(p.get());
  glUniform1i(detail::uniform_location(p, "u_morph_texels"), detail::kMorphTextureUnit);
  glUniform1i(detail::uniform_location(p, "u_base_color_texture"), detail::kBaseColorTextureUnit);
  if (palette_in_uniform_block) {
    const GLuint block = glGetUniformBlockIndex(p.get(), "Palette");
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(p.get(), block, detail::kPaletteBlockBinding);
  } else {
    glUniform1i(detail::uniform_location(p, "u_palette_texels"), detail::kPaletteTextureUnit);
  }
  detail::set_mesh_lights(p);
  glUseProgram(0);
  return mesh;
}

Result<DebugProgram> build_debug_program(bool lines) {
  auto program = detail::build_program(
      {lines ? "debug line shader" : "debug point shader", detail::kDebugVertexShader,
       lines ? detail::kDebugLineGeometryShader : detail::kDebugPointGeometryShader,
       detail::kDebugFragmentShader, {}});
  if (!program) return program.error();
  DebugProgram debug{std::move(*program)};
  debug.clip_from_world = detail::uniform_location(debug.program, "u_clip_from_world");
  debug.viewport_px = detail::uniform_location(debug.program, "u_viewport_px");
  debug.width_px = detail::uniform_location(debug.program, "u_width_px");
  return debug;
}

float srgb_from_linear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

struct Renderer::State {
  RendererLimits limits;
  MeshProgram uniform_palette_program;
  MeshProgram texture_palette_program;
  DebugProgram line_program;
  DebugProgram point_program;
  detail::PaletteBuffer palette_buffer;
  GlObject white_texture;
  GlObject missing_texture;
  GlObject debug_vertex_array;
  GlObject debug_vertex_buffer;
  glm::mat4 clip_from_world{1.0f};
  glm::vec2 viewport_px{1.0f};
  FrameStats stats;
  // capture_skinned_positions: draw only this mesh, as points, into the transform feedback buffer.
  const MeshBuffers* capture_mesh = nullptr;

  void draw_meshes(RenderModel& model, std::span<const glm::mat4> model_from_joint,
                   std::span<const std::span<const glm::mat4>> palettes, const glm::mat4& world_from_model,
                   const DrawOptions& options);
  // `palette` is the mesh's skin's (empty when the pose cannot skin it); `upload_palette` is false
  // when the previous mesh of this draw already put the same palette on the GPU.
  void draw_mesh(RenderModel& model, MeshBuffers& mesh, std::span<const glm::mat4> model_from_joint,
                 std::span<const glm::mat4> palette, bool upload_palette, const glm::mat4& world_from_model,
                 const DrawOptions& options);
  void draw_submeshes(const RenderModel& model, const MeshBuffers& mesh);
};

Renderer::Renderer(std::unique_ptr<State> state) : state_(std::move(state)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(const RendererOptions& options) {
  auto state = std::make_unique<State>();
  state->limits.uniform_palette_joints =
      std::min(options.max_uniform_palette_joints,
               detail::gl_limit(GL_MAX_UNIFORM_BLOCK_SIZE) / sizeof(glm::mat4));
  state->limits.texture_palette_joints = detail::gl_limit(GL_MAX_TEXTURE_BUFFER_SIZE) / 4;

  auto uniform_program = build_mesh_program(true, state->limits.uniform_palette_joints);
  if (!uniform_program) return uniform_program.error();
  state->uniform_palette_program = std::move(*uniform_program);
  auto texture_program = build_mesh_program(false, 0);
  if (!texture_program) return texture_program.error();
  state->texture_palette_program = std::move(*texture_program);
  auto line_program = build_debug_program(true);
  if (!line_program) return line_program.error();
  state->line_program = std::move(*line_program);
  auto point_program = build_debug_program(false);
  if (!point_program) return point_program.error();
  state->point_program = std::move(*point_program);

  state->palette_buffer.create(state->limits.uniform_palette_joints);
  state->white_texture = detail::make_white_texture();
  state->missing_texture = detail::make_missing_texture();

  state->debug_vertex_array = GlObject::generate(GlKind::kVertexArray);
  state->debug_vertex_buffer = GlObject::generate(GlKind::kBuffer);
  glBindVertexArray(state->debug_vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, state->debug_vertex_buffer.get());
  const auto stride = static_cast<GLsizei>(sizeof(DebugVertex));
  glEnableVertexAttribArray(detail::kDebugPositionAttribute);
  glVertexAttribPointer(detail::kDebugPositionAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(DebugVertex, position_world)));
  glEnableVertexAttribArray(detail::kDebugColorAttribute);
  glVertexAttribPointer(detail::kDebugColorAttribute, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(DebugVertex, color_linear)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return Renderer(std::move(state));
}

const RendererLimits& Renderer::limits() const { return state_->limits; }
const FrameStats& Renderer::stats() const { return state_->stats; }

RenderModel Renderer::upload(const ModelDesc& desc) const {
  RenderModel model;
  model.skins_.assign(desc.skins.begin(), desc.skins.end());
  model.palettes_.resize(model.skins_.size());
  model.palette_views_.resize(model.skins_.size());
  model.dual_quat_palettes_.resize(model.skins_.size());
  model.packed_dual_quat_palettes_.resize(model.skins_.size());
  model.palette_has_stretch_.assign(model.skins_.size(), false);
  for (std::size_t s = 0; s < model.skins_.size(); ++s) {
    model.palettes_[s].resize(model.skins_[s].joints.size());
    model.dual_quat_palettes_[s].resize(model.skins_[s].joints.size());
    model.packed_dual_quat_palettes_[s].resize(model.skins_[s].joints.size());
  }

  model.textures_.resize(desc.images.size());
  std::vector<bool> image_tried(desc.images.size(), false);
  for (const Material& material : desc.materials) {
    MaterialState state{material.base_color_factor, state_->white_texture.get(), material.double_sided};
    const int image = material.base_color_texture;
    const std::string label = "material '" + material.name + "'";
    if (image >= static_cast<int>(desc.images.size())) {
      model.warnings_.push_back(label + ": base colour image " + std::to_string(image) +
                                " does not exist (" + std::to_string(desc.images.size()) +
                                " images); drawn with the missing-texture checker");
      state.texture = state_->missing_texture.get();
    } else if (image >= 0) {
      const auto index = static_cast<std::size_t>(image);
      if (!image_tried[index]) {
        image_tried[index] = true;
        std::string problem;
        model.textures_[index] = detail::upload_srgb_texture(desc.images[index], problem);
        if (!model.textures_[index]) {
          model.warnings_.push_back("image '" + desc.images[index].name + "' (" + label +
                                    ") is unusable: " + problem +
                                    "; drawn with the missing-texture checker");
        }
      }
      state.texture = model.textures_[index] ? model.textures_[index].get()
                                             : state_->missing_texture.get();
    }
    model.materials_.push_back(state);
  }
  model.materials_.push_back({glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), state_->white_texture.get(), false});

  for (const Mesh& mesh : desc.meshes) {
    std::size_t skin_joint_count = 0;
    if (mesh.skin >= static_cast<int>(model.skins_.size())) {
      model.warnings_.push_back("mesh '" + mesh.name + "': skin " + std::to_string(mesh.skin) +
                                " does not exist; drawn unskinned");
    } else if (mesh.skin >= 0) {
      skin_joint_count = model.skins_[static_cast<std::size_t>(mesh.skin)].joints.size();
    }
    model.meshes_.push_back(
        detail::upload_mesh(mesh, skin_joint_count, desc.materials.size(), 4 * state_->limits.texture_palette_joints,
                            model.warnings_));
  }
  return model;
}

void Renderer::begin_frame(int width_px, int height_px, const glm::mat4& clip_from_world,
                           const glm::vec3& clear_color_linear) {
  state_->stats = {};
  state_->clip_from_world = clip_from_world;
  state_->viewport_px = glm::vec2(static_cast<float>(width_px), static_cast<float>(height_px));
  glViewport(0, 0, width_px, height_px);
  glClearColor(srgb_from_linear(clear_color_linear.x), srgb_from_linear(clear_color_linear.y),
               srgb_from_linear(clear_color_linear.z), 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw_model(RenderModel& model, std::span<const glm::mat4> model_from_joint,
                          const glm::mat4& world_from_model, const DrawOptions& options) {
  // Each skin's palette once, however many meshes share it.
  for (std::size_t s = 0; s < model.skins_.size(); ++s) {
    const Skin& skin = model.skins_[s];
    const bool pose_covers_skin = std::all_of(skin.joints.begin(), skin.joints.end(), [&](JointIndex j) {
      return j >= 0 && static_cast<std::size_t>(j) < model_from_joint.size();
    });
    if (pose_covers_skin && skin.inverse_bind.size() == skin.joints.size()) {
      compute_skinning_palette(skin, model_from_joint, model.palettes_[s]);
      model.palette_views_[s] = model.palettes_[s];
    } else {
      model.palette_views_[s] = {};
    }
  }
  state_->draw_meshes(model, model_from_joint, model.palette_views_, world_from_model, options);
}

void Renderer::draw_model(RenderModel& model, std::span<const glm::mat4> model_from_joint,
                          std::span<const std::span<const glm::mat4>> palettes,
                          const glm::mat4& world_from_model, const DrawOptions& options) {
  for (std::size_t s = 0; s < model.skins_.size(); ++s) {
    const bool usable = s < palettes.size() && palettes[s].size() == model.skins_[s].joints.size();
    model.palette_views_[s] = usable ? palettes[s] : std::span<const glm::mat4>{};
  }
  state_->draw_meshes(model, model_from_joint, model.palette_views_, world_from_model, options);
}

void Renderer::State::draw_meshes(RenderModel& model, std::span<const glm::mat4> model_from_joint,
                                  std::span<const std::span<const glm::mat4>> palettes,
                                  const glm::mat4& world_from_model, const DrawOptions& options) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  if (options.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  if (options.method == SkinningMethod::kDualQuaternion) {
    for (std::size_t s = 0; s < palettes.size(); ++s) {
      if (palettes[s].empty()) continue;
      compute_dual_quat_palette(palettes[s], model.dual_quat_palettes_[s]);
      model.palette_has_stretch_[s] = detail::pack_dual_quat_palette(model.dual_quat_palettes_[s], model.packed_dual_quat_palettes_[s]);
    }
  }
  int uploaded_skin = -1;
  for (MeshBuffers& mesh : model.meshes_) {
    if (capture_mesh != nullptr && capture_mesh != &mesh) continue;
    const std::span<const glm::mat4> palette =
        mesh.skin >= 0 ? palettes[static_cast<std::size_t>(mesh.skin)] : std::span<const glm::mat4>{};
    draw_mesh(model, mesh, model_from_joint, palette, mesh.skin != uploaded_skin, world_from_model, options);
    if (mesh.skin >= 0 && !palette.empty()) uploaded_skin = mesh.skin;
  }
  if (options.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBindVertexArray(0);
  glUseProgram(0);
}

namespace {

// Rewrites the position and normal blocks of the mesh's vertex buffer.
void write_vertex_blocks(const MeshBuffers& mesh, std::span<const glm::vec3> positions, std::span<const glm::vec3> normals) {
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer.get());
  const auto block_bytes = static_cast<GLsizeiptr>(mesh.vertex_count * sizeof(glm::vec3));
  glBufferSubData(GL_ARRAY_BUFFER, 0, block_bytes, positions.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(mesh.normals_offset_bytes), block_bytes, normals.data());
}

}  // namespace

void Renderer::State::draw_mesh(RenderModel& model, MeshBuffers& mesh,
                                std::span<const glm::mat4> model_from_joint, std::span<const glm::mat4> palette,
                                bool upload_palette, const glm::mat4& world_from_model, const DrawOptions& options) {
  const SkinningMode skinning = options.skinning;
  const bool dual_quat = options.method == SkinningMethod::kDualQuaternion && mesh.skin >= 0;
  const auto skin_index = static_cast<std::size_t>(std::max(mesh.skin, 0));
  const MeshProgram* program = &uniform_palette_program;
  bool skinned_on_gpu = false;
  glm::mat4 world_from_mesh = world_from_model;
  if (mesh.skin >= 0 && palette.empty()) {
    ++stats.skipped_meshes;
    return;
  }
  if (mesh.skin >= 0 && skinning == SkinningMode::kGpu && palette.size() > limits.uniform_palette_joints &&
      palette.size() > limits.texture_palette_joints) {
    ++stats.skipped_meshes;
    return;
  }

  // Morph targets, before skinning: in the vertex shader when their weights fit its uniforms and
  // the displacements its buffer texture, otherwise here.
  detail::ActiveMorphs morphs;
  const bool morphs_fit = detail::active_morphs(mesh.morph_weights, morphs);
  const bool morph_on_gpu = morphs.count > 0 && morphs_fit && mesh.morph_texture && skinning == SkinningMode::kGpu;
  const bool morph_on_cpu = (morphs.count > 0 || !morphs_fit) && !morph_on_gpu;
  std::span<const glm::vec3> positions = mesh.bind_positions;
  std::span<const glm::vec3> normals = mesh.bind_normals;
  if (morph_on_cpu) {
    mesh.morphed_positions.resize(mesh.vertex_count);
    mesh.morphed_normals.resize(mesh.vertex_count);
    morph_vertices(mesh.bind_positions, mesh.bind_normals, mesh.morph_targets, mesh.morph_weights,
                   mesh.morphed_positions, mesh.morphed_normals);
    positions = mesh.morphed_positions;
    normals = mesh.morphed_normals;
  }
  const bool skin_on_cpu = mesh.skin >= 0 && skinning == SkinningMode::kCpu;
  if (skin_on_cpu) {
    mesh.skinned_positions.resize(mesh.vertex_count);
    mesh.skinned_normals.resize(mesh.vertex_count);
    if (dual_quat) {
      skin_vertices_dqs(positions, normals, mesh.influences, model.dual_quat_palettes_[skin_index], mesh.skinned_positions,
                        mesh.skinned_normals);
    } else {
      skin_vertices(positions, normals, mesh.influences, palette, mesh.skinned_positions, mesh.skinned_normals);
    }
    write_vertex_blocks(mesh, mesh.skinned_positions, mesh.skinned_normals);
    mesh.buffer_holds_bind_pose = false;
  } else if (morph_on_cpu) {
    write_vertex_blocks(mesh, positions, normals);
    mesh.buffer_holds_bind_pose = false;
  } else if (!mesh.buffer_holds_bind_pose) {
    write_vertex_blocks(mesh, mesh.bind_positions, mesh.bind_normals);
    mesh.buffer_holds_bind_pose = true;
  }

  if (mesh.skin >= 0 && !skin_on_cpu) {
    // Dual quaternions go through the same stores, one packed mat4 per joint.
    const std::span<const glm::mat4> gpu_palette =
        dual_quat ? std::span<const glm::mat4>(model.packed_dual_quat_palettes_[skin_index]) : palette;
    if (palette.size() <= limits.uniform_palette_joints) {
      if (upload_palette) {
        palette_buffer.upload_uniform(gpu_palette);
        ++stats.uniform_palette_uploads;
      }
    } else {
      if (upload_palette) {
        palette_buffer.upload_texture(gpu_palette);
        ++stats.texture_palette_uploads;
      }
      program = &texture_palette_program;
    }
    skinned_on_gpu = true;
  } else if (mesh.skin < 0 && mesh.rigid_joint != kNoJoint &&
             static_cast<std::size_t>(mesh.rigid_joint) < model_from_joint.size()) {
    world_from_mesh = world_from_model * model_from_joint[static_cast<std::size_t>(mesh.rigid_joint)];
  }
  glUseProgram(program->program.get());
  glUniform1i(program->morph_count, morph_on_gpu ? morphs.count : 0);
  if (morph_on_gpu) {
    glUniform1i(program->morph_vertex_count, static_cast<GLint>(mesh.vertex_count));
    glUniform1iv(program->morph_target, morphs.count, morphs.target);
    glUniform1fv(program->morph_weight, morphs.count, morphs.weight);
    glActiveTexture(GL_TEXTURE0 + detail::kMorphTextureUnit);
    glBindTexture(GL_TEXTURE_BUFFER, mesh.morph_texture.get());
    glActiveTexture(GL_TEXTURE0 + detail::kBaseColorTextureUnit);
  }
  glUniformMatrix4fv(program->clip_from_world, 1, GL_FALSE, glm::value_ptr(clip_from_world));
  glUniformMatrix4fv(program->world_from_model, 1, GL_FALSE, glm::value_ptr(world_from_mesh));
  glUniform1i(program->skinned, skinned_on_gpu ? 1 : 0);
  glUniform1i(program->dual_quaternion, skinned_on_gpu && dual_quat ? 1 : 0);
  glUniform1i(program->stretch, skinned_on_gpu && dual_quat && model.palette_has_stretch_[skin_index] ? 1 : 0);
  glBindVertexArray(mesh.vertex_array.get());
  if (capture_mesh != nullptr) {
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(mesh.vertex_count));
    glEndTransformFeedback();
    ++stats.draw_calls;
    return;
  }
  for (const Submesh& submesh : mesh.submeshes) {
    if (submesh.index_count == 0) continue;
    detail::use_submesh_material(model.materials(), submesh, program->base_color_factor);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(submesh.index_count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::uintptr_t>(submesh.first_index) *
                                                 sizeof(std::uint32_t)));
    ++stats.draw_calls;
  }
}

Result<std::vector<glm::vec3>> Renderer::capture_skinned_positions(RenderModel& model, std::size_t mesh,
                                                                  std::span<const glm::mat4> model_from_joint,
                                                                  const DrawOptions& options) {
  if (mesh >= model.meshes_.size()) return Error{"capture_skinned_positions: no mesh " + std::to_string(mesh)};
  const MeshBuffers& target = model.meshes_[mesh];
  GlObject feedback = GlObject::generate(GlKind::kBuffer);
  const auto bytes = static_cast<GLsizeiptr>(target.vertex_count * sizeof(glm::vec3));
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback.get());
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback.get());
  glEnable(GL_RASTERIZER_DISCARD);
  state_->capture_mesh = &target;
  const std::size_t draws_before = state_->stats.draw_calls;
  // Every mesh program records v_position_model; the draw takes the usual path up to the draw
  // call, which draw_mesh makes as points inside the feedback.
  draw_model(model, model_from_joint, glm::mat4(1.0f), options);
  state_->capture_mesh = nullptr;
  glDisable(GL_RASTERIZER_DISCARD);
  std::vector<glm::vec3> out(target.vertex_count);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, out.data());
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  if (state_->stats.draw_calls == draws_before) {
    return Error{"capture_skinned_positions: mesh " + std::to_string(mesh) + " was not drawn (pose too short for its skin?)"};
  }
  return out;
}

void Renderer::draw_debug(const DebugDraw& draw, bool on_top, float line_width_px,
                          float point_size_px) {
  if (draw.empty()) return;
  if (on_top) {
    glDisable(GL_DEPTH_TEST);
  } else {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
  }
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(state_->debug_vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, state_->debug_vertex_buffer.get());
  const auto draw_batch = [&](const DebugProgram& program, std::span<const DebugVertex> vertices,
                              GLenum mode, float width_px) {
    if (vertices.empty()) return;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size_bytes()), vertices.data(),
                 GL_STREAM_DRAW);
    glUseProgram(program.program.get());
    glUniformMatrix4fv(program.clip_from_world, 1, GL_FALSE, glm::value_ptr(state_->clip_from_world));
    glUniform2fv(program.viewport_px, 1, glm::value_ptr(state_->viewport_px));
    glUniform1f(program.width_px, width_px);
    glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size()));
    ++state_->stats.draw_calls;
  };
  draw_batch(state_->line_program, draw.line_vertices(), GL_LINES, line_width_px);
  draw_batch(state_->point_program, draw.point_vertices(), GL_POINTS, point_size_px);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

void RenderModel::set_morph_weights(std::size_t mesh, std::span<const float> weights) {
  if (mesh >= meshes_.size()) return;
  std::vector<float>& out = meshes_[mesh].morph_weights;
  const std::size_t n = std::min(out.size(), weights.size());
  std::copy_n(weights.begin(), n, out.begin());
  std::fill(out.begin() + static_cast<std::ptrdiff_t>(n), out.end(), 0.0f);
}

void set_clip_morph_weights(RenderModel& model, std::span<const Mesh> meshes, const Clip* clip, float time_s) {
  std::vector<float> weights;
  for (std::size_t m = 0; m < meshes.size() && m < model.meshes().size(); ++m) {
    if (meshes[m].morph_targets.empty()) continue;
    if (clip == nullptr) {
      model.set_morph_weights(m, meshes[m].morph_weights);
      continue;
    }
    weights.resize(meshes[m].morph_targets.size());
    morph_weights_at(meshes[m], *clip, time_s, weights);
    model.set_morph_weights(m, weights);
  }
}

std::size_t RenderModel::draw_count() const {
  std::size_t count = 0;
  for (const MeshBuffers& mesh : meshes_) count += mesh.submeshes.size();
  return count;
}

}  // namespace sinew::render
