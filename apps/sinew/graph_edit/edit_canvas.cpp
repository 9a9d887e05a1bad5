// The canvas: layout (once per document revision), drawing what is visible, and the mouse's edits.
#include "edit_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

namespace sinew::cli {
namespace {

using editor::Document;
using editor::kGraph;
using editor::NodeId;
using editor::Slot;

constexpr float kWidth = 200.0f, kTitle = 22.0f, kRow = 18.0f, kPin = 5.0f;
constexpr float kColumn = 240.0f, kGap = 16.0f;

ImVec2 add(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 scale(ImVec2 a, float s) { return {a.x * s, a.y * s}; }
bool inside(ImVec2 p, ImVec2 lo, ImVec2 hi) { return p.x >= lo.x && p.y >= lo.y && p.x <= hi.x && p.y <= hi.y; }
bool overlaps(ImVec2 lo, ImVec2 hi, ImVec2 view_lo, ImVec2 view_hi) {
  return hi.x >= view_lo.x && hi.y >= view_lo.y && lo.x <= view_hi.x && lo.y <= view_hi.y;
}

std::string motion_label(const Document& doc, const Slot& s) {
  const auto m = doc.motion(s);
  if (!m) return "(empty)";
  return std::string(graph::node_kind_key(m->kind)) + " " + m->name;
}

}  // namespace

void EditCanvas::place_new(NodeId id) { pending_place_ = ImVec2(static_cast<float>(id), 0.0f); }

void EditCanvas::layout(const Document& doc) {
  boxes_.clear();
  box_of_.clear();
  std::map<std::pair<graph::NodeKind, std::string>, NodeId> by_name;
  const auto nodes = doc.nodes();
  for (NodeId id : nodes) by_name.emplace(std::make_pair(doc.kind(id), doc.name(id)), id);
  auto add_box = [&](NodeId id) {
    Box box;
    box.id = id;
    box.title = id == kGraph ? std::string("output") : std::string(graph::node_kind_label(doc.kind(id))) + ": " + doc.name(id);
    const bool machine = id != kGraph && doc.kind(id) == graph::NodeKind::kMachine;
    for (const Slot& s : doc.slots(id)) {
      Row row;
      row.slot = s;
      const auto m = doc.motion(s);
      row.filled = m.has_value();
      if (m && m->kind != graph::NodeKind::kClip) {
        const auto it = by_name.find({m->kind, m->name});
        if (it != by_name.end()) row.target = it->second;
      }
      const editor::json* state = machine ? &doc.entry(id)[editor::json::json_pointer(s.pointer)] : nullptr;
      if (id == kGraph) {
        row.label = "root: " + motion_label(doc, s);
      } else if (state != nullptr && state->is_object() && state->contains("name") && (*state)["name"].is_string()) {
        row.state = (*state)["name"].get<std::string>();
        row.label = row.state + ": " + motion_label(doc, s);
      } else {
        row.label = (s.pointer.empty() ? std::string("clip") : s.pointer.substr(1)) + ": " + motion_label(doc, s);
      }
      box.rows.push_back(std::move(row));
    }
    box.size = {kWidth, kTitle + kRow * static_cast<float>(std::max<std::size_t>(1, box.rows.size())) + 4.0f};
    box_of_[id] = boxes_.size();
    boxes_.push_back(std::move(box));
  };
  add_box(kGraph);
  for (NodeId id : nodes) add_box(id);
  // The saved positions (the document's "editor" object): when they changed (a move, its undo, a
  // rename, a reload) they replace the canvas's, and the boxes without one are laid out anew.
  const editor::json& data = doc.data();
  const editor::json saved = data.contains("editor") && data["editor"].is_object() && data["editor"].contains("positions")
                                 ? data["editor"]["positions"]
                                 : editor::json();
  if (saved != saved_positions_) {
    saved_positions_ = saved;
    position_.clear();
    for (const Box& box : boxes_) {
      if (const auto at = doc.position(box.id)) position_[box.id] = {static_cast<float>(at->x), static_cast<float>(at->y)};
    }
  }
  auto_place(doc);
  ++stats_.layouts;
}

void EditCanvas::auto_place(const Document& doc) {
  if (position_.count(kGraph) == 0) position_[kGraph] = {0.0f, 0.0f};
  for (auto it = position_.begin(); it != position_.end();) it = it->first != kGraph && !doc.exists(it->first) ? position_.erase(it) : std::next(it);
  // Depth from the output, breadth first: consumers left, what they play to the right.
  std::map<NodeId, int> depth;
  std::deque<NodeId> queue{kGraph};
  depth[kGraph] = 0;
  while (!queue.empty()) {
    const NodeId n = queue.front();
    queue.pop_front();
    for (const Row& row : boxes_[box_of_.at(n)].rows) {
      if (row.target != kGraph && depth.count(row.target) == 0) {
        depth[row.target] = depth[n] + 1;
        queue.push_back(row.target);
      }
    }
  }
  std::map<int, float> column_y;
  for (const auto& [id, p] : position_) {
    if (id == kGraph) continue;
    const int column = static_cast<int>(std::lround(p.x / kColumn));
    column_y[column] = std::max(column_y[column], p.y + boxes_[box_of_.at(id)].size.y + kGap);
  }
  for (const Box& box : boxes_) {
    if (position_.count(box.id) != 0) continue;
    int column = depth.count(box.id) != 0 ? depth[box.id] : 1;
    if (pending_place_ && static_cast<NodeId>(pending_place_->x) == box.id) {
      column = std::max(1, static_cast<int>(std::lround((-pan_.x / zoom_ + 300.0f) / kColumn)));
      pending_place_.reset();
    }
    position_[box.id] = {kColumn * static_cast<float>(column), column_y[column]};
    column_y[column] += box.size.y + kGap;
  }
}

std::optional<ImVec2> EditCanvas::node_screen_position(NodeId id) const {
  auto it = box_of_.find(id);
  if (it == box_of_.end()) return std::nullopt;
  return boxes_[it->second].lo;
}

void EditCanvas::draw(Document& doc, const std::optional<editor::Issue>& issue, const std::map<NodeId, std::string>& live_state) {
  if (built_revision_ != doc.revision()) {
    layout(doc);
    built_revision_ = doc.revision();
  }
  for (auto it = selection_.begin(); it != selection_.end();) it = doc.exists(*it) ? std::next(it) : selection_.erase(it);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 100.0f);
  size.y = std::max(size.y, 100.0f);
  ImGui::InvisibleButton("canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 view_hi = add(origin, size);
  dl->PushClipRect(origin, view_hi, true);
  dl->AddRectFilled(origin, view_hi, IM_COL32(24, 26, 30, 255));
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;

  // Zoom about the mouse, pan with the middle button or Alt+left.
  if (hovered && io.KeyCtrl && io.MouseWheel != 0.0f) {
    const float next = std::clamp(zoom_ * std::pow(1.15f, io.MouseWheel), 0.3f, 3.0f);
    const ImVec2 at{(mouse.x - origin.x - pan_.x) / zoom_, (mouse.y - origin.y - pan_.y) / zoom_};
    pan_ = {mouse.x - origin.x - at.x * next, mouse.y - origin.y - at.y * next};
    zoom_ = next;
  }
  if (hovered && (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) || (io.KeyAlt && ImGui::IsMouseDragging(ImGuiMouseButton_Left)))) {
    pan_ = add(pan_, io.MouseDelta);
  }
  auto to_screen = [&](ImVec2 p) { return add(add(origin, pan_), scale(p, zoom_)); };
  auto pin_at = [&](const Box& box, std::size_t r) { return ImVec2{box.hi.x, box.lo.y + (kTitle + kRow * (static_cast<float>(r) + 0.5f)) * zoom_}; };

