#include "motion_matcher_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "sinew/graph/nodes/motion_matchers.hpp"
#include "sinew/runtime/motion_search.hpp"

namespace sinew::cli {
namespace {

graph::MotionMatcherView view_of(const graph::Instance& instance, std::size_t i) {
  const auto nodes = graph::motion_matchers_nodes(instance.definition());
  const auto bound = graph::motion_matchers_bound(instance.binding());
  return graph::motion_matcher_view(bound[i], instance.node_state(nodes[i].node));
}

}  // namespace

void MotionMatcherPanel::best_candidates(const graph::Instance& instance, std::size_t node, std::vector<float>& scratch,
                                         std::vector<MotionCandidate>& out) {
  out.clear();
  const graph::MotionMatcherView v = view_of(instance, node);
  if (v.rig == nullptr) return;
  const MotionDatabase& db = v.rig->database();
  scratch.resize(db.dims());
  if (db.normalise(v.rig->last_query(v.state), scratch)) return;
  const MotionSearchRecord r = v.rig->last_search(v.state);
  const float transition = v.rig->settings().transition_cost;
  for (std::uint32_t f = 0; f < db.frame_count(); ++f) {
    const float cost = motion_distance(db, scratch, f) + (f == r.continuing_frame ? 0.0f : transition);
    if (out.size() == kCandidates && !(cost < out.back().cost)) continue;
    if (out.size() == kCandidates) out.pop_back();
    const auto place = std::upper_bound(out.begin(), out.end(), cost, [](float c, const MotionCandidate& m) { return c < m.cost; });
    out.insert(place, {f, cost});
  }
}

void MotionMatcherPanel::draw(const graph::Instance& instance) {
  const auto nodes = graph::motion_matchers_nodes(instance.definition());
  if (nodes.empty()) return;
  if (candidates_.size() != nodes.size()) {
    candidates_.assign(nodes.size(), {});
    for (auto& c : candidates_) c.reserve(kCandidates + 1);
    searches_seen_.assign(nodes.size(), ~std::uint64_t{0});
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const graph::MotionMatcherView v = view_of(instance, i);
    if (v.rig == nullptr) continue;
    const MotionMatcherStatus& st = v.rig->status(v.state);
    const MotionDatabase& db = v.rig->database();
    const auto& clips = db.desc().clips;
    ImGui::Separator();
    ImGui::Text("motion matcher '%s'", nodes[i].name.c_str());
    const std::uint32_t playing = v.rig->playing_frame(v.state);
    ImGui::Text("playing %s at %.2f s (frame %d)%s", clips[st.clip].name.c_str(), static_cast<double>(st.clip_time_s),
                playing == kNoMotionFrame ? -1 : static_cast<int>(playing), st.inertializing ? "  inertializing" : "");
    ImGui::Text("goal %.2f, %.2f m/s facing %.0f deg", static_cast<double>(st.goal.velocity.x) * instance.definition().meters_per_unit(),
                static_cast<double>(st.goal.velocity.y) * instance.definition().meters_per_unit(),
                static_cast<double>(st.goal.facing_rad) * 57.29577951308232);
    ImGui::Text("searches %llu, transitions %llu", static_cast<unsigned long long>(st.searches),
                static_cast<unsigned long long>(st.transitions));
    if (st.searches == 0) continue;
    const MotionSearchRecord r = v.rig->last_search(v.state);
    if (r.frame == kNoMotionFrame) {
      ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "last search (%s): no candidate", motion_search_reason_name(r.reason));
      continue;
    }
    ImGui::Text("last search (%s, %.1f us): %s at %.2f s, cost %.3f%s", motion_search_reason_name(r.reason), r.search_us,
                clips[r.clip].name.c_str(), static_cast<double>(r.clip_time_s), static_cast<double>(r.cost), r.switched ? ", switched" : "");
    float total = 0.0f;
    for (const float c : r.channel_costs) total += c;
    for (std::size_t c = 0; c < db.channels().size(); ++c) {
      const float part = r.channel_costs[c];
      char label[32];
      std::snprintf(label, sizeof(label), "%.3f", static_cast<double>(part));
      ImGui::ProgressBar(total > 0.0f ? part / total : 0.0f, ImVec2(90.0f, 0.0f), label);
      ImGui::SameLine();
      ImGui::TextUnformatted(db.channels()[c].name.c_str());
    }
    if (searches_seen_[i] != st.searches) {
      searches_seen_[i] = st.searches;
      best_candidates(instance, i, scratch_, candidates_[i]);
    }
    ImGui::TextDisabled("best candidates of that query:");
    for (const MotionCandidate& m : candidates_[i]) {
      const MotionFrame& f = db.frames()[m.frame];
      ImGui::Text("  %6u  %s at %.2f s  cost %.3f%s", m.frame, clips[f.clip].name.c_str(), f.key / static_cast<double>(db.desc().sample_rate_hz),
                  static_cast<double>(m.cost), m.frame == r.continuing_frame ? "  (continuing)" : "");
    }
  }
}

}  // namespace sinew::cli
