// Binding, part 3: blend space layouts: sample positions (written or derived from root motion),
// the 1D order or the 2D Delaunay triangulation, and the marker intervals of the shared phase.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "bind_steps.hpp"
#include "nodes/blend_space/math.hpp"

namespace sinew::graph {
using detail::quoted;
namespace {


const char* source_name(AxisValueDesc::Source source) {
  switch (source) {
    case AxisValueDesc::Source::kValue: return "value";
    case AxisValueDesc::Source::kSpeed: return "speed";
    case AxisValueDesc::Source::kVelocityX: return "velocity_x";
    case AxisValueDesc::Source::kVelocityZ: return "velocity_z";
    case AxisValueDesc::Source::kTurnRate: return "turn_rate";
  }
  return "value";
}

}  // namespace

std::optional<Error> BindSteps::blend_spaces(Binding& b) {
  const Definition& def = *b.definition_;
  const std::string& source = def.source();
  b.layouts_.assign(def.blend_spaces().size(), BlendSpaceLayout{});
  for (std::size_t i = 0; i < def.blend_spaces().size(); ++i) {
    const BlendSpaceNode& space = def.blend_spaces()[i];
    const auto samples = def.samples(space);
    BlendSpaceLayout& layout = b.layouts_[i];
    // Positions.
    for (const BlendSampleNode& sample : samples) {
      const std::uint32_t clip_node = def.nodes()[sample.clip_node].index;
      const BoundRootMotion& rm = b.root_motion_[clip_node];
      const ClipNode& clip = def.clips()[clip_node];
      std::array<double, 2> p{0.0, 0.0};
      for (std::size_t a = 0; a < sample.position.size(); ++a) {
        const AxisValueDesc& axis = sample.position[a];
        if (axis.source == AxisValueDesc::Source::kValue) {
          p[a] = axis.value;
          continue;
        }
        if (rm.joint == kNoJoint || !(rm.duration_s > 0.0)) {
          return Error{source + ": " + sample.json_path + "/position/" + std::to_string(a) + ": position '" +
                       source_name(axis.source) + "' needs the root motion of clip " + quoted(clip.clip) +
                       " (give the clip a root joint in \"clips\")"};
        }
        // Per graph second: one cycle's motion over the cycle's length at the sample's speed.
        const double per_s = std::fabs(clip.speed) / rm.duration_s;
        const double to_m = def.meters_per_unit();
        switch (axis.source) {
          case AxisValueDesc::Source::kSpeed: p[a] = std::hypot(rm.cycle.x, rm.cycle.z) * per_s * to_m; break;
          case AxisValueDesc::Source::kVelocityX: p[a] = rm.cycle.x * per_s * to_m; break;
          case AxisValueDesc::Source::kVelocityZ: p[a] = rm.cycle.z * per_s * to_m; break;
          case AxisValueDesc::Source::kTurnRate: p[a] = rm.cycle.yaw * per_s * 180.0 / std::numbers::pi; break;
          case AxisValueDesc::Source::kValue: break;
        }
      }
      layout.positions.push_back(p);
    }
    for (std::size_t s = 0; s < samples.size(); ++s) {
      for (std::size_t t = 0; t < s; ++t) {
        if (layout.positions[s] == layout.positions[t]) {
          return Error{source + ": " + samples[s].json_path + "/position: samples " + std::to_string(t) + " and " +
                       std::to_string(s) + " are at the same position"};
        }
      }
    }
    if (space.axis_count == 1) {
      layout.order.resize(samples.size());
      for (std::uint32_t s = 0; s < samples.size(); ++s) layout.order[s] = s;
      std::stable_sort(layout.order.begin(), layout.order.end(),
                       [&](std::uint32_t x, std::uint32_t y) { return layout.positions[x][0] < layout.positions[y][0]; });
    } else {
      std::string problem;
      if (!detail::triangulate(layout.positions, layout.triangles, layout.hull, problem)) {
        return Error{source + ": " + space.json_path + "/samples: " + problem};
      }
    }
    if (auto error = sync_markers(b, i)) return error;
  }
  return {};
}

std::optional<Error> BindSteps::sync_markers(Binding& b, std::size_t i) {
  const Definition& def = *b.definition_;
  const std::string& source = def.source();
  const BlendSpaceNode& space = def.blend_spaces()[i];
  const auto samples = def.samples(space);
  BlendSpaceLayout& layout = b.layouts_[i];
  const auto markers_of = [&](std::size_t s) { return b.markers(def.nodes()[samples[s].clip_node].index); };
  const auto duration_of = [&](std::size_t s) {
    return static_cast<double>(b.clips_[def.nodes()[samples[s].clip_node].index]->duration_s());
  };
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (space.sync && !(duration_of(s) > 0.0)) {
      return Error{source + ": " + samples[s].json_path + ": a synced sample needs a clip longer than 0 s"};
    }
  }
  bool any = false;
  for (std::size_t s = 0; s < samples.size(); ++s) any = any || !markers_of(s).empty();
  if (!space.sync || !any) {
    layout.marker_count = 1;
    for (std::size_t s = 0; s < samples.size(); ++s) {
      layout.marker_times_s.push_back(0.0);
      layout.marker_times_s.push_back(duration_of(s));
    }
    return {};
  }
  const auto first = markers_of(0);
  std::string names;
  for (const BoundMarker& m : first) names += (names.empty() ? "" : ", ") + quoted(m.name);
  layout.marker_count = static_cast<std::uint32_t>(first.size());
  for (const BoundMarker& m : first) layout.marker_names.push_back(m.name);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto own = markers_of(s);
    const auto mismatch = [&](const std::string& why) {
      return Error{source + ": " + samples[s].json_path + ": markers of clip " +
                   quoted(def.clips()[def.nodes()[samples[s].clip_node].index].clip) + " " + why +
                   " (sample 0 has " + (names.empty() ? std::string("none") : names) + ")"};
    };
    if (own.size() != first.size()) return mismatch("do not match sample 0's");
    // Sample s's times of sample 0's names, in sample 0's order, made increasing.
    std::vector<double> times;
    std::size_t start = own.size();
    for (std::size_t k = 0; k < first.size(); ++k) {
      const auto it = std::find_if(own.begin(), own.end(), [&](const BoundMarker& m) { return m.name == first[k].name; });
      if (it == own.end()) return mismatch("lack " + quoted(first[k].name));
      if (k == 0) start = static_cast<std::size_t>(it - own.begin());
      // Cyclic order: the k-th name must be the k-th marker after the first one.
      if (static_cast<std::size_t>(it - own.begin()) != (start + k) % own.size()) {
        return mismatch("come in another order");
      }
      double t = it->time_s;
      if (!times.empty() && t < times.back()) t += duration_of(s);
      times.push_back(t);
    }
    times.push_back(times.front() + duration_of(s));
    layout.marker_times_s.insert(layout.marker_times_s.end(), times.begin(), times.end());
  }
  return {};
}

}  // namespace sinew::graph
