#include "sinew/render/offscreen_target.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace sinew::render {
namespace {

GlObject make_renderbuffer(GLenum format, int width_px, int height_px, int samples) {
  GlObject buffer = GlObject::generate(GlKind::kRenderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, buffer.get());
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width_px, height_px);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, width_px, height_px);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return buffer;
}

}  // namespace

Result<OffscreenTarget> OffscreenTarget::create(int width_px, int height_px, int samples) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width_px <= 0 || height_px <= 0 || width_px > max_size || height_px > max_size) {
    return Error{"offscreen size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                 " is outside 1.." + std::to_string(max_size)};
  }
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  OffscreenTarget target;
  target.width_px_ = width_px;
  target.height_px_ = height_px;
  target.samples_ = std::clamp(samples, 1, std::max(max_samples, 1));
  target.color_buffer_ = make_renderbuffer(GL_RGBA8, width_px, height_px, target.samples_);
  target.depth_buffer_ = make_renderbuffer(GL_DEPTH_COMPONENT24, width_px, height_px, target.samples_);
  target.draw_framebuffer_ = GlObject::generate(GlKind::kFramebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, target.draw_framebuffer_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target.color_buffer_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target.depth_buffer_.get());
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Error{"the offscreen framebuffer is incomplete"};
  }
  if (target.samples_ > 1) {
    target.resolve_color_buffer_ = make_renderbuffer(GL_RGBA8, width_px, height_px, 1);
    target.resolve_framebuffer_ = GlObject::generate(GlKind::kFramebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, target.resolve_framebuffer_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              target.resolve_color_buffer_.get());
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return Error{"the offscreen resolve framebuffer is incomplete"};
    }
  }
  target.bind();
  return target;
}

void OffscreenTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_.get());
}

Image OffscreenTarget::read_pixels() const {
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_framebuffer_.get());
    glBlitFramebuffer(0, 0, width_px_, height_px_, 0, 0, width_px_, height_px_,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_framebuffer_.get());
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer_.get());
  }
  Image image = read_framebuffer_pixels(width_px_, height_px_);
  bind();
  return image;
}

void OffscreenTarget::blit_to(unsigned int draw_framebuffer, int width_px, int height_px) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_framebuffer);
  glBlitFramebuffer(0, 0, width_px_, height_px_, 0, 0, width_px, height_px, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
}

Image read_framebuffer_pixels(int width_px, int height_px) {
  Image image;
  image.width = width_px;
  image.height = height_px;
  const std::size_t row_bytes = static_cast<std::size_t>(width_px) * 4;
  std::vector<std::uint8_t> bottom_up(row_bytes * static_cast<std::size_t>(height_px));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_px, height_px, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  image.rgba8.resize(bottom_up.size());
  for (int y = 0; y < height_px; ++y) {
    std::memcpy(image.rgba8.data() + static_cast<std::size_t>(y) * row_bytes,
                bottom_up.data() + static_cast<std::size_t>(height_px - 1 - y) * row_bytes, row_bytes);
  }
  return image;
}

}  // namespace sinew::render
