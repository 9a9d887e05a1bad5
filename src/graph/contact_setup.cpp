// Contacts in a graph file (docs/graph-format.md, "Contacts"): reading the top-level "contacts"
// object and the clips' authored "contacts", checking them, and binding every clip node's ranges
// (derived from the raw clip by the rule, or the authored ones).
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "bind_steps.hpp"
#include "compile_support.hpp"
#include "load_json_support.hpp"
#include "quoted.hpp"
#include "sinew/graph/contacts.hpp"

namespace sinew::graph {

namespace load_detail {

void read_contacts(const Object& graph, GraphDesc& out) {
  if (!graph.has("contacts")) return;
  const Object o(graph.get("contacts"), graph.at("contacts"), {"feet", "speed_threshold", "speed_per_travel_speed", "height_band", "min_run"});
  const json& feet = o.get("feet");
  if (!feet.is_array()) fail(o.at("feet"), std::string("expected an array of feet, got ") + json_type(feet));
  if (feet.empty() || feet.size() > kMaxContactFeet) {
    fail(o.at("feet"), "contacts have 1 to " + std::to_string(kMaxContactFeet) + " feet");
  }
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const Object f(feet[i], item(o.at("feet"), i), {"name", "joint"});
    out.contacts.feet.push_back({f.string("name"), f.string("joint")});
  }
  out.contacts.rule.speed_threshold_m_s = o.number_or("speed_threshold", out.contacts.rule.speed_threshold_m_s);
  out.contacts.rule.speed_per_travel_speed = o.number_or("speed_per_travel_speed", out.contacts.rule.speed_per_travel_speed);
  out.contacts.rule.height_band_m = o.number_or("height_band", out.contacts.rule.height_band_m);
  out.contacts.rule.min_run_s = o.number_or("min_run", out.contacts.rule.min_run_s);
}

void read_clip_contacts(const Object& clip, ClipSettingsDesc& out) {
  if (!clip.has("contacts")) return;
  const json& j = clip.get("contacts");
  const std::string path = clip.at("contacts");
  if (!j.is_object()) fail(path, std::string("expected an object of feet, {\"left\": [[start, end], ...]}, got ") + json_type(j));
  if (j.size() > kMaxContactFeet) fail(path, "more than " + std::to_string(kMaxContactFeet) + " feet");
  for (const auto& [foot, ranges] : j.items()) {
    const std::string at = path + "/" + detail::pointer_token(foot);
    if (!ranges.is_array()) fail(at, std::string("expected an array of [start, end] ranges, got ") + json_type(ranges));
    if (ranges.size() > kMaxContactRanges) fail(at, "more than " + std::to_string(kMaxContactRanges) + " ranges");
    ClipContactDesc c;
    c.foot = foot;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      const json& r = ranges[i];
      if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number()) {
        fail(item(at, i), "expected a range [start, end] in clip seconds");
      }
      c.ranges.push_back({r[0].get<double>(), r[1].get<double>()});
    }
    out.contacts.push_back(std::move(c));
  }
}

}  // namespace load_detail

