#include "event_log.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace sinew::cli {

void EventLog::add(double t_s, std::string_view name, float weight, EventSource source) {
  if (entries_.empty()) return;
  EventLogEntry* entry = nullptr;
  if (size_ < entries_.size()) {
    entry = &entries_[(first_ + size_) % entries_.size()];
    ++size_;
  } else {
    entry = &entries_[first_];
    first_ = (first_ + 1) % entries_.size();
    ++dropped_;
  }
  entry->t_s = t_s;
  entry->weight = weight;
  entry->source = source;
  entry->name_bytes = static_cast<std::uint8_t>(std::min(name.size(), kMaxNameBytes));
  std::copy_n(name.data(), entry->name_bytes, entry->name.data());
}

void EventLog::discard_after(double t_s) {
  while (size_ > 0 && entry(size_ - 1).t_s > t_s) --size_;
}

void EventLog::draw(float height_px) const {
  ImGui::BeginChild("event log", ImVec2(0.0f, height_px), true);
  const bool at_bottom = ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f;
  char line[128];
  for (std::size_t i = 0; i < size_; ++i) {
    const EventLogEntry& e = entry(i);
    // The source by colour: transitions amber, rewinds blue, clip events grey.
    std::snprintf(line, sizeof(line), "%7.3f s  w %.2f  %.*s", e.t_s, static_cast<double>(e.weight),
                  static_cast<int>(e.name_bytes), e.name.data());
    const ImVec4 colour = e.source == EventSource::kTransition ? ImVec4(0.95f, 0.8f, 0.35f, 1.0f)
                          : e.source == EventSource::kRewind   ? ImVec4(0.5f, 0.7f, 1.0f, 1.0f)
                                                               : ImVec4(0.85f, 0.85f, 0.85f, 1.0f);
    ImGui::TextColored(colour, "%s", line);
  }
  if (size_ == 0) ImGui::TextDisabled("no events yet");
  if (at_bottom) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace sinew::cli
