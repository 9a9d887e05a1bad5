// The property panel of the selected node (edit_panels.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include <imgui.h>

#include "blend_space_plot.hpp"
#include "edit_panels.hpp"
#include "mask_editor.hpp"
#include "sinew/editor/kind_schema.hpp"

namespace sinew::cli {

using editor::json;
using editor::kGraph;
using editor::NodeId;
using editor::Slot;
using graph::NodeKind;

namespace {

void report(PanelContext& c, const editor::Status& s) {
  if (s) c.message = s->message;
}

std::string str(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// A slot: what it plays, a clip picker, a node picker and a disconnect button.
void slot_row(PanelContext& c, const Slot& slot, const std::string& label) {
  ImGui::PushID(slot.pointer.c_str());
  const auto m = c.doc.motion(slot);
  const std::string now = m ? std::string(graph::node_kind_key(m->kind)) + " " + m->name : "(empty)";
  ImGui::Text("%s: %s", label.c_str(), now.c_str());
  ImGui::SameLine();
  std::string typed;  // a clip by name (Enter)
  if (text_field("##clip name", "", typed, 70.0f) && !typed.empty()) report(c, c.doc.connect(slot, {NodeKind::kClip, typed}));
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60.0f);
  if (ImGui::BeginCombo("##clip", "clip")) {
    for (const std::string& clip : c.clip_names) {
      if (ImGui::Selectable(clip.c_str())) report(c, c.doc.connect(slot, {NodeKind::kClip, clip}));
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60.0f);
  if (ImGui::BeginCombo("##node", "node")) {
    for (NodeId id : c.doc.nodes()) {
      const std::string item = std::string(graph::node_kind_key(c.doc.kind(id))) + " " + c.doc.name(id);
      if (ImGui::Selectable(item.c_str())) report(c, c.doc.connect(slot, {c.doc.kind(id), c.doc.name(id)}));
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("x")) report(c, c.doc.disconnect(slot));
  ImGui::PopID();
}

// The crossfade's curve, drawn (weight over the fade, docs/graph-format.md "Transitions":
// linear w = x, smoothstep w = 3x^2 - 2x^3); a click switches between them (linear is the
// default, written by removing the key).
bool curve_button(bool smoothstep) {
  const ImVec2 size{26.0f, ImGui::GetFrameHeight()};
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const bool clicked = ImGui::InvisibleButton("##curve", size);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s crossfade (click: %s)", smoothstep ? "smoothstep" : "linear", smoothstep ? "linear" : "smoothstep");
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(lo, {lo.x + size.x, lo.y + size.y}, IM_COL32(30, 32, 38, 255), 2.0f);
  ImVec2 points[9];
  for (int k = 0; k <= 8; ++k) {
    const float x = static_cast<float>(k) / 8.0f;
    const float w = smoothstep ? x * x * (3.0f - 2.0f * x) : x;
    points[k] = {lo.x + 3.0f + x * (size.x - 6.0f), lo.y + size.y - 3.0f - w * (size.y - 6.0f)};
  }
  dl->AddPolyline(points, 9, IM_COL32(230, 210, 90, 255), 0, 1.5f);
  return clicked;
}

void machine_section(PanelContext& c, NodeId id) {
  const json& e = c.doc.entry(id);
  const json states = e.contains("states") && e["states"].is_array() ? e["states"] : json::array();
  ImGui::TextUnformatted("States");
  for (std::size_t i = 0; i < states.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    const std::string name = states[i].contains("name") ? str(states[i]["name"]) : "";
    std::string typed;
    if (text_field("##state", name, typed, 90.0f)) report(c, c.doc.rename_state(id, name, typed));
    ImGui::SameLine();
    slot_row(c, {id, "/states/" + std::to_string(i)}, "plays");
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) report(c, c.doc.remove_state(id, name));
    ImGui::PopID();
  }
  std::string added;
  if (text_field("new state (Enter)", "", added, 120.0f) && !added.empty()) report(c, c.doc.add_state(id, added, std::nullopt));
  const std::string initial = e.contains("initial") ? str(e["initial"]) : "(first)";
  ImGui::SetNextItemWidth(120.0f);
  if (ImGui::BeginCombo("initial", initial.c_str())) {
    for (const json& s : states) {
      if (s.contains("name") && ImGui::Selectable(str(s["name"]).c_str())) report(c, c.doc.set_property(id, "/initial", s["name"]));
    }
    ImGui::EndCombo();
  }

  ImGui::TextUnformatted("Transitions (from, to, when, duration s, priority, curve)");
  const json transitions = e.contains("transitions") && e["transitions"].is_array() ? e["transitions"] : json::array();
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    ImGui::PushID(1000 + static_cast<int>(i));
    const json& t = transitions[i];
    const std::string at = "/transitions/" + std::to_string(i);
    std::string typed;
    if (text_field("##from", t.contains("from") ? str(t["from"]) : "", typed, 70.0f)) report(c, c.doc.set_property(id, at + "/from", typed_json(typed)));
    ImGui::SameLine();
    if (text_field("##to", t.contains("to") ? str(t["to"]) : "", typed, 70.0f)) report(c, c.doc.set_property(id, at + "/to", typed));
    ImGui::SameLine();
    if (text_field("##when", t.contains("when") ? str(t["when"]) : "", typed, 140.0f)) report(c, c.doc.set_property(id, at + "/when", typed));
    ImGui::SameLine();
    if (text_field("##duration", t.contains("duration") ? str(t["duration"]) : "0", typed, 40.0f)) report(c, c.doc.set_property(id, at + "/duration", typed_json(typed)));
    ImGui::SameLine();
    if (text_field("##priority", t.contains("priority") ? str(t["priority"]) : "0", typed, 30.0f)) report(c, c.doc.set_property(id, at + "/priority", typed_json(typed)));
    ImGui::SameLine();
    if (curve_button(t.contains("curve") && t["curve"] == "smoothstep")) {
      report(c, t.contains("curve") && t["curve"] == "smoothstep" ? c.doc.remove_property(id, at + "/curve")
                                                                   : c.doc.set_property(id, at + "/curve", "smoothstep"));
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) report(c, c.doc.remove_transition(id, i));
    ImGui::PopID();
  }
  static std::array<char, 64> from{}, to{}, when{};
  ImGui::SetNextItemWidth(70.0f);
  ImGui::InputText("##new from", from.data(), from.size());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70.0f);
  ImGui::InputText("##new to", to.data(), to.size());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140.0f);
  ImGui::InputText("##new when", when.data(), when.size());
  ImGui::SameLine();
  if (ImGui::Button("add transition")) {
    report(c, c.doc.add_transition(id, {{"from", from.data()}, {"to", to.data()}, {"when", when.data()}, {"duration", 0.2}}));
    from[0] = to[0] = when[0] = '\0';
  }
}