namespace detail {

std::vector<std::string> check_contacts(const GraphDesc& desc) {
  const ContactsDesc& contacts = desc.contacts;
  std::vector<std::string> names;
  if (contacts.feet.size() > kMaxContactFeet) fail("/contacts/feet", "contacts have 1 to " + std::to_string(kMaxContactFeet) + " feet");
  for (std::size_t i = 0; i < contacts.feet.size(); ++i) {
    const std::string path = "/contacts/feet/" + std::to_string(i);
    const ContactFootDesc& foot = contacts.feet[i];
    if (foot.name.empty()) fail(path + "/name", "empty contact foot name");
    if (std::find(names.begin(), names.end(), foot.name) != names.end()) fail(path + "/name", "duplicate contact foot " + quoted(foot.name));
    check_joint_name(foot.joint, path + "/joint");
    names.push_back(foot.name);
  }
  const ContactRuleDesc& rule = contacts.rule;
  if (!std::isfinite(rule.speed_threshold_m_s) || rule.speed_threshold_m_s <= 0.0) {
    fail("/contacts/speed_threshold", "speed_threshold must be a number > 0 (m/s)");
  }
  if (!std::isfinite(rule.speed_per_travel_speed) || rule.speed_per_travel_speed < 0.0 || rule.speed_per_travel_speed > 10.0) {
    fail("/contacts/speed_per_travel_speed", "speed_per_travel_speed must be in [0, 10]");
  }
  if (!std::isfinite(rule.height_band_m) || rule.height_band_m < 0.0) fail("/contacts/height_band", "height_band must be a number >= 0 (m)");
  if (!std::isfinite(rule.min_run_s) || rule.min_run_s < 0.0) fail("/contacts/min_run", "min_run must be a number >= 0 (s)");
  for (std::size_t c = 0; c < desc.clip_settings.size(); ++c) {
    for (const ClipContactDesc& authored : desc.clip_settings[c].contacts) {
      const std::string path = "/clips/" + std::to_string(c) + "/contacts/" + pointer_token(authored.foot);
      if (std::find(names.begin(), names.end(), authored.foot) == names.end()) {
        fail(path, "unknown contact foot " + quoted(authored.foot) +
                       (names.empty() ? std::string(" (the graph has no top-level \"contacts\")") : std::string(" (declare it in /contacts/feet)")));
      }
      double last_end = -1.0;
      for (std::size_t r = 0; r < authored.ranges.size(); ++r) {
        const auto& range = authored.ranges[r];
        const std::string at = path + "/" + std::to_string(r);
        if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[0] < 0.0 || range[1] < range[0]) {
          fail(at, "a range is [start, end] with 0 <= start <= end (clip seconds)");
        }
        if (range[0] <= last_end) fail(at, "ranges must be in increasing order and must not overlap");
        last_end = range[1];
      }
    }
  }
  return names;
}

}  // namespace detail

namespace {

// The contact joints of the graph's feet (an error naming the first unknown one).
std::optional<Error> contact_joints(const Definition& def, const Skeleton& skeleton, std::vector<JointIndex>& joints) {
  const ContactsDesc& contacts = def.contacts();
  for (std::size_t f = 0; f < contacts.feet.size(); ++f) {
    const JointIndex j = skeleton.find(contacts.feet[f].joint);
    if (j == kNoJoint) {
      return Error{def.source() + ": /contacts/feet/" + std::to_string(f) + "/joint: unknown joint " + detail::quoted(contacts.feet[f].joint)};
    }
    joints.push_back(j);
  }
  return {};
}

// Asset clip index -> its "clips" settings entry, for the clips whose settings author contacts.
std::unordered_map<std::size_t, std::size_t> authored_settings(const Definition& def, std::span<const Clip> asset_clips) {
  std::unordered_map<std::size_t, std::size_t> settings_of;
  for (std::size_t s = 0; s < def.clip_settings().size(); ++s) {
    if (def.clip_settings()[s].contacts.empty()) continue;
    const long index = find_clip_index(asset_clips, def.clip_settings()[s].clip);
    if (index >= 0) settings_of.emplace(static_cast<std::size_t>(index), s);
  }
  return settings_of;
}

// The authored ranges of foot `f` in "clips" entry `s`, or nullptr when that entry gives none.
const ClipContactDesc* authored_of(const Definition& def, std::size_t s, std::size_t f) {
  const ClipContactDesc* authored = nullptr;
  for (const ClipContactDesc& a : def.clip_settings()[s].contacts) {
    if (a.foot == def.contacts().feet[f].name) authored = &a;
  }
  return authored;
}

// Authored ranges of "clips" entry `s` on `clip`, clamped to its duration (an error past its end).
std::optional<Error> authored_ranges(const Definition& def, std::size_t s, const ClipContactDesc& authored, const Clip& clip,
                                     std::vector<std::array<float, 2>>& out) {
  const double duration = static_cast<double>(clip.duration_s());
  for (std::size_t r = 0; r < authored.ranges.size(); ++r) {
    if (authored.ranges[r][1] > duration + 1e-6) {
      return Error{def.source() + ": /clips/" + std::to_string(s) + "/contacts/" + detail::pointer_token(authored.foot) + "/" +
                   std::to_string(r) + ": the range ends at " + std::to_string(authored.ranges[r][1]) + " s, past the end of clip " +
                   detail::quoted(clip.name()) + " (" + std::to_string(duration) + " s)"};
    }
    out.push_back({static_cast<float>(authored.ranges[r][0]), static_cast<float>(std::min(authored.ranges[r][1], duration))});
  }
  return {};
}

std::vector<std::array<float, 2>> derived_ranges(const Definition& def, const Skeleton& skeleton, const Clip& clip, JointIndex joint) {
  std::vector<std::array<float, 2>> ranges;
  for (const auto& r : derive_contact_ranges(clip, skeleton.rest_local(), skeleton.parents(), joint, def.contacts().rule,
                                             def.meters_per_unit())) {
    ranges.push_back({static_cast<float>(r[0]), static_cast<float>(r[1])});
  }
  return ranges;
}

}  // namespace

