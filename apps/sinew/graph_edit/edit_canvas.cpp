// The canvas: layout, drawing, and the mouse's edits.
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

ImVec2 add(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 scale(ImVec2 a, float s) { return {a.x * s, a.y * s}; }
bool inside(ImVec2 p, ImVec2 lo, ImVec2 hi) { return p.x >= lo.x && p.y >= lo.y && p.x <= hi.x && p.y <= hi.y; }

std::string motion_label(const Document& doc, const Slot& s) {
  const auto m = doc.motion(s);
  if (!m) return "(empty)";
  return std::string(graph::node_kind_key(m->kind)) + " " + m->name;
}

std::string slot_label(const Document& doc, const Slot& s) {
  if (s.node == kGraph) return "root: " + motion_label(doc, s);
  const editor::json* state = nullptr;
  if (doc.kind(s.node) == graph::NodeKind::kMachine) {
    const editor::json& e = doc.entry(s.node);
    state = &e[editor::json::json_pointer(s.pointer)];
    if (state->contains("name") && (*state)["name"].is_string()) return (*state)["name"].get<std::string>() + ": " + motion_label(doc, s);
  }
  std::string p = s.pointer.empty() ? "clip" : s.pointer.substr(1);
  return p + ": " + motion_label(doc, s);
}

}  // namespace

ImVec2 EditCanvas::box_size(const Document& doc, NodeId id) const {
  const std::size_t rows = std::max<std::size_t>(1, doc.slots(id).size());
  return {kWidth, kTitle + kRow * static_cast<float>(rows) + 4.0f};
}

NodeId EditCanvas::target(const Document& doc, const Slot& slot) const {
  const auto m = doc.motion(slot);
  if (!m || m->kind == graph::NodeKind::kClip) return kGraph;
  const auto it = by_name_.find({m->kind, m->name});
  return it == by_name_.end() ? kGraph : it->second;
}

void EditCanvas::place_new(NodeId id) { pending_place_ = ImVec2(static_cast<float>(id), 0.0f); }

void EditCanvas::auto_place(const Document& doc) {
  if (position_.count(kGraph) == 0) position_[kGraph] = {0.0f, 0.0f};
  const auto nodes = doc.nodes();
  // Depth from the output, breadth first: consumers left, what they play to the right.
  std::map<NodeId, int> depth;
  std::deque<NodeId> queue{kGraph};
  depth[kGraph] = 0;
  while (!queue.empty()) {
    const NodeId n = queue.front();
    queue.pop_front();
    for (const Slot& s : doc.slots(n)) {
      const NodeId t = target(doc, s);
      if (t != kGraph && depth.count(t) == 0) {
        depth[t] = depth[n] + 1;
        queue.push_back(t);
      }
    }
  }
  std::map<int, float> column_y;
  for (const auto& [id, p] : position_) {
    if (id == kGraph || !doc.exists(id)) continue;
    const int column = static_cast<int>(std::lround(p.x / 240.0f));
    column_y[column] = std::max(column_y[column], p.y + box_size(doc, id).y + 16.0f);
  }
  for (NodeId id : nodes) {
    if (position_.count(id) != 0) continue;
    int column = depth.count(id) != 0 ? depth[id] : 1;
    if (pending_place_ && static_cast<NodeId>(pending_place_->x) == id) {
      column = std::max(1, static_cast<int>(std::lround((-pan_.x / zoom_ + 300.0f) / 240.0f)));
      pending_place_.reset();
    }
    position_[id] = {240.0f * static_cast<float>(column), column_y[column]};
    column_y[column] += box_size(doc, id).y + 16.0f;
  }
}

std::optional<ImVec2> EditCanvas::node_screen_position(NodeId id) const {
  auto it = screen_.find(id);
  if (it == screen_.end()) return std::nullopt;
  return it->second;
}

