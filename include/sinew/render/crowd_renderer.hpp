// CrowdRenderer: many copies of one RenderModel, each with its own placement and skinning
// palettes, in one instanced draw per submesh (glDrawElementsInstanced). Every instance's
// world_from_model and palettes go into one texture buffer of matrices that the vertex shader
// indexes by gl_InstanceID; nothing per instance is a uniform. add() premultiplies each palette
// matrix by world_from_model and keeps its top three rows (RGBA32F, three texels per matrix:
// placements and skinning matrices are affine), so a vertex reads 12 texels.
//
// Per frame: begin(model), add() each instance, draw(). The skinning is the Renderer's GPU path
// (four strongest influences, the same shading); what the crowd path does not do, it skips and
// counts in CrowdStats::skipped_meshes: morph targets are drawn at the bind shape, and meshes that
// ride a rigid joint (no per-instance joint pose is sent), or whose vertex buffer the Renderer's
// CPU skinning or CPU morphing left posed, are not drawn.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include <glm/mat4x4.hpp>

#include "sinew/render/render_model.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::render {

struct CrowdStats {
  std::size_t draw_calls = 0;       // glDrawElementsInstanced calls of the last draw()
  std::size_t instances = 0;        // instances of the last draw()
  std::size_t buffer_uploads = 0;   // texture buffer uploads (one, unless the crowd exceeds the
                                    // context's GL_MAX_TEXTURE_BUFFER_SIZE and goes in batches)
  std::size_t skipped_meshes = 0;   // meshes of the model not drawn (see above)
};

class CrowdRenderer {
 public:
  // Compiles the instanced shader on the current context.
  static Result<CrowdRenderer> create();
  CrowdRenderer(CrowdRenderer&&) noexcept;
  CrowdRenderer& operator=(CrowdRenderer&&) noexcept;
  ~CrowdRenderer();

  // Starts a crowd of `model` (borrowed until draw() returns), keeping the instance storage.
  void begin(const RenderModel& model);
  // Adds an instance: where it stands and every skin's palette back to back in the model's skin
  // order (what sinew bench's characters and scene::SkeletalMeshComponent hold). Both must be
  // affine (bottom row 0 0 0 1; it is not sent). False, and
  // nothing added, when `palettes` is not exactly the model's skins' joints in size.
  bool add(const glm::mat4& world_from_model, std::span<const glm::mat4> palettes);
  std::size_t instance_count() const;
  // Draws every instance into the bound framebuffer (depth tested; viewport and clearing are the
  // caller's, e.g. Renderer::begin_frame).
  void draw(const glm::mat4& clip_from_world);

  const CrowdStats& stats() const;

 private:
  struct State;
  explicit CrowdRenderer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace sinew::render
