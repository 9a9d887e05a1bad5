// Binding, part 4: the events of every clip node (docs/graph-format.md, "Events"): each clip node
// gets the events of its asset clip's "clips" entry, checked against that clip's duration and
// sorted by time.
#include <algorithm>
#include <string>
#include <string_view>
#include <unordered_map>

#include "bind_steps.hpp"

namespace sinew::graph {
namespace {

// An event this close past the end of the clip is taken at the end (durations are single
// precision; a time written from one, 0.8333333, may lie a rounding step past it).
constexpr double kEventEndTolerance_s = 1e-6;

}  // namespace

std::optional<Error> BindSteps::events(Binding& b) {
  const Definition& def = *b.definition_;
  const std::size_t n = def.clips().size();
  b.events_.assign(n, {});
  b.bound_event_count_ = 0;
  std::unordered_map<std::string_view, std::uint32_t> name_index;  // hashed: bind stays linear
  for (std::size_t e = 0; e < def.event_names().size(); ++e) name_index.emplace(def.event_names()[e], static_cast<std::uint32_t>(e));
  std::unordered_map<std::size_t, std::size_t> settings_of;  // asset clip index -> "clips" entry
  for (std::size_t s = 0; s < def.clip_settings().size(); ++s) {
    if (def.clip_settings()[s].events.empty()) continue;
    // Unknown clip names were reported by the root-motion step.
    const long index = find_clip_index(*b.asset_clips_, def.clip_settings()[s].clip);
    if (index >= 0) settings_of.emplace(static_cast<std::size_t>(index), s);
  }
  for (std::size_t c = 0; c < n; ++c) {
    const auto found = settings_of.find(b.clip_indices_[c]);
    if (found == settings_of.end()) continue;
    const ClipSettingsDesc& settings = def.clip_settings()[found->second];
    const Clip& clip = *b.clips_[c];
    const double duration = static_cast<double>(clip.duration_s());
    std::vector<BoundEvent>& out = b.events_[c];
    out.reserve(settings.events.size());
    for (std::size_t e = 0; e < settings.events.size(); ++e) {
      const EventDesc& event = settings.events[e];
      if (event.time_s > duration + kEventEndTolerance_s) {
        return Error{def.source() + ": /clips/" + std::to_string(found->second) + "/events/" + std::to_string(e) +
                     "/time: event time " + std::to_string(event.time_s) + " s is past the end of clip '" +
                     clip.name() + "' (" + std::to_string(duration) + " s)"};
      }
      BoundEvent bound;
      bound.event = name_index.at(event.name);
      bound.time_s = std::min(event.time_s, duration);
      bound.min_weight = event.min_weight.value_or(def.event_min_weight());
      bound.authored = static_cast<std::uint32_t>(e);
      out.push_back(bound);
    }
    std::stable_sort(out.begin(), out.end(), [](const BoundEvent& x, const BoundEvent& y) { return x.time_s < y.time_s; });
    b.bound_event_count_ += out.size();
  }
  return {};
}

}  // namespace sinew::graph
