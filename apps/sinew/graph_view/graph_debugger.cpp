#include "graph_debugger.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string_view>

namespace sinew::cli {
namespace {

void json_string(std::ostream& out, std::string_view text) {
  out << '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(c));
      out << escaped;
    } else {
      out << c;
    }
  }
  out << '"';
}

void json_box(std::ostream& out, const DiagramBox& box, DiagramPoint origin) {
  out << '[' << origin.x + box.x << ',' << origin.y + box.y << ',' << box.width << ',' << box.height << ']';
}

const char* source_name(EventSource source) {
  switch (source) {
    case EventSource::kTransition: return "transition";
    case EventSource::kClipEvent: return "event";
    case EventSource::kRewind: return "rewind";
  }
  return "?";
}

}  // namespace

GraphDebugger::GraphDebugger(std::shared_ptr<const graph::Binding> binding, std::size_t rewind_frames)
    : diagram_(*binding), ring_(binding, rewind_frames) {
  const std::size_t machines = binding->definition().machines().size();
  seen_state_.assign(machines, 0);
  seen_state_time_.assign(machines, 0.0);
}

void GraphDebugger::sync_observed(const graph::Instance& instance) {
  for (std::size_t m = 0; m < seen_state_.size(); ++m) {
    seen_state_[m] = instance.machine(m).current;
    seen_state_time_[m] = instance.machine(m).state_time_s;
  }
}

// A machine took a transition when its current state changed or its state time went back (a
// self-transition or a re-entry). Logged with the machine's share of the output.
void GraphDebugger::observe(const graph::Instance& instance) {
  const graph::Definition& def = instance.definition();
  diagram_.compute_shares(instance);
  char name[64];
  for (std::uint32_t m = 0; m < seen_state_.size(); ++m) {
    const graph::MachineRuntime& rt = instance.machine(m);
    if (rt.current != seen_state_[m] || rt.state_time_s < seen_state_time_[m]) {
      const graph::MachineNode& machine = def.machines()[m];
      const std::uint32_t from = rt.from != graph::kNoIndex ? rt.from : seen_state_[m];
      std::snprintf(name, sizeof(name), "%s: %s -> %s", machine.name.c_str(), def.state(machine, from).name.c_str(),
                    def.state(machine, rt.current).name.c_str());
      log_.add(time_s_, name, diagram_.machine_share(m), EventSource::kTransition);
    }
    seen_state_[m] = rt.current;
    seen_state_time_[m] = rt.state_time_s;
  }
  // The clip events the last update fired (logged at the frame time), with their clip's weight.
  for (const graph::FiredEvent& e : instance.events()) {
    std::snprintf(name, sizeof(name), "%s (%s)", def.event_names()[e.event].c_str(), def.clips()[e.clip_node].clip.c_str());
    log_.add(time_s_, name, e.weight, EventSource::kClipEvent);
  }
}

void GraphDebugger::after_live_tick(const graph::Instance& instance, const Transform& actor, double dt_s) {
  if (paused_ || !(dt_s > 0.0)) return;
  if (ring_.size() == 0) sync_observed(instance);
  time_s_ += dt_s;
  observe(instance);
  ring_.record(instance, actor, time_s_);
  shown_ = ring_.size() - 1;
}

void GraphDebugger::toggle_pause(graph::Instance& live, scene::SceneComponent& actor) {
  if (paused_) {
    resume(live, actor);
  } else if (ring_.size() > 0) {
    paused_ = true;
    shown_ = ring_.size() - 1;
  }
}

void GraphDebugger::show_frame(std::size_t frame, graph::Instance& live, scene::SceneComponent& actor) {
  if (!paused_ || ring_.size() == 0) return;
  shown_ = std::min(frame, ring_.size() - 1);
  live.copy_state_from(ring_.instance(shown_));
  actor.set_transform(ring_.actor(shown_));
  time_s_ = ring_.time_s(shown_);
}

