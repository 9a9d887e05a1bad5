// OffscreenTarget: a multisampled framebuffer to draw into without a window, read back as an Image.
#pragma once

#include "sinew/render/gl_object.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::render {

class OffscreenTarget {
 public:
  // RGBA8 colour and 24-bit depth, `samples` per pixel (clamped to GL_MAX_SAMPLES; 1 = none).
  static Result<OffscreenTarget> create(int width_px, int height_px, int samples = 4);

  int width() const { return width_px_; }
  int height() const { return height_px_; }
  // Binds the framebuffer for drawing.
  void bind() const;
  // Resolves the samples and reads the pixels, rows top to bottom. Leaves this target bound.
  Image read_pixels() const;
  // Resolves into the same-sized region of `draw_framebuffer` (0 = a window's back buffer).
  void blit_to(unsigned int draw_framebuffer, int width_px, int height_px) const;

 private:
  int width_px_ = 0;
  int height_px_ = 0;
  int samples_ = 1;
  GlObject draw_framebuffer_;
  GlObject color_buffer_;
  GlObject depth_buffer_;
  GlObject resolve_framebuffer_;  // single-sampled copy for reading (when samples_ > 1)
  GlObject resolve_color_buffer_;
};

// Reads the bound read framebuffer's [0,w)x[0,h) (e.g. a window's back buffer), rows top to
// bottom.
Image read_framebuffer_pixels(int width_px, int height_px);

}  // namespace sinew::render
