// Bone masks on the joint tree (mask_editor.hpp).
#include "mask_editor.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>

#include <imgui.h>

namespace sinew::cli {

using editor::json;
using editor::kGraph;
using editor::NodeId;

namespace {

const json* mask_object(const editor::Document& doc, NodeId owner, const std::string& pointer) {
  const json& base = owner == kGraph ? doc.data() : doc.entry(owner);
  const json::json_pointer jp(pointer);
  if (!base.contains(jp)) return nullptr;
  const json& m = base.at(jp);
  return m.is_object() ? &m : nullptr;
}

}  // namespace

editor::Status set_mask_joint(editor::Document& doc, NodeId owner, const std::string& pointer, const std::string& joint,
                              std::optional<double> weight) {
  const json* mask = mask_object(doc, owner, pointer);
  if (mask == nullptr) return Error{"'" + pointer + "' is no mask object"};
  json joints = mask->contains("joints") && (*mask)["joints"].is_array() ? (*mask)["joints"] : json::array();
  bool found = false;
  for (auto it = joints.begin(); it != joints.end();) {
    if (it->is_object() && it->contains("joint") && (*it)["joint"] == joint) {
      found = true;
      if (!weight) {
        it = joints.erase(it);
        continue;
      }
      (*it)["weight"] = *weight;
    }
    ++it;
  }
  if (!found && weight) joints.push_back({{"joint", joint}, {"weight", *weight}});
  if (joints.empty()) return mask->contains("joints") ? doc.remove_property(owner, pointer + "/joints") : std::nullopt;
  return doc.set_property(owner, pointer + "/joints", joints);
}

std::optional<std::span<const float>> live_mask_weights(const graph::Binding* current, const std::string& document_pointer) {
  if (current == nullptr) return std::nullopt;
  const auto masks = current->definition().masks();
  for (std::size_t m = 0; m < masks.size(); ++m) {
    if (masks[m].json_path == document_pointer) return current->mask_weights(m);
  }
  return std::nullopt;
}

void mask_editor(PanelContext& c, NodeId owner, const std::string& pointer, const std::string& document_pointer) {
  const json* mask = mask_object(c.doc, owner, pointer);
  if (mask == nullptr) return;
  auto report = [&](const editor::Status& s) {
    if (s) c.message = s->message;
  };
  ImGui::PushID(document_pointer.c_str());
  const std::string branch = mask->contains("branch") && (*mask)["branch"].is_string() ? (*mask)["branch"].get<std::string>() : "";
  ImGui::Text("branch: %s", branch.empty() ? "(none)" : branch.c_str());
  if (!branch.empty()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("no branch")) report(c.doc.remove_property(owner, pointer + "/branch"));
    int depth = mask->contains("blend_depth") && (*mask)["blend_depth"].is_number_integer() ? (*mask)["blend_depth"].get<int>() : 0;
    ImGui::SetNextItemWidth(90.0f);
    if (ImGui::InputInt("blend depth", &depth) && depth >= 0) report(c.doc.set_property(owner, pointer + "/blend_depth", depth));
  }
  if (c.skeleton == nullptr) {
    ImGui::TextDisabled("(no skeleton loaded: the joint tree needs the asset)");
    ImGui::PopID();
    return;
  }
  const auto live = live_mask_weights(c.current_binding, document_pointer);
  const Skeleton& skeleton = *c.skeleton;
  const auto names = skeleton.names();
  ImGui::TextDisabled("joint: weight at bind | branch here | listed weight");
  ImGui::BeginChild("joints", {0.0f, 240.0f}, true, ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::PushStyleVar(ImGuiStyleVar_IndentSpacing, 7.0f);
  const float controls_x = ImGui::GetWindowContentRegionMax().x - 150.0f;
  std::function<void(JointIndex, int)> row = [&](JointIndex j, int level) {
    ImGui::PushID(static_cast<int>(j));
    const std::string& name = names[j];
    std::optional<double> listed;
    if (mask->contains("joints") && (*mask)["joints"].is_array()) {
      for (const json& e : (*mask)["joints"]) {
        if (e.is_object() && e.contains("joint") && e["joint"] == name) listed = e.contains("weight") && e["weight"].is_number() ? e["weight"].get<double>() : 1.0;
      }
    }
    const auto children = skeleton.children(j);
    const ImGuiTreeNodeFlags flags = (children.empty() ? ImGuiTreeNodeFlags_Leaf : 0) | (level < 6 ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    const float w = live && j >= 0 && static_cast<std::size_t>(j) < live->size() ? (*live)[static_cast<std::size_t>(j)] : -1.0f;
    const ImVec4 colour = w < 0.0f ? ImVec4{0.7f, 0.7f, 0.7f, 1.0f} : ImVec4{0.5f + 0.5f * w, 0.5f + 0.4f * w, 0.5f - 0.3f * w, 1.0f};
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    char weight_text[16] = "?";
    if (w >= 0.0f) std::snprintf(weight_text, sizeof(weight_text), "%.2f", static_cast<double>(w));
    const bool open = ImGui::TreeNodeEx("##joint", flags, "%s%s: %s", name == branch ? "* " : "", name.c_str(), weight_text);
    ImGui::PopStyleColor();
    ImGui::SameLine(std::max(controls_x, ImGui::GetCursorPosX()));
    if (const JointIndex first = skeleton.find(name); first != j) {
      // A mask names joints: the name means the first joint so named (parents first), not this one.
      ImGui::TextDisabled("(the name is joint #%d's)", static_cast<int>(first));
      if (open) {
        for (JointIndex child : children) row(child, level + 1);
        ImGui::TreePop();
      }
      ImGui::PopID();
      return;
    }
    if (ImGui::SmallButton("branch")) report(c.doc.set_property(owner, pointer + "/branch", name));
    ImGui::SameLine();
    bool on = listed.has_value();
    if (ImGui::Checkbox("##listed", &on)) report(set_mask_joint(c.doc, owner, pointer, name, on ? std::optional<double>(1.0) : std::nullopt));
    if (listed) {
      ImGui::SameLine();
      std::string typed;  // the listed weight, Enter applies
      char now[32];
      std::snprintf(now, sizeof(now), "%g", *listed);
      if (text_field("##weight", now, typed, 60.0f)) {
        const json v = typed_json(typed);
        if (v.is_number()) {
          report(set_mask_joint(c.doc, owner, pointer, name, v.get<double>()));
        } else {
          c.message = "a joint's weight is a number in [0, 1]";
        }
      }
    }
    if (open) {
      for (JointIndex child : children) row(child, level + 1);
      ImGui::TreePop();
    }
    ImGui::PopID();
  };
  for (JointIndex root : skeleton.roots()) row(root, 0);
  ImGui::PopStyleVar();
  ImGui::EndChild();
  ImGui::PopID();
}

void draw_masks(PanelContext& c) {
  const json& data = c.doc.data();
  const json masks = data.contains("masks") && data["masks"].is_array() ? data["masks"] : json::array();
  for (std::size_t i = 0; i < masks.size(); ++i) {
    const std::string name = masks[i].is_object() && masks[i].contains("name") && masks[i]["name"].is_string()
                                 ? masks[i]["name"].get<std::string>()
                                 : "mask " + std::to_string(i);
    ImGui::PushID(static_cast<int>(i));
    const bool open = ImGui::TreeNode("##mask", "%s", name.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) {
      if (auto e = c.doc.remove_mask(name)) c.message = e->message;
    }
    if (open) {
      mask_editor(c, kGraph, "/masks/" + std::to_string(i), "/masks/" + std::to_string(i));
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  static std::array<char, 64> added{};
  ImGui::SetNextItemWidth(120.0f);
  ImGui::InputText("##new mask", added.data(), added.size());
  ImGui::SameLine();
  if (ImGui::Button("add mask") && added[0] != '\0') {
    // A new mask starts as the first root's whole tree (a mask needs a branch or joints).
    json mask = {{"name", added.data()}};
    if (c.skeleton != nullptr && !c.skeleton->roots().empty()) mask["branch"] = c.skeleton->names()[c.skeleton->roots()[0]];
    if (auto e = c.doc.add_mask(mask)) {
      c.message = e->message;
    } else {
      added[0] = '\0';
    }
  }
}

}  // namespace sinew::cli