void GraphDebugger::step(int frames, graph::Instance& live, scene::SceneComponent& actor) {
  if (!paused_ || ring_.size() == 0) return;
  const auto target = static_cast<long>(shown_) + frames;
  show_frame(static_cast<std::size_t>(std::clamp<long>(target, 0, static_cast<long>(ring_.size()) - 1)), live, actor);
}

void GraphDebugger::resume(graph::Instance& live, scene::SceneComponent& actor) {
  if (!paused_) return;
  if (ring_.size() > 0) {
    show_frame(shown_, live, actor);
    if (shown_ + 1 < ring_.size()) {
      char name[64];
      std::snprintf(name, sizeof(name), "rewind: resumed, %zu later frames dropped", ring_.size() - 1 - shown_);
      ring_.discard_after(shown_);
      log_.discard_after(time_s_);
      log_.add(time_s_, name, 1.0f, EventSource::kRewind);
    }
  }
  sync_observed(live);
  paused_ = false;
}

void GraphDebugger::window(graph::Instance& live, scene::SceneComponent& actor) {
  const ImGuiIO& io = ImGui::GetIO();
  const float width = std::min(std::max(diagram_.layout().bounds.width + 48.0f, 400.0f), 0.4f * io.DisplaySize.x);
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - width - 8.0f, 8.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y - 16.0f), ImGuiCond_FirstUseEver);
  ImGui::Begin("graph debugger");
  // Counts as a right-hand window while its left edge is in the right half of the display.
  const float left_px = ImGui::GetWindowPos().x;
  window_width_px_ = left_px > 0.5f * io.DisplaySize.x ? io.DisplaySize.x - left_px : 0.0f;
  // The diagram as tall as it needs (scrolling when the window is short), the log below it.
  const float rewind_height = 3.0f * ImGui::GetFrameHeightWithSpacing() + 2.0f * ImGui::GetTextLineHeightWithSpacing();
  const float min_log_height = 5.0f * ImGui::GetTextLineHeightWithSpacing();
  const float diagram_height = std::max(
      120.0f, std::min(diagram_.layout().bounds.height + 20.0f, ImGui::GetContentRegionAvail().y - rewind_height - min_log_height));
  diagram_.draw(live, diagram_height);

  // Rewind: pause/play, the timeline, single steps.
  if (ImGui::Button(paused_ ? "Play (P)" : "Pause (P)")) toggle_pause(live, actor);
  ImGui::SameLine();
  if (ImGui::ArrowButton("back", ImGuiDir_Left)) {
    if (!paused_) toggle_pause(live, actor);
    step(-1, live, actor);
  }
  ImGui::SameLine();
  if (ImGui::ArrowButton("forward", ImGuiDir_Right)) step(1, live, actor);
  ImGui::SameLine();
  if (ring_.size() > 0) {
    ImGui::Text("%s  t %.2f s  (%.2f s back)", paused_ ? "paused" : "live", time_s_, ring_.time_s(ring_.size() - 1) - time_s_);
  } else {
    ImGui::TextUnformatted("live");
  }
  int frame = static_cast<int>(shown_);
  const int last = std::max(0, static_cast<int>(ring_.size()) - 1);
  char overlay[48];
  std::snprintf(overlay, sizeof(overlay), "frame %d / %d", frame, last);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderInt("##timeline", &frame, 0, last, overlay)) {
    if (!paused_) toggle_pause(live, actor);
    show_frame(static_cast<std::size_t>(frame), live, actor);
  }
  ImGui::TextDisabled("%zu frames kept; Play resumes from the shown one", ring_.capacity());

  // The output's curves as of its last evaluate (docs/graph-format.md, "Curves"), live.
  const auto curve_names = live.binding().curve_names();
  if (!curve_names.empty() && ImGui::CollapsingHeader("curves", ImGuiTreeNodeFlags_DefaultOpen)) {
    const auto values = live.curves();
    for (std::size_t k = 0; k < curve_names.size() && k < values.size(); ++k) {
      char text[32];
      std::snprintf(text, sizeof(text), "%.3f", static_cast<double>(values[k]));
      ImGui::ProgressBar(std::clamp(values[k], 0.0f, 1.0f), ImVec2(0.45f * ImGui::GetContentRegionAvail().x, 0.0f), text);
      ImGui::SameLine();
      ImGui::TextUnformatted(curve_names[k].c_str());
    }
  }

  ImGui::Separator();
  ImGui::Text("event log (%zu)", log_.size());
  log_.draw(std::max(min_log_height, ImGui::GetContentRegionAvail().y));
  ImGui::End();
}

