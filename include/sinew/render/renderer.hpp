// Renderer: draws RenderModels (GPU or CPU, linear blend or dual-quaternion skinning), debug lines and points into the
// framebuffer bound on the current GL 3.3 context. One renderer serves the headless and window
// contexts alike.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/render/debug_draw.hpp"
#include "sinew/render/model_desc.hpp"
#include "sinew/render/render_model.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skin_dqs.hpp"

namespace sinew::render {

struct RendererOptions {
  // The largest skin whose palette goes in a uniform block; the context's
  // GL_MAX_UNIFORM_BLOCK_SIZE may lower it. Bigger skins read their palette from a texture
  // buffer. 0 sends every skin through the texture buffer (tests use it).
  std::size_t max_uniform_palette_joints = 1024;
};

// What the context allows, in joints (one 4x4 float matrix each).
struct RendererLimits {
  std::size_t uniform_palette_joints = 0;  // uniform block capacity
  std::size_t texture_palette_joints = 0;  // texture buffer capacity
};

enum class SkinningMode : std::uint8_t {
  kGpu,  // palette to the vertex shader, four strongest influences per vertex
  kCpu,  // sinew::skin_vertices over every influence set, drawn unskinned
};

struct DrawOptions {
  SkinningMode skinning = SkinningMode::kGpu;
  bool wireframe = false;
  // Linear blend or dual-quaternion skinning (docs/render.md, "Dual-quaternion skinning"), on
  // whichever side `skinning` says.
  SkinningMethod method = SkinningMethod::kLinear;
};

// Counts since begin_frame, for tests and timing reports.
struct FrameStats {
  std::size_t draw_calls = 0;
  std::size_t uniform_palette_uploads = 0;
  std::size_t texture_palette_uploads = 0;
  std::size_t skipped_meshes = 0;  // pose did not cover the mesh's joints, or a skin too big
};

class Renderer {
 public:
  // Compiles the shaders and makes the fallback textures on the current context.
  static Result<Renderer> create(const RendererOptions& options = {});
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  const RendererLimits& limits() const;

  // Copies `model` to the GPU. Never fails: what cannot be used (a missing image, a joint index
  // outside its skin, a bad submesh range) is replaced by something visible and listed in
  // RenderModel::warnings().
  RenderModel upload(const ModelDesc& model) const;

  // Sets the viewport, clears colour and depth of the bound framebuffer, and fixes the camera
  // for the draws until the next begin_frame.
  void begin_frame(int width_px, int height_px, const glm::mat4& clip_from_world,
                   const glm::vec3& clear_color_linear = {0.06f, 0.07f, 0.09f});

  // Draws every mesh of `model` posed by `model_from_joint` (one matrix per skeleton joint, model
  // space) and placed by `world_from_model`. Each skin's palette is computed and uploaded once.
  // A skinned mesh whose skin the pose does not cover is skipped (FrameStats::skipped_meshes).
  void draw_model(RenderModel& model, std::span<const glm::mat4> model_from_joint,
                  const glm::mat4& world_from_model, const DrawOptions& options = {});
  // The same with the skinning palettes already computed, one per skin of the model (what
  // scene::SkeletalMeshComponent holds after its skinning tick); `model_from_joint` then only
  // places rigid meshes. A skin whose palette is missing or has the wrong size is skipped.
  void draw_model(RenderModel& model, std::span<const glm::mat4> model_from_joint,
                  std::span<const std::span<const glm::mat4>> palettes, const glm::mat4& world_from_model,
                  const DrawOptions& options = {});

  // The model-space positions the vertex shader gives mesh `mesh` of `model` at this pose (morph
  // targets and skinning as draw_model does them; with SkinningMode::kCpu the CPU's, drawn
  // unskinned; a rigid mesh's are its bind positions), read back by transform feedback, nothing
  // rasterised; a complete framebuffer must be bound (an OffscreenTarget). For tests and tools:
  // allocates. Errors: no such mesh, or the mesh was skipped.
  Result<std::vector<glm::vec3>> capture_skinned_positions(RenderModel& model, std::size_t mesh,
                                                           std::span<const glm::mat4> model_from_joint,
                                                           const DrawOptions& options = {});

  // Lines (as quads `line_width_px` wide) and points; `on_top` ignores depth (overlays).
  void draw_debug(const DebugDraw& draw, bool on_top, float line_width_px = 2.0f,
                  float point_size_px = 7.0f);

  const FrameStats& stats() const;

 private:
  struct State;
  explicit Renderer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace sinew::render
