#include "sinew/render/frame_writer.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>
#include <utility>

#include "sinew/render/image_file.hpp"

namespace sinew::render {
namespace {

// 'text' for /bin/sh, single quotes inside escaped.
std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

std::string ffmpeg_command(const std::filesystem::path& out, FrameFormat format, int width_px,
                           int height_px, double fps) {
  std::string command = "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                        std::to_string(width_px) + "x" + std::to_string(height_px) +
                        " -framerate " + std::to_string(fps) + " -i - ";
  if (format == FrameFormat::kGif) {
    // One palette for the whole clip, no dithering, looping: an ordered dither speckled the flat
    // shading of untextured meshes (the PAB biped's grey on a light ground), and error diffusion
    // crawls from frame to frame; 256 colours of one clip's palette leave no visible bands.
    command += "-filter_complex \"split[a][b];[a]palettegen=stats_mode=full[p];"
               "[b][p]paletteuse=dither=none\" -loop 0 ";
  } else {
    command += "-c:v libx264 -pix_fmt yuv420p -crf 18 -movflags +faststart ";
  }
  return command + shell_quoted(out.string());
}

}  // namespace

FrameFormat frame_format_for(const std::filesystem::path& out) {
  const std::string extension = out.extension().string();
  if (extension == ".png" || extension == ".PNG") return FrameFormat::kPng;
  if (extension == ".gif" || extension == ".GIF") return FrameFormat::kGif;
  if (extension == ".mp4" || extension == ".MP4") return FrameFormat::kMp4;
  return FrameFormat::kPngSequence;
}

Result<FrameWriter> FrameWriter::open(const std::filesystem::path& out, FrameFormat format,
                                      int width_px, int height_px, double fps) {
  FrameWriter writer;
  writer.out_ = out;
  writer.format_ = format;
  writer.width_px_ = width_px;
  writer.height_px_ = height_px;
  if (format == FrameFormat::kPngSequence) {
    std::error_code error;
    std::filesystem::create_directories(out, error);
    if (error) return Error{out.string() + ": cannot create the folder (" + error.message() + ")"};
  } else if (format == FrameFormat::kGif || format == FrameFormat::kMp4) {
    if (format == FrameFormat::kMp4 && (width_px % 2 != 0 || height_px % 2 != 0)) {
      return Error{out.string() + ": MP4 (H.264 4:2:0) needs an even width and height"};
    }
    if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
      return Error{out.string() + ": GIF and MP4 output needs ffmpeg on the PATH"};
    }
    // A dead ffmpeg must show up as a write error, not kill this process.
    std::signal(SIGPIPE, SIG_IGN);
    writer.ffmpeg_ = popen(ffmpeg_command(out, format, width_px, height_px, fps).c_str(), "w");
    if (writer.ffmpeg_ == nullptr) return Error{out.string() + ": cannot start ffmpeg"};
  }
  return writer;
}

FrameWriter::FrameWriter(FrameWriter&& other) noexcept
    : out_(std::move(other.out_)),
      format_(other.format_),
      width_px_(other.width_px_),
      height_px_(other.height_px_),
      frames_written_(other.frames_written_),
      ffmpeg_(std::exchange(other.ffmpeg_, nullptr)) {}

FrameWriter::~FrameWriter() {
  if (ffmpeg_ != nullptr) pclose(ffmpeg_);
}

std::optional<Error> FrameWriter::write(const Image& frame) {
  if (frame.width != width_px_ || frame.height != height_px_) {
    return Error{out_.string() + ": frame size differs from the output size"};
  }
  switch (format_) {
    case FrameFormat::kPng:
      if (frames_written_ > 0) return Error{out_.string() + ": a PNG holds one frame"};
      ++frames_written_;
      return write_png(out_, frame);
    case FrameFormat::kPngSequence: {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%04d.png", frames_written_++);
      return write_png(out_ / name, frame);
    }
    case FrameFormat::kGif:
    case FrameFormat::kMp4:
      if (ffmpeg_ == nullptr) return Error{out_.string() + ": ffmpeg has already finished"};
      if (std::fwrite(frame.rgba8.data(), 1, frame.rgba8.size(), ffmpeg_) != frame.rgba8.size()) {
        return Error{out_.string() + ": ffmpeg stopped taking frames"};
      }
      ++frames_written_;
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<Error> FrameWriter::finish() {
  if (frames_written_ == 0) return Error{out_.string() + ": no frames were written"};
  if (ffmpeg_ == nullptr) return std::nullopt;
  const int status = pclose(std::exchange(ffmpeg_, nullptr));
  if (status != 0) return Error{out_.string() + ": ffmpeg failed (status " + std::to_string(status) + ")"};
  return std::nullopt;
}

}  // namespace sinew::render