// Whether sample `s`'s position is written as numbers (a derived one, "speed", is not dragged).
bool numeric_position(const json& s) {
  if (!s.is_object() || !s.contains("position")) return false;
  const json& p = s["position"];
  return p.is_number() || (p.is_array() && std::all_of(p.begin(), p.end(), [](const json& v) { return v.is_number(); }));
}

// The samples as points over the runtime's triangulation (blend_space_plot.hpp): drag a point to
// move its sample (written on release; the graph is rebuilt and the triangles follow); the cross
// is the live input.
void sample_plot(PanelContext& c, NodeId id, const json& samples) {
  const BlendSpacePlot plot = blend_space_plot(c.doc, id, c.current_binding);
  const bool two_d = plot.two_d;
  const ImVec2 size{220.0f, two_d ? 220.0f : 40.0f};
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("plot", size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(lo, {lo.x + size.x, lo.y + size.y}, IM_COL32(30, 32, 38, 255));
  // The live input (the space's parameters), also inside the plotted range.
  const json& e = c.doc.entry(id);
  std::optional<std::array<double, 2>> input;
  if (c.instance != nullptr && e.contains("parameters") && e["parameters"].is_array()) {
    std::array<double, 2> in{0.0, 0.0};
    for (std::size_t a = 0; a < e["parameters"].size() && a < 2; ++a) {
      if (!e["parameters"][a].is_string()) continue;
      if (auto p = c.instance->definition().find_parameter(e["parameters"][a].get<std::string>())) in[a] = c.instance->param(*p);
    }
    input = in;
  }
  double min_x = 0, max_x = 1, min_y = 0, max_y = 1;
  for (const auto& p : plot.points) min_x = std::min(min_x, p[0]), max_x = std::max(max_x, p[0]), min_y = std::min(min_y, p[1]), max_y = std::max(max_y, p[1]);
  const double px = (max_x - min_x) * 0.1 + 1e-3, py = (max_y - min_y) * 0.1 + 1e-3;
  min_x -= px, max_x += px, min_y -= py, max_y += py;
  auto to_screen = [&](double x, double y) {
    return ImVec2{lo.x + static_cast<float>((x - min_x) / (max_x - min_x)) * size.x,
                  two_d ? lo.y + size.y - static_cast<float>((y - min_y) / (max_y - min_y)) * size.y : lo.y + size.y * 0.5f};
  };
  auto point = [&](std::uint32_t i) { return to_screen(plot.points[i][0], plot.points[i][1]); };
  const ImU32 edge = IM_COL32(110, 140, 190, 255);
  for (const auto& t : plot.triangles) {
    if (t[0] < plot.points.size() && t[1] < plot.points.size() && t[2] < plot.points.size()) dl->AddTriangle(point(t[0]), point(t[1]), point(t[2]), edge, 1.0f);
  }
  for (std::size_t k = 1; k < plot.order.size(); ++k) {
    if (plot.order[k - 1] < plot.points.size() && plot.order[k] < plot.points.size()) dl->AddLine(point(plot.order[k - 1]), point(plot.order[k]), edge, 2.0f);
  }
  static int dragging = -1;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  for (std::size_t i = 0; i < plot.points.size(); ++i) {
    const ImVec2 at = point(static_cast<std::uint32_t>(i));
    dl->AddCircleFilled(at, 5.0f, IM_COL32(230, 210, 90, 255));
    const std::string clip = i < samples.size() && samples[i].contains("clip") ? str(samples[i]["clip"]) : "";
    dl->AddText({at.x + 6.0f, at.y - 6.0f}, IM_COL32(220, 220, 220, 255), clip.c_str());
    if (hovered && ImGui::IsMouseClicked(0) && std::fabs(mouse.x - at.x) < 7 && std::fabs(mouse.y - at.y) < 7 && i < samples.size() &&
        numeric_position(samples[i])) {
      dragging = static_cast<int>(i);
    }
  }
  auto at_mouse = [&] {
    const double x = min_x + static_cast<double>((mouse.x - lo.x) / size.x) * (max_x - min_x);
    const double y = min_y + static_cast<double>((lo.y + size.y - mouse.y) / size.y) * (max_y - min_y);
    return std::array<double, 2>{std::round(x * 100.0) / 100.0, two_d ? std::round(y * 100.0) / 100.0 : 0.0};
  };
  if (dragging >= 0 && static_cast<std::size_t>(dragging) < plot.points.size()) {
    const ImVec2 from = point(static_cast<std::uint32_t>(dragging));
    const ImVec2 to = two_d ? mouse : ImVec2{mouse.x, from.y};
    dl->AddLine(from, to, IM_COL32(255, 230, 120, 160), 1.0f);
    dl->AddCircle(to, 6.0f, IM_COL32(255, 230, 120, 255), 0, 2.0f);
  }
  if (dragging >= 0 && ImGui::IsMouseReleased(0)) {
    const auto p = at_mouse();
    const json position = two_d ? json::array({p[0], p[1]}) : json(p[0]);
    report(c, c.doc.set_property(id, "/samples/" + std::to_string(dragging) + "/position", position));
    dragging = -1;
  }
  if (input) {
    const ImVec2 at = to_screen((*input)[0], (*input)[1]);
    dl->AddLine({at.x - 6, at.y}, {at.x + 6, at.y}, IM_COL32(120, 220, 255, 255), 2.0f);
    dl->AddLine({at.x, at.y - 6}, {at.x, at.y + 6}, IM_COL32(120, 220, 255, 255), 2.0f);
  }
  if (!plot.bound) {
    ImGui::TextDisabled("(the triangulation shows once the graph is valid)");
  } else if (two_d) {
    ImGui::TextDisabled("%zu triangles (the runtime's, built at bind)", plot.triangles.size());
  }
}

void blend_space_section(PanelContext& c, NodeId id) {
  const json& e = c.doc.entry(id);
  const json samples = e.contains("samples") && e["samples"].is_array() ? e["samples"] : json::array();
  const bool two_d = e.contains("parameters") && e["parameters"].is_array() && e["parameters"].size() == 2;
  ImGui::TextUnformatted("Samples (drag a point; the cross is the input)");
  sample_plot(c, id, samples);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ImGui::PushID(2000 + static_cast<int>(i));
    slot_row(c, {id, "/samples/" + std::to_string(i)}, "sample " + std::to_string(i));
    std::string typed;
    if (text_field("position", samples[i].contains("position") ? samples[i]["position"].dump() : "0", typed, 100.0f)) {
      report(c, c.doc.set_property(id, "/samples/" + std::to_string(i) + "/position", typed_json(typed)));
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) report(c, c.doc.remove_sample(id, i));
    ImGui::PopID();
  }
  if (ImGui::Button("add sample") && !c.clip_names.empty()) {
    report(c, c.doc.add_sample(id, c.clip_names.front(), two_d ? json::array({0.0, 0.0}) : json(0.0)));
  }
}