  // Where every box is this frame (a multiply-add each).
  for (Box& box : boxes_) {
    box.lo = to_screen(position_[box.id]);
    box.hi = add(box.lo, scale(box.size, zoom_));
  }
  stats_.boxes = boxes_.size();
  stats_.boxes_drawn = stats_.wires = stats_.wires_drawn = 0;
  // Wires: from a filled pin to the left edge of the box it plays; drawn when the curve's control
  // box (which holds the curve) crosses the view.
  for (const Box& box : boxes_) {
    for (std::size_t r = 0; r < box.rows.size(); ++r) {
      const NodeId t = box.rows[r].target;
      if (t == kGraph) continue;
      ++stats_.wires;
      const Box& to_box = boxes_[box_of_.at(t)];
      const ImVec2 from = pin_at(box, r);
      const ImVec2 to{to_box.lo.x, to_box.lo.y + kTitle * 0.5f * zoom_};
      const float dx = std::max(40.0f, std::fabs(to.x - from.x) * 0.5f);
      const ImVec2 lo{std::min(from.x, to.x - dx), std::min(from.y, to.y)}, hi{std::max(from.x + dx, to.x), std::max(from.y, to.y)};
      if (!overlaps(lo, hi, origin, view_hi)) continue;
      ++stats_.wires_drawn;
      dl->AddBezierCubic(from, {from.x + dx, from.y}, {to.x - dx, to.y}, to, IM_COL32(200, 200, 120, 255), 2.0f);
    }
  }
  for (const Box& box : boxes_) {
    const auto [lo, hi] = std::pair{box.lo, box.hi};
    if (!overlaps(lo, hi, origin, view_hi)) continue;  // off the canvas
    ++stats_.boxes_drawn;
    const NodeId id = box.id;
    const bool selected = selection_.count(id) != 0;
    dl->AddRectFilled(lo, hi, id == kGraph ? kEditOutputFill : selected ? kEditSelectedFill : kEditNodeFill, 4.0f);
    const bool bad = issue && issue->node == id && (id != kGraph || !issue->pointer.empty());
    dl->AddRect(lo, hi, bad ? kEditErrorBorder : IM_COL32(120, 130, 150, 255), 4.0f, 0, bad ? 3.0f : 1.0f);
    dl->AddText({lo.x + 6.0f, lo.y + 4.0f}, IM_COL32(240, 240, 240, 255), box.title.c_str());
    const auto live = live_state.find(id);
    for (std::size_t r = 0; r < box.rows.size(); ++r) {
      const Row& row = box.rows[r];
      const float y = lo.y + (kTitle + kRow * static_cast<float>(r)) * zoom_;
      if (y > view_hi.y || y + kRow * zoom_ < origin.y) continue;
      const bool current = live != live_state.end() && !row.state.empty() && row.state == live->second;
      if (current) dl->AddRectFilled({lo.x + 2.0f, y}, {hi.x - 2.0f, y + kRow * zoom_}, IM_COL32(36, 150, 64, 255));
      dl->AddText({lo.x + 8.0f, y + 2.0f}, IM_COL32(210, 215, 225, 255), row.label.c_str());
      dl->AddCircleFilled(pin_at(box, r), kPin * zoom_, row.filled ? IM_COL32(230, 210, 90, 255) : IM_COL32(140, 140, 140, 255));
    }
    if (bad) {
      const std::string text = (issue->field.empty() ? std::string() : issue->field + ": ") + issue->message;
      dl->AddText(nullptr, 0.0f, {lo.x, hi.y + 2.0f}, kEditErrorBorder, text.c_str(), nullptr, 360.0f);
    }
  }

