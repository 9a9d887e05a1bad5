// The editable node diagram of `sinew edit` (docs/editor.md, "The canvas"): one box per node of
// the document and one for the graph's output, a row per input slot with a pin, wires from each
// filled pin to the node it plays. Drag a box to move it (the selection with it), drag from a pin
// and drop on a box to connect, right-click a pin to disconnect, drag on the background to select
// with a box, middle-drag (or Alt+drag) to pan, Ctrl+wheel to zoom. Moving boxes is one undo step
// that saves every box's position in the document (Document::set_positions); boxes without a
// saved position are laid out by depth from the output.
//
// Drawing costs what is visible: the boxes' titles, rows, labels and wires' ends are laid out once
// per document revision (not per frame), and a frame draws only the boxes and wires that cross
// the visible canvas (docs/editor.md, "Drawing").
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <imgui.h>

#include "sinew/editor/document.hpp"
#include "sinew/editor/validation.hpp"

namespace sinew::cli {

// Box fill colours (RGB), also what the screenshot test looks for.
inline constexpr ImU32 kEditNodeFill = IM_COL32(44, 70, 120, 255);
inline constexpr ImU32 kEditSelectedFill = IM_COL32(70, 110, 190, 255);
inline constexpr ImU32 kEditOutputFill = IM_COL32(40, 110, 70, 255);
inline constexpr ImU32 kEditErrorBorder = IM_COL32(235, 60, 60, 255);

// What the last draw did: the boxes and wires there are, those drawn (crossing the visible
// canvas), and how many times the layout was rebuilt (once per document revision).
struct CanvasStats {
  std::size_t boxes = 0, boxes_drawn = 0;
  std::size_t wires = 0, wires_drawn = 0;
  std::size_t layouts = 0;
};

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
  const CanvasStats& stats() const { return stats_; }
  // Forgets the layout cache (a reloaded document starts its revisions over).
  void invalidate() { built_revision_ = kNever; }
  // The view: canvas units to screen pixels are origin + pan + zoom x position.
  void set_view(ImVec2 pan, float zoom) { pan_ = pan, zoom_ = zoom; }

 private:
  struct PinHit {
    editor::Slot slot;
    ImVec2 at;
  };
  // One slot's row of a box, as of the layout's revision.
  struct Row {
    editor::Slot slot;
    std::string label;  // "walk: clip Walking"
    std::string state;  // a machine's state name ("" otherwise), to light the live one
    bool filled = false;
    editor::NodeId target = editor::kGraph;  // the node it plays (kGraph: a clip or nothing)
  };
  struct Box {
    editor::NodeId id = editor::kGraph;
    std::string title;
    ImVec2 size;
    std::vector<Row> rows;
    ImVec2 lo, hi;  // screen pixels, this frame
  };
  static constexpr std::uint64_t kNever = ~std::uint64_t{0};
  // Rebuilds boxes_ from the document (titles, rows, targets, sizes) and places new nodes.
  void layout(const editor::Document& doc);
  void auto_place(const editor::Document& doc);

  std::vector<Box> boxes_;  // the output first, then every node in document order
  std::map<editor::NodeId, std::size_t> box_of_;  // id -> place in boxes_
  std::uint64_t built_revision_ = kNever;
  CanvasStats stats_;
  std::map<editor::NodeId, ImVec2> position_;  // canvas units; kGraph: the output box
  std::set<editor::NodeId> selection_;
  ImVec2 pan_{20.0f, 20.0f};
  float zoom_ = 1.0f;
  std::optional<PinHit> dragging_wire_;
  bool dragging_nodes_ = false;
  bool moved_nodes_ = false;
  editor::json saved_positions_;  // the document's positions as of the last layout
  std::optional<ImVec2> box_start_;
  std::optional<ImVec2> pending_place_;
  std::string message_;
};

}  // namespace sinew::cli
