// FrameWriter: rendered frames to a PNG, a numbered PNG sequence in a folder, or a GIF/MP4 encoded
// by an ffmpeg child process fed raw RGBA frames through a pipe.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::render {

enum class FrameFormat : std::uint8_t { kPng, kPngSequence, kGif, kMp4 };

// By the path: ".png" one picture, ".gif", ".mp4", and anything else (no extension, a trailing
// slash or an existing folder) a folder of frame_0000.png ...
FrameFormat frame_format_for(const std::filesystem::path& out);

class FrameWriter {
 public:
  // Checks that ffmpeg can be started for GIF/MP4 and creates the folder for a sequence.
  // MP4 needs even sizes (H.264 4:2:0).
  static Result<FrameWriter> open(const std::filesystem::path& out, FrameFormat format,
                                  int width_px, int height_px, double fps);
  FrameWriter(FrameWriter&& other) noexcept;
  FrameWriter& operator=(FrameWriter&&) = delete;
  ~FrameWriter();

  // Frames must be width x height. kPng takes exactly one.
  [[nodiscard]] std::optional<Error> write(const Image& frame);
  // Waits for ffmpeg; an error when it failed. Call once after the last frame.
  [[nodiscard]] std::optional<Error> finish();

 private:
  FrameWriter() = default;
  std::filesystem::path out_;
  FrameFormat format_ = FrameFormat::kPng;
  int width_px_ = 0;
  int height_px_ = 0;
  int frames_written_ = 0;
  std::FILE* ffmpeg_ = nullptr;
};

}  // namespace sinew::render