void layer_section(PanelContext& c, NodeId id) {
  const json& e = c.doc.entry(id);
  const json layers = e.contains("layers") && e["layers"].is_array() ? e["layers"] : json::array();
  for (std::size_t i = 0; i < layers.size(); ++i) {
    ImGui::PushID(3000 + static_cast<int>(i));
    const std::string at = "/layers/" + std::to_string(i);
    slot_row(c, {id, at + "/motion"}, "layer " + std::to_string(i));
    std::string typed;
    if (text_field("weight", layers[i].contains("weight") ? str(layers[i]["weight"]) : "1", typed, 80.0f)) report(c, c.doc.set_property(id, at + "/weight", typed_json(typed)));
    ImGui::SameLine();
    if (text_field("mask", layers[i].contains("mask") ? str(layers[i]["mask"]) : "", typed, 80.0f)) report(c, c.doc.set_property(id, at + "/mask", typed_json(typed)));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(60.0f);
    if (ImGui::BeginCombo("##masks", "masks")) {  // a named mask, or an inline one to edit here
      const json& data = c.doc.data();
      if (data.contains("masks") && data["masks"].is_array()) {
        for (const json& m : data["masks"]) {
          if (m.is_object() && m.contains("name") && m["name"].is_string() && ImGui::Selectable(str(m["name"]).c_str())) {
            report(c, c.doc.set_property(id, at + "/mask", m["name"]));
          }
        }
      }
      if (ImGui::Selectable("(inline)") && c.skeleton != nullptr && !c.skeleton->roots().empty()) {
        report(c, c.doc.set_property(id, at + "/mask", json{{"branch", c.skeleton->names()[c.skeleton->roots()[0]]}}));
      }
      if (ImGui::Selectable("(none)")) report(c, c.doc.remove_property(id, at + "/mask"));
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) report(c, c.doc.remove_layer(id, i));
    if (layers[i].contains("mask") && layers[i]["mask"].is_object() && ImGui::TreeNode("inline mask")) {
      mask_editor(c, id, at + "/mask", "/layers/" + std::to_string(c.doc.index(id)) + at + "/mask");
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (ImGui::Button("add layer") && !c.clip_names.empty()) report(c, c.doc.add_layer(id, {NodeKind::kClip, c.clip_names.front()}, json::object()));
}

}  // namespace

void draw_properties(PanelContext& c, NodeId id) {
  if (!c.doc.exists(id)) {
    slot_row(c, Slot{}, "root");
    ImGui::TextDisabled("Select a node to edit it.");
    return;
  }
  const NodeKind kind = c.doc.kind(id);
  ImGui::Text("%s (id %u)", graph::node_kind_label(kind), id);
  std::string typed;
  if (text_field("name", c.doc.name(id), typed, 160.0f)) report(c, c.doc.rename_node(id, typed));
  const editor::KindSchema& schema = editor::kind_schema(kind);
  for (const std::string& p : schema.fixed_slots) slot_row(c, {id, p}, p.empty() ? "clip" : p.substr(1));
  if (kind == NodeKind::kMachine) machine_section(c, id);
  if (kind == NodeKind::kBlendSpace) blend_space_section(c, id);
  if (kind == NodeKind::kLayer) layer_section(c, id);
  // Every other key, as JSON.
  ImGui::Separator();
  const json entry = c.doc.entry(id);
  for (const auto& [key, value] : entry.items()) {
    if (key == "name" || key == schema.list_key || key == "transitions") continue;
    if (std::find(schema.fixed_slots.begin(), schema.fixed_slots.end(), "/" + key) != schema.fixed_slots.end()) continue;
    if (kind == NodeKind::kAdditive && (key == "clip" || key == "mode" || key == "speed" || key == "start_time")) continue;
    ImGui::PushID(key.c_str());
    if (text_field(key.c_str(), value.is_string() ? value.get<std::string>() : value.dump(), typed, 200.0f)) {
      report(c, c.doc.set_property(id, "/" + key, typed_json(typed)));
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) report(c, c.doc.remove_property(id, "/" + key));
    ImGui::PopID();
  }
  static std::array<char, 64> key{};
  static std::array<char, 256> value{};
  ImGui::SetNextItemWidth(90.0f);
  ImGui::InputText("##key", key.data(), key.size());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120.0f);
  ImGui::InputText("##value", value.data(), value.size());
  ImGui::SameLine();
  if (ImGui::Button("set key") && key[0] != '\0') {
    report(c, c.doc.set_property(id, std::string("/") + key.data(), typed_json(value.data())));
    key[0] = value[0] = '\0';
  }
}

}  // namespace sinew::cli
