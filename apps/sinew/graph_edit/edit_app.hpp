// `sinew edit`'s driver for the viewer: the live graph plays the character, the editor window
// (canvas, palette, properties, parameters, legend) edits the document, the keyboard shortcuts,
// autosave and the check for changes on disk.
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "edit_canvas.hpp"
#include "edit_session.hpp"
#include "sinew/render/viewer.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::cli {

class EditorApp {
 public:
  explicit EditorApp(std::unique_ptr<EditSession> session) : session_(std::move(session)) {}

  void update(const render::ViewerFrame& frame, std::span<Transform> local, glm::mat4& world_from_model);
  void windows();
  float width_px() const { return width_px_; }
  EditSession& session() { return *session_; }
  EditCanvas& canvas() { return canvas_; }
  // The last thing the editor said (saved, an operation's error, ...).
  const std::string& status() const { return status_; }
  // Per frame, in milliseconds: the time windows() took (building the editor's widgets and draw
  // lists on the CPU) and the time between two update() calls (the whole frame, rendering in).
  void record_times(bool on) { record_times_ = on; }
  const std::vector<double>& window_ms() const { return window_ms_; }
  const std::vector<double>& frame_ms() const { return frame_ms_; }

 private:
  void shortcuts();
  void draw_windows(std::chrono::steady_clock::time_point now);

  std::unique_ptr<EditSession> session_;
  EditCanvas canvas_;
  editor::Clipboard clipboard_;
  std::string status_;
  float width_px_ = 900.0f;
  bool disk_changed_ = false;
  std::chrono::steady_clock::time_point last_disk_check_{};
  std::chrono::steady_clock::time_point last_update_{};
  bool record_times_ = false;
  std::vector<double> window_ms_, frame_ms_;
};

}  // namespace sinew::cli

namespace sinew::cli {

// Opens `file` in the editor inside the viewer (`sinew edit`, `sinew view --edit`); `new_asset`
// is the asset of a file that does not exist yet. Prints what it did; returns the exit code.
int run_graph_edit(const std::string& file, const std::string& new_asset, const render::ViewerOptions& options);

}  // namespace sinew::cli
