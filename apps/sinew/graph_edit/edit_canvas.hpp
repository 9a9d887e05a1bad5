// The editable node diagram of `sinew edit` (docs/editor.md, "The canvas"): one box per node of
// the document and one for the graph's output, a row per input slot with a pin, wires from each
// filled pin to the node it plays. Drag a box to move it (the selection with it), drag from a pin
// and drop on a box to connect, right-click a pin to disconnect, drag on the background to select
// with a box, middle-drag (or Alt+drag) to pan, Ctrl+wheel to zoom. Positions are the editor's
// own (not saved in the graph file).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>

#include <imgui.h>

#include "sinew/editor/document.hpp"
#include "sinew/editor/validation.hpp"

namespace sinew::cli {

// Box fill colours (RGB), also what the screenshot test looks for.
inline constexpr ImU32 kEditNodeFill = IM_COL32(44, 70, 120, 255);
inline constexpr ImU32 kEditSelectedFill = IM_COL32(70, 110, 190, 255);
inline constexpr ImU32 kEditOutputFill = IM_COL32(40, 110, 70, 255);
inline constexpr ImU32 kEditErrorBorder = IM_COL32(235, 60, 60, 255);

class EditCanvas {
 public:
  // Draws into the current window, filling its remaining space; edits `doc` through operations.
  // `live_state`: the name of the state each machine is in (by node id), shown filled.
  void draw(editor::Document& doc, const std::optional<editor::Issue>& issue, const std::map<editor::NodeId, std::string>& live_state);

  std::set<editor::NodeId>& selection() { return selection_; }
  // Where a node's box is, in screen pixels, as of the last draw (for tests and scripts).
  std::optional<ImVec2> node_screen_position(editor::NodeId id) const;
  // Places a node near the view's centre (a node made from the palette).
  void place_new(editor::NodeId id);
  const std::string& message() const { return message_; }

 private:
  struct PinHit {
    editor::Slot slot;
    ImVec2 at;
  };
  ImVec2 box_size(const editor::Document& doc, editor::NodeId id) const;
  // The node each slot plays, looked up by name once a frame.
  editor::NodeId target(const editor::Document& doc, const editor::Slot& slot) const;
  void auto_place(const editor::Document& doc);

  std::map<std::pair<graph::NodeKind, std::string>, editor::NodeId> by_name_;
  std::map<editor::NodeId, ImVec2> position_;  // canvas units; kGraph: the output box
  std::map<editor::NodeId, ImVec2> screen_;
  std::set<editor::NodeId> selection_;
  ImVec2 pan_{20.0f, 20.0f};
  float zoom_ = 1.0f;
  std::optional<PinHit> dragging_wire_;
  bool dragging_nodes_ = false;
  std::optional<ImVec2> box_start_;
  std::optional<ImVec2> pending_place_;
  std::string message_;
};

}  // namespace sinew::cli
