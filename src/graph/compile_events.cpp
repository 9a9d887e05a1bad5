// Compiling, events: the "events" of each "clips" settings entry (docs/graph-format.md, "Events").
// Times are checked against the clip's duration by bind (bind_events.cpp), which knows the clip.
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compile_support.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph {

std::optional<std::uint32_t> Definition::find_event(std::string_view name) const {
  for (std::size_t e = 0; e < p_.event_names_.size(); ++e) {
    if (p_.event_names_[e] == name) return static_cast<std::uint32_t>(e);
  }
  return std::nullopt;
}

namespace detail {
namespace {

void check_weight(double weight, const std::string& path) {
  if (!std::isfinite(weight) || weight < 0.0) fail(path, "a weight threshold must be a number >= 0");
}

}  // namespace

std::vector<std::string> check_events(const GraphDesc& desc) {
  check_weight(desc.event_min_weight, "/event_min_weight");
  std::vector<std::string> names;
  std::unordered_map<std::string_view, std::size_t> known;
  for (std::size_t c = 0; c < desc.clip_settings.size(); ++c) {
    const ClipSettingsDesc& clip = desc.clip_settings[c];
    const std::string path = "/clips/" + std::to_string(c) + "/events";
    if (clip.events.size() > kMaxEventsPerClip) fail(path, "more than " + std::to_string(kMaxEventsPerClip) + " events");
    for (std::size_t e = 0; e < clip.events.size(); ++e) {
      const EventDesc& event = clip.events[e];
      const std::string epath = path + "/" + std::to_string(e);
      if (event.name.empty()) fail(epath + "/name", "empty event name");
      if (!std::isfinite(event.time_s) || event.time_s < 0.0) {
        fail(epath + "/time", "event time must be a number >= 0 (seconds)");
      }
      if (event.min_weight) check_weight(*event.min_weight, epath + "/min_weight");
      if (known.emplace(event.name, names.size()).second) names.push_back(event.name);
    }
  }
  return names;
}

}  // namespace detail
}  // namespace sinew::graph