void GraphDebugger::write_json(std::ostream& out, const graph::Instance& instance, const Transform& actor) const {
  const graph::Definition& def = instance.definition();
  const DiagramPoint origin = diagram_.screen_origin();
  out << "{\"time_s\":" << time_s_ << ",\"window_width_px\":" << window_width_px_ << ",\"actor\":[" << actor.translation.x
      << ',' << actor.translation.y << ',' << actor.translation.z << "],\"machines\":[";
  const DiagramLayout& layout = diagram_.layout();
  for (std::size_t i = 0; i < layout.machines.size(); ++i) {
    const MachineLayout& machine = layout.machines[i];
    const graph::MachineRuntime& rt = instance.machine(machine.machine);
    const graph::MachineNode& node = def.machines()[machine.machine];
    out << (i ? "," : "") << "{\"name\":";
    json_string(out, node.name);
    out << ",\"current\":";
    json_string(out, def.state(node, rt.current).name);
    out << ",\"status\":\"" << graph::status_name(rt.status) << "\",\"weight\":" << rt.weight
        << ",\"share\":" << diagram_.machine_share(machine.machine) << ",\"bounds\":";
    json_box(out, machine.bounds, origin);
    out << ",\"states\":[";
    for (std::size_t s = 0; s < machine.states.size(); ++s) {
      out << (s ? "," : "") << "{\"name\":";
      json_string(out, machine.states[s].label);
      out << ",\"column\":" << machine.states[s].column << ",\"box\":";
      json_box(out, machine.states[s].box, origin);
      out << ",\"weight\":" << GraphDiagram::state_weight(rt, machine.states[s].state) << "}";
    }
    out << "],\"arrows\":" << machine.arrows.size() << ",\"children\":[";
    for (std::size_t c = 0; c < machine.children.size(); ++c) {
      out << (c ? "," : "") << "{\"label\":";
      json_string(out, machine.children[c].label);
      out << ",\"box\":";
      json_box(out, machine.children[c].box, origin);
      out << "}";
    }
    out << "]}";
  }
  out << "],\"rewind\":{\"frames\":" << ring_.size() << ",\"capacity\":" << ring_.capacity()
      << ",\"bytes\":" << ring_.state_bytes() << ",\"shown\":" << shown_
      << ",\"paused\":" << (paused_ ? "true" : "false");
  if (ring_.size() > 0) out << ",\"first_s\":" << ring_.time_s(0) << ",\"last_s\":" << ring_.time_s(ring_.size() - 1);
  out << "},\"curves\":{";
  const auto curve_names = instance.binding().curve_names();
  for (std::size_t k = 0; k < curve_names.size() && k < instance.curves().size(); ++k) {
    out << (k ? "," : "");
    json_string(out, curve_names[k]);
    out << ":" << instance.curves()[k];
  }
  out << "},\"events\":[";
  for (std::size_t i = 0; i < log_.size(); ++i) {
    const EventLogEntry& e = log_.entry(i);
    out << (i ? "," : "") << "{\"t_s\":" << e.t_s << ",\"source\":\"" << source_name(e.source) << "\",\"name\":";
    json_string(out, e.text());
    out << ",\"weight\":" << e.weight << "}";
  }
  out << "]}\n";
}

}  // namespace sinew::cli