std::optional<Error> BindSteps::contacts(Binding& b) {
  const Definition& def = *b.definition_;
  const std::size_t feet = def.contacts().feet.size();
  b.contact_ranges_.assign(def.clips().size() * feet, {});
  if (feet == 0) return {};
  std::vector<JointIndex> joints;
  if (auto error = contact_joints(def, *b.skeleton_, joints)) return error;
  const auto settings_of = authored_settings(def, *b.asset_clips_);
  // Derived once per asset clip and foot, shared by the clip nodes that play it.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::array<float, 2>>> derived;
  for (std::size_t c = 0; c < def.clips().size(); ++c) {
    const Clip& clip = *b.clips_[c];
    const std::size_t asset_index = b.clip_indices_[c];
    const auto settings = settings_of.find(asset_index);
    for (std::size_t f = 0; f < feet; ++f) {
      std::vector<std::array<float, 2>>& out = b.contact_ranges_[c * feet + f];
      const ClipContactDesc* authored = settings != settings_of.end() ? authored_of(def, settings->second, f) : nullptr;
      if (authored != nullptr) {
        if (auto error = authored_ranges(def, settings->second, *authored, clip, out)) return error;
        continue;
      }
      const auto key = std::make_pair(asset_index, f);
      auto found = derived.find(key);
      if (found == derived.end()) found = derived.emplace(key, derived_ranges(def, *b.skeleton_, clip, joints[f])).first;
      out = found->second;
    }
  }
  return {};
}

std::optional<Error> BindSteps::asset_clip_contacts(const Binding& b, std::size_t asset_index,
                                                    std::vector<std::vector<std::array<float, 2>>>& per_foot) {
  const Definition& def = *b.definition_;
  const std::size_t feet = def.contacts().feet.size();
  per_foot.assign(feet, {});
  if (feet == 0) return {};
  std::vector<JointIndex> joints;
  if (auto error = contact_joints(def, *b.skeleton_, joints)) return error;
  const auto settings_of = authored_settings(def, *b.asset_clips_);
  const auto settings = settings_of.find(asset_index);
  const Clip& clip = (*b.asset_clips_)[asset_index];
  for (std::size_t f = 0; f < feet; ++f) {
    const ClipContactDesc* authored = settings != settings_of.end() ? authored_of(def, settings->second, f) : nullptr;
    if (authored != nullptr) {
      if (auto error = authored_ranges(def, settings->second, *authored, clip, per_foot[f])) return error;
    } else {
      per_foot[f] = derived_ranges(def, *b.skeleton_, clip, joints[f]);
    }
  }
  return {};
}

}  // namespace sinew::graph
