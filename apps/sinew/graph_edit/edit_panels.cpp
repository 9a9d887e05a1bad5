// The palette, the parameters and the legend (the property panel is edit_properties.cpp).
#include "edit_panels.hpp"

#include <array>
#include <map>

#include <imgui.h>

namespace sinew::cli {

using editor::json;
using editor::kGraph;
using graph::NodeKind;

bool text_field(const char* label, const std::string& current, std::string& out, float width) {
  struct Field {
    bool editing = false;
    std::array<char, 1024> text{};
  };
  static std::map<ImGuiID, Field> fields;
  Field& f = fields[ImGui::GetID(label)];
  if (!f.editing) {
    const std::size_t n = std::min(current.size(), f.text.size() - 1);
    current.copy(f.text.data(), n);
    f.text[n] = '\0';
  }
  if (width > 0.0f) ImGui::SetNextItemWidth(width);
  const bool entered = ImGui::InputText(label, f.text.data(), f.text.size(), ImGuiInputTextFlags_EnterReturnsTrue);
  f.editing = ImGui::IsItemActive();
  if (!entered) return false;
  f.editing = false;
  out = f.text.data();
  return true;
}

json typed_json(const std::string& text) {
  json v = json::parse(text, nullptr, false);
  return v.is_discarded() ? json(text) : v;
}

void draw_palette(PanelContext& c) {
  ImGui::TextUnformatted("Add a node:");
  for (std::size_t k = 1; k < graph::kNodeKindCount; ++k) {
    const auto kind = static_cast<NodeKind>(k);
    if (graph::node_kind_items_key(kind) == nullptr) continue;
    if (k > 1 && (k - 1) % 3 != 0) ImGui::SameLine();
    if (ImGui::Button(graph::node_kind_label(kind), ImVec2(110.0f, 0.0f))) {
      std::string base = graph::node_kind_key(kind);
      std::string name = base;
      for (int n = 2; c.doc.find(kind, name) != kGraph; ++n) name = base + "_" + std::to_string(n);
      auto id = c.doc.create_node(kind, name);
      if (id) {
        c.canvas.selection() = {*id};
        c.canvas.place_new(*id);
      } else {
        c.message = id.error().message;
      }
    }
  }
}

void draw_parameters(PanelContext& c) {
  const json& params = c.doc.data().contains("parameters") ? c.doc.data()["parameters"] : json::array();
  if (!params.is_array()) return;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const json& p = params[i];
    if (!p.is_object() || !p.contains("name") || !p["name"].is_string()) continue;
    const std::string name = p["name"].get<std::string>();
    const std::string type = p.contains("type") && p["type"].is_string() ? p["type"].get<std::string>() : "?";
    ImGui::PushID(static_cast<int>(i));
    std::optional<graph::ParamIndex> live;
    if (c.instance != nullptr) live = c.instance->definition().find_parameter(name);
    if (live && (type == "float" || type == "int")) {
      float v = static_cast<float>(c.instance->param(*live));
      ImGui::SetNextItemWidth(160.0f);
      if (ImGui::SliderFloat(name.c_str(), &v, -1.0f, 5.0f, "%.2f")) c.instance->set_number(*live, v);
    } else if (live && type == "bool") {
      bool v = c.instance->param(*live) != 0.0;
      if (ImGui::Checkbox(name.c_str(), &v)) c.instance->set_bool(*live, v);
    } else if (live && type == "trigger") {
      if (ImGui::Button(("fire " + name).c_str())) c.instance->fire(*live);
    } else {
      ImGui::TextUnformatted(name.c_str());
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%s", type.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) {
      if (auto e = c.doc.remove_parameter(name)) c.message = e->message;
    }
    ImGui::PopID();
  }
  static std::array<char, 64> name{};
  static int type = 0;
  const char* types[] = {"float", "int", "bool", "trigger", "vec3"};
  ImGui::SetNextItemWidth(110.0f);
  ImGui::InputText("##new parameter", name.data(), name.size());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80.0f);
  ImGui::Combo("##type", &type, types, 5);
  ImGui::SameLine();
  if (ImGui::Button("add parameter")) {
    if (auto e = c.doc.add_parameter(name.data(), types[type], std::nullopt)) {
      c.message = e->message;
    } else {
      name[0] = '\0';
    }
  }
}

void draw_legend(const editor::Document& doc) {
  ImGui::TextUnformatted(
      "Ctrl+Z undo   Ctrl+Shift+Z redo   Ctrl+S save\n"
      "Delete: delete the selection   Ctrl+C / Ctrl+V: copy / paste\n"
      "drag a pin onto a box: connect   right-click a pin: disconnect\n"
      "drag the background: box select   middle / Alt+drag: pan   Ctrl+wheel: zoom");
  // This graph's inputs: its parameters (the sliders above drive them).
  std::string inputs;
  if (doc.data().contains("parameters") && doc.data()["parameters"].is_array()) {
    for (const json& p : doc.data()["parameters"]) {
      if (p.is_object() && p.contains("name") && p["name"].is_string()) inputs += (inputs.empty() ? "" : ", ") + p["name"].get<std::string>();
    }
  }
  ImGui::TextWrapped("This graph's inputs: %s", inputs.empty() ? "none" : inputs.c_str());
}

}  // namespace sinew::cli
