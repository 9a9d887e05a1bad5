#include "sinew/runtime/mesh.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {

InfluenceSet strongest_four_influences(std::span<const InfluenceSet> sets, std::size_t vertex_count) {
  InfluenceSet out;
  out.joints.assign(vertex_count, glm::u16vec4(0));
  out.weights.assign(vertex_count, glm::vec4(0.0f));
  struct Influence {
    std::uint16_t joint;
    float weight;
  };
  std::vector<Influence> all;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    all.clear();
    for (const InfluenceSet& s : sets) {
      for (int c = 0; c < 4; ++c) {
        const float w = s.weights[v][c];
        if (!(w > 0.0f)) continue;
        auto same = std::find_if(all.begin(), all.end(), [&](const Influence& i) { return i.joint == s.joints[v][c]; });
        if (same != all.end()) {
          same->weight += w;
        } else {
          all.push_back({s.joints[v][c], w});
        }
      }
    }
    std::sort(all.begin(), all.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    float sum = 0.0f;
    const std::size_t n = std::min<std::size_t>(4, all.size());
    for (std::size_t c = 0; c < n; ++c) sum += all[c].weight;
    if (n == 0 || !(sum > 0.0f)) {
      out.weights[v] = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
      continue;
    }
    for (std::size_t c = 0; c < n; ++c) {
      out.joints[v][static_cast<glm::length_t>(c)] = all[c].joint;
      out.weights[v][static_cast<glm::length_t>(c)] = all[c].weight / sum;
    }
  }
  return out;
}

void skin_vertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                   std::span<const InfluenceSet> sets, std::span<const glm::mat4> palette,
                   std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
  assert(out_positions.size() == positions.size());
  const bool with_normals = !out_normals.empty() && normals.size() == positions.size();
  for (std::size_t v = 0; v < positions.size(); ++v) {
    glm::mat4 m(0.0f);
    for (const InfluenceSet& s : sets) {
      for (int c = 0; c < 4; ++c) {
        const float w = s.weights[v][c];
        if (w == 0.0f) continue;
        const std::size_t j = s.joints[v][c];
        assert(j < palette.size());
        m += palette[j] * w;
      }
    }
    out_positions[v] = glm::vec3(m * glm::vec4(positions[v], 1.0f));
    if (with_normals) {
      const glm::vec3 n = glm::mat3(m) * normals[v];
      const float len = glm::length(n);
      out_normals[v] = len > 0.0f ? n / len : normals[v];
    }
  }
}

void morph_weights_at(const Mesh& mesh, const Clip& clip, float time_s, std::span<float> out) {
  assert(out.size() == mesh.morph_targets.size());
  std::copy_n(mesh.morph_weights.begin(), std::min(out.size(), mesh.morph_weights.size()), out.begin());
  std::fill(out.begin() + static_cast<std::ptrdiff_t>(std::min(out.size(), mesh.morph_weights.size())), out.end(), 0.0f);
  if (mesh.morph_track == kNoMorphTrack || clip.weights_tracks().empty()) return;
  std::size_t offset = 0, total = 0;
  const WeightsTrack* found = nullptr;
  for (const WeightsTrack& track : clip.weights_tracks()) {
    if (found == nullptr && track.mesh == mesh.morph_track && track.weight_count == out.size()) {
      found = &track;
      offset = total;
    }
    total += track.weight_count;
  }
  if (found == nullptr) return;
  std::vector<float> all(total);
  sample_weights(clip, time_s, all);
  std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(offset), out.size(), out.begin());
}

void morph_vertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const MorphTarget> targets, std::span<const float> weights,
                    std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
  assert(out_positions.size() == positions.size());
  assert(weights.size() == targets.size());
  std::copy(positions.begin(), positions.end(), out_positions.begin());
  const bool with_normals = !out_normals.empty() && normals.size() == positions.size();
  if (with_normals) std::copy(normals.begin(), normals.end(), out_normals.begin());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const float w = weights[t];
    if (w == 0.0f) continue;
    const MorphTarget& target = targets[t];
    if (target.position_deltas.size() == out_positions.size()) {
      for (std::size_t v = 0; v < out_positions.size(); ++v) out_positions[v] += w * target.position_deltas[v];
    }
    if (with_normals && target.normal_deltas.size() == out_normals.size()) {
      for (std::size_t v = 0; v < out_normals.size(); ++v) out_normals[v] += w * target.normal_deltas[v];
    }
  }
}

}  // namespace sinew