  // The mouse.
  auto box_under = [&](ImVec2 p) -> std::optional<NodeId> {
    for (auto it = boxes_.rbegin(); it != boxes_.rend(); ++it) {
      if (inside(p, it->lo, it->hi)) return it->id;
    }
    return std::nullopt;
  };
  auto pin_under = [&](ImVec2 p) -> std::optional<PinHit> {
    for (const Box& box : boxes_) {
      if (p.x < box.hi.x - 8.0f || p.x > box.hi.x + 8.0f || p.y < box.lo.y - 8.0f || p.y > box.hi.y + 8.0f) continue;
      for (std::size_t r = 0; r < box.rows.size(); ++r) {
        const ImVec2 at = pin_at(box, r);
        if (std::fabs(p.x - at.x) <= 8.0f && std::fabs(p.y - at.y) <= 8.0f) return PinHit{box.rows[r].slot, at};
      }
    }
    return std::nullopt;
  };
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyAlt) {
    if (auto pin = pin_under(mouse)) {
      dragging_wire_ = pin;
    } else if (auto id = box_under(mouse)) {
      if (!io.KeyCtrl && selection_.count(*id) == 0) selection_.clear();
      if (*id != kGraph) selection_.insert(*id);
      dragging_nodes_ = true;
      moved_nodes_ = false;
    } else {
      if (!io.KeyCtrl) selection_.clear();
      box_start_ = mouse;
    }
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    if (auto pin = pin_under(mouse)) {
      if (auto error = doc.disconnect(pin->slot)) message_ = error->message;
    }
  }
  if (dragging_nodes_ && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    for (NodeId id : selection_) position_[id] = add(position_[id], scale(io.MouseDelta, 1.0f / zoom_));
    moved_nodes_ = moved_nodes_ || io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f;
  }
  if (dragging_wire_) dl->AddLine(dragging_wire_->at, mouse, IM_COL32(255, 230, 120, 255), 2.0f);
  if (box_start_) {
    dl->AddRect(*box_start_, mouse, IM_COL32(150, 180, 255, 255));
    dl->AddRectFilled(*box_start_, mouse, IM_COL32(150, 180, 255, 40));
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    if (dragging_wire_) {
      if (auto id = box_under(mouse); id && *id != kGraph) {
        const auto error = doc.connect(dragging_wire_->slot, {doc.kind(*id), doc.name(*id)});
        message_ = error ? error->message : "connected to " + doc.name(*id);
      }
    }
    if (box_start_) {
      const ImVec2 lo{std::min(box_start_->x, mouse.x), std::min(box_start_->y, mouse.y)};
      const ImVec2 hi{std::max(box_start_->x, mouse.x), std::max(box_start_->y, mouse.y)};
      for (const Box& box : boxes_) {
        if (box.id != kGraph && inside(box.lo, lo, hi) && inside(box.hi, lo, hi)) selection_.insert(box.id);
      }
    }
    if (dragging_nodes_ && moved_nodes_) {
      // A move is one step: every box's position is saved with the file (undo puts them back).
      std::vector<std::pair<NodeId, editor::Position>> all;
      for (const Box& box : boxes_) {
        const ImVec2 at = position_[box.id];
        all.push_back({box.id, {static_cast<double>(at.x), static_cast<double>(at.y)}});
      }
      if (auto error = doc.set_positions(all)) message_ = error->message;
    }
    dragging_wire_.reset();
    dragging_nodes_ = false;
    moved_nodes_ = false;
    box_start_.reset();
  }
  dl->PopClipRect();
}

}  // namespace sinew::cli