void EditCanvas::draw(Document& doc, const std::optional<editor::Issue>& issue, const std::map<NodeId, std::string>& live_state) {
  by_name_.clear();
  for (NodeId id : doc.nodes()) by_name_.emplace(std::make_pair(doc.kind(id), doc.name(id)), id);
  auto_place(doc);
  for (auto it = selection_.begin(); it != selection_.end();) it = doc.exists(*it) ? std::next(it) : selection_.erase(it);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 100.0f);
  size.y = std::max(size.y, 100.0f);
  ImGui::InvisibleButton("canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, add(origin, size), true);
  dl->AddRectFilled(origin, add(origin, size), IM_COL32(24, 26, 30, 255));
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

  // Boxes and pins.
  std::vector<NodeId> boxes{kGraph};
  for (NodeId id : doc.nodes()) boxes.push_back(id);
  std::vector<PinHit> pins;
  std::map<NodeId, std::pair<ImVec2, ImVec2>> rects;
  for (NodeId id : boxes) {
    const ImVec2 lo = to_screen(position_[id]);
    const ImVec2 hi = add(lo, scale(box_size(doc, id), zoom_));
    rects[id] = {lo, hi};
    screen_[id] = lo;
    const auto slots = doc.slots(id);
    for (std::size_t r = 0; r < slots.size(); ++r) {
      pins.push_back({slots[r], {hi.x, lo.y + (kTitle + kRow * (static_cast<float>(r) + 0.5f)) * zoom_}});
    }
  }
  // Wires: from a filled pin to the left edge of the box it plays.
  for (const PinHit& pin : pins) {
    const NodeId t = target(doc, pin.slot);
    if (t == kGraph) continue;
    const ImVec2 to{rects[t].first.x, rects[t].first.y + kTitle * 0.5f * zoom_};
    const float dx = std::max(40.0f, std::fabs(to.x - pin.at.x) * 0.5f);
    dl->AddBezierCubic(pin.at, {pin.at.x + dx, pin.at.y}, {to.x - dx, to.y}, to, IM_COL32(200, 200, 120, 255), 2.0f);
  }
  const ImVec2 view_hi = add(origin, size);
  for (NodeId id : boxes) {
    const auto [lo, hi] = rects[id];
    if (hi.x < origin.x || hi.y < origin.y || lo.x > view_hi.x || lo.y > view_hi.y) continue;  // off the canvas
    const bool selected = selection_.count(id) != 0;
    dl->AddRectFilled(lo, hi, id == kGraph ? kEditOutputFill : selected ? kEditSelectedFill : kEditNodeFill, 4.0f);
    const bool bad = issue && issue->node == id && (id != kGraph || !issue->pointer.empty());
    dl->AddRect(lo, hi, bad ? kEditErrorBorder : IM_COL32(120, 130, 150, 255), 4.0f, 0, bad ? 3.0f : 1.0f);
    const std::string title = id == kGraph ? std::string("output") : std::string(graph::node_kind_label(doc.kind(id))) + ": " + doc.name(id);
    dl->AddText({lo.x + 6.0f, lo.y + 4.0f}, IM_COL32(240, 240, 240, 255), title.c_str());
    const auto slots = doc.slots(id);
    const auto live = live_state.find(id);
    for (std::size_t r = 0; r < slots.size(); ++r) {
      const float y = lo.y + (kTitle + kRow * static_cast<float>(r)) * zoom_;
      const std::string label = slot_label(doc, slots[r]);
      const bool current = live != live_state.end() && label.rfind(live->second + ":", 0) == 0;
      if (current) dl->AddRectFilled({lo.x + 2.0f, y}, {hi.x - 2.0f, y + kRow * zoom_}, IM_COL32(36, 150, 64, 255));
      dl->AddText({lo.x + 8.0f, y + 2.0f}, IM_COL32(210, 215, 225, 255), label.c_str());
      const ImVec2 at{hi.x, y + kRow * 0.5f * zoom_};
      dl->AddCircleFilled(at, kPin * zoom_, doc.motion(slots[r]) ? IM_COL32(230, 210, 90, 255) : IM_COL32(140, 140, 140, 255));
    }
    if (bad) {
      const std::string text = (issue->field.empty() ? std::string() : issue->field + ": ") + issue->message;
      dl->AddText(nullptr, 0.0f, {lo.x, hi.y + 2.0f}, kEditErrorBorder, text.c_str(), nullptr, 360.0f);
    }
  }

  // The mouse.
  auto box_under = [&](ImVec2 p) -> std::optional<NodeId> {
    for (auto it = boxes.rbegin(); it != boxes.rend(); ++it) {
      if (inside(p, rects[*it].first, rects[*it].second)) return *it;
    }
    return std::nullopt;
  };
  auto pin_under = [&](ImVec2 p) -> std::optional<PinHit> {
    for (const PinHit& pin : pins) {
      if (std::fabs(p.x - pin.at.x) <= 8.0f && std::fabs(p.y - pin.at.y) <= 8.0f) return pin;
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
      for (NodeId id : boxes) {
        if (id != kGraph && inside(rects[id].first, lo, hi) && inside(rects[id].second, lo, hi)) selection_.insert(id);
      }
    }
    dragging_wire_.reset();
    dragging_nodes_ = false;
    box_start_.reset();
  }
  dl->PopClipRect();
}

}  // namespace sinew::cli
