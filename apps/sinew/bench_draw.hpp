// `sinew bench --draw`: the crowd drawn every frame, headless (EGL, an offscreen target), with
// one instanced draw per submesh (render::CrowdRenderer) or, with --draw-separate, one
// Renderer::draw_model per character. The characters stand on a square grid framed by the camera.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>

#include "blend_character.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::cli {

struct BenchDrawOptions {
  int width_px = 1280;
  int height_px = 720;
  bool separate = false;  // one draw_model per character instead of the instanced crowd
};

struct BenchDrawFrame {
  double ms = 0.0;             // begin_frame to glFinish
  std::size_t draw_calls = 0;  // GL draw calls of the frame
};

class BenchDraw {
 public:
  // Makes the headless context, the target and the GPU copy of `asset`, and lays out `count`
  // characters whose clip is `clip` (for the grid spacing: its animated bounds).
  static Result<std::unique_ptr<BenchDraw>> create(const Asset& asset, const Clip& clip, std::size_t count,
                                                    const BenchDrawOptions& options);
  ~BenchDraw();
  // Draws every character's palettes of this frame and waits for the GPU (glFinish).
  template <class ClipT>
  BenchDrawFrame draw(std::span<const BasicBlendCharacter<ClipT>> characters) {
    return draw(characters.size(), [characters](std::size_t i) { return characters[i].palettes(); });
  }
  // The same for `count` characters, the palettes of character i (every skin's, back to back) from `palettes_of`.
  BenchDrawFrame draw(std::size_t count, const std::function<std::span<const glm::mat4>(std::size_t)>& palettes_of);
  std::string renderer_name() const;  // GL_RENDERER

 private:
  struct State;
  explicit BenchDraw(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace sinew::cli
