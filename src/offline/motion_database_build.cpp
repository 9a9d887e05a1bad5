// build_motion_database: clips sampled at the schema's rate, raw features per searchable key in
// the ground frame, statistics and normalisation (docs/motion-matching.md, "Features" and
// "Normalisation").
#include "sinew/offline/motion_database_build.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <glm/mat4x4.hpp>

#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

// The ground frame of one key: origin (the root's position with y = 0), facing F and side S =
// up x F, both unit and horizontal.
struct GroundFrame {
  glm::vec3 origin{0.0f};
  glm::vec3 facing{0.0f, 0.0f, 1.0f};
  glm::vec3 side{1.0f, 0.0f, 0.0f};
  glm::vec3 to_local(const glm::vec3& v) const { return {v.x * side.x + v.z * side.z, v.y, v.x * facing.x + v.z * facing.z}; }
};

bool is_bone(MotionChannelKind k) { return k == MotionChannelKind::kBonePosition || k == MotionChannelKind::kBoneVelocity; }

bool in_range(const MotionTimeRange& r, const std::string& clip, double t_s) {
  return (r.clip.empty() || r.clip == clip) && r.from_s <= t_s && t_s <= r.to_s;
}

}  // namespace

std::uint32_t motion_key_count(const Clip& clip, float rate_hz) {
  const double keys = std::floor((static_cast<double>(clip.duration_s()) + 1e-4) * static_cast<double>(rate_hz));
  return static_cast<std::uint32_t>(std::min(keys, 1e8)) + 1;
}

std::optional<Error> normalise_motion_features(MotionDatabaseDesc& desc, std::span<const std::string> channel_names) {
  std::uint32_t dims = 0;
  for (MotionChannel& ch : desc.channels) {
    if (ch.group.empty()) ch.group = ch.name;
    if (ch.first_dim != dims || ch.dims != motion_channel_dims(ch.kind, ch.offsets_s.size()) || ch.dims == 0) {
      return Error{"channel '" + ch.name + "': dims " + std::to_string(ch.first_dim) + " + " + std::to_string(ch.dims) +
                   " do not follow the channels before it or do not fit its type"};
    }
    dims += ch.dims;
  }
  const std::size_t n = desc.frames.size();
  if (n == 0) return Error{"no frames to normalise"};
  if (desc.raw_features.size() != n * dims) {
    return Error{"features: " + std::to_string(desc.raw_features.size()) + " floats for " + std::to_string(n) + " frames of " +
                 std::to_string(dims) + " dims"};
  }
  // Per dim: mean and population standard deviation, in double. Per group: the mean of its
  // dims' deviations is the scale; scale[d] = weight / group scale.
  std::vector<double> mean(dims, 0.0), deviation(dims, 0.0);
  for (std::size_t f = 0; f < n; ++f) {
    for (std::uint32_t d = 0; d < dims; ++d) mean[d] += static_cast<double>(desc.raw_features[f * dims + d]);
  }
  for (std::uint32_t d = 0; d < dims; ++d) mean[d] /= static_cast<double>(n);
  for (std::size_t f = 0; f < n; ++f) {
    for (std::uint32_t d = 0; d < dims; ++d) {
      const double x = static_cast<double>(desc.raw_features[f * dims + d]) - mean[d];
      deviation[d] += x * x;
    }
  }
  for (std::uint32_t d = 0; d < dims; ++d) deviation[d] = std::sqrt(deviation[d] / static_cast<double>(n));
  std::map<std::string, std::pair<double, std::uint32_t>> groups;  // group -> (sum of deviations, dims)
  for (const MotionChannel& ch : desc.channels) {
    auto& [sum, count] = groups[ch.group];
    for (std::uint32_t d = ch.first_dim; d < ch.first_dim + ch.dims; ++d) sum += deviation[d];
    count += ch.dims;
  }
  desc.mean.resize(dims);
  desc.scale.resize(dims);
  for (std::size_t c = 0; c < desc.channels.size(); ++c) {
    const MotionChannel& ch = desc.channels[c];
    const auto& [sum, count] = groups[ch.group];
    const double group_scale = sum / count;
    if (!(group_scale >= kMotionMinGroupScale)) {
      const std::string where = c < channel_names.size() ? channel_names[c] : "channel " + std::to_string(c);
      return Error{where + ": channel '" + ch.name + "' (group '" + ch.group +
                   "') has no variance over the database (mean standard deviation " + std::to_string(group_scale) + " < " +
                   std::to_string(kMotionMinGroupScale) + "); remove it, or group it with a channel that varies"};
    }
    for (std::uint32_t d = ch.first_dim; d < ch.first_dim + ch.dims; ++d) {
      desc.mean[d] = static_cast<float>(mean[d]);
      desc.scale[d] = static_cast<float>(static_cast<double>(ch.weight) / group_scale);
    }
  }
  return std::nullopt;
}

Result<MotionDatabase> build_motion_database(const MotionSchema& schema, const Skeleton& skeleton, std::span<const Clip> clips,
                                             const MotionBuildProgress& progress) {
  const std::string& file = schema.source;
  const JointIndex root = skeleton.find(schema.root_joint);
  if (root == kNoJoint) {
    return Error{file + ": /root: no joint named '" + schema.root_joint + "' in the skeleton (" + std::to_string(skeleton.joint_count()) + " joints)"};
  }
  if (clips.empty()) return Error{file + ": no clips to build the database from"};
  MotionDatabaseDesc desc;
  desc.sample_rate_hz = schema.sample_rate_hz;
  desc.root_joint = schema.root_joint;
  desc.root_forward = schema.root_forward;
  desc.skeleton_joint_count = static_cast<std::uint32_t>(skeleton.joint_count());
  desc.skeleton_fingerprint = skeleton_fingerprint(skeleton);
  desc.tag_names = schema.tags;
  // Joints whose positions the bone channels read, each tracked once.
  std::vector<JointIndex> tracked;
  std::vector<std::size_t> channel_slot(schema.channels.size(), 0);
  std::uint32_t dims = 0;
  long max_ahead = 0, max_behind = 0;  // keys the trajectory offsets reach past k and before k
  for (std::size_t c = 0; c < schema.channels.size(); ++c) {
    const MotionSchemaChannel& sc = schema.channels[c];
    MotionChannel ch{sc.name, sc.kind, sc.joint, sc.offsets_s, sc.weight, sc.group.empty() ? sc.name : sc.group, dims,
                     motion_channel_dims(sc.kind, sc.offsets_s.size())};
    dims += ch.dims;
    if (is_bone(sc.kind)) {
      const JointIndex j = skeleton.find(sc.joint);
      if (j == kNoJoint) {
        return Error{file + ": " + sc.pointer + "/joint: no joint named '" + sc.joint + "' in the skeleton (" +
                     std::to_string(skeleton.joint_count()) + " joints)"};
      }
      const auto it = std::find(tracked.begin(), tracked.end(), j);
      channel_slot[c] = static_cast<std::size_t>(it - tracked.begin());
      if (it == tracked.end()) tracked.push_back(j);
    }
    for (const float o : sc.offsets_s) {
      const long keys = std::lround(static_cast<double>(o) * static_cast<double>(schema.sample_rate_hz));
      max_ahead = std::max(max_ahead, keys);
      max_behind = std::max(max_behind, -keys);
    }
    desc.channels.push_back(std::move(ch));
  }
  for (const std::vector<MotionTimeRange>* ranges : {&schema.tag_ranges, &schema.exclude}) {
    for (const MotionTimeRange& r : *ranges) {
      if (r.clip.empty()) continue;
      const bool found = std::any_of(clips.begin(), clips.end(), [&](const Clip& c) { return c.name() == r.clip; });
      if (!found) return Error{file + ": " + r.pointer + "/clip: no clip named '" + r.clip + "' among the " + std::to_string(clips.size()) + " clips"};
    }
  }

  const double rate = static_cast<double>(schema.sample_rate_hz);
  const std::size_t joints = skeleton.joint_count();
  std::vector<Transform> local(joints);
  std::vector<glm::mat4> model(joints);
  SamplingCache cache;
  std::vector<GroundFrame> ground;
  std::vector<glm::vec3> positions;  // key x tracked joint, model space
  for (std::size_t ci = 0; ci < clips.size(); ++ci) {
    const Clip& clip = clips[ci];
    const std::uint32_t keys = motion_key_count(clip, schema.sample_rate_hz);
    desc.clips.push_back({clip.name(), clip.duration_s(), keys});
    ground.assign(keys, GroundFrame{});
    positions.assign(std::size_t{keys} * tracked.size(), glm::vec3(0.0f));
    for (std::uint32_t k = schema.skip_first_keys; k < keys; ++k) {
      sample_clip(clip, skeleton.rest_local(), static_cast<float>(k / rate), cache, local);
      local_to_model(skeleton.parents(), local, model);
      const glm::mat4& m = model[static_cast<std::size_t>(root)];
      GroundFrame& g = ground[k];
      g.origin = glm::vec3(m[3].x, 0.0f, m[3].z);
      const glm::vec3 f = glm::vec3(m[0]) * schema.root_forward.x + glm::vec3(m[1]) * schema.root_forward.y + glm::vec3(m[2]) * schema.root_forward.z;
      const float len = std::sqrt(f.x * f.x + f.z * f.z);
      if (!(len > 1e-6f) || !std::isfinite(len)) {
        return Error{file + ": clip '" + clip.name() + "' key " + std::to_string(k) + ": the root's forward axis (/root_forward) points straight up or down, so it has no facing on the ground"};
      }
      g.facing = glm::vec3(f.x / len, 0.0f, f.z / len);
      g.side = glm::vec3(g.facing.z, 0.0f, -g.facing.x);
      for (std::size_t t = 0; t < tracked.size(); ++t) positions[std::size_t{k} * tracked.size() + t] = glm::vec3(model[static_cast<std::size_t>(tracked[t])][3]);
    }
    // Searchable keys: a key before and after for the differences, every trajectory offset inside
    // the kept keys, outside every excluded range.
    const long first = static_cast<long>(schema.skip_first_keys) + std::max(1L, max_behind);
    const long last = static_cast<long>(keys) - 1 - std::max(1L, max_ahead);
    const auto half_rate = static_cast<float>(rate / 2.0);
    for (long kl = first; kl <= last; ++kl) {
      const auto k = static_cast<std::uint32_t>(kl);
      const double t_s = k / rate;
      if (std::any_of(schema.exclude.begin(), schema.exclude.end(), [&](const MotionTimeRange& r) { return in_range(r, clip.name(), t_s); })) continue;
      MotionFrame frame{static_cast<std::uint32_t>(ci), k, 0};
      for (const MotionTimeRange& r : schema.tag_ranges) {
        if (in_range(r, clip.name(), t_s)) {
          frame.tags |= 1u << static_cast<unsigned>(std::find(schema.tags.begin(), schema.tags.end(), r.tag) - schema.tags.begin());
        }
      }
      desc.frames.push_back(frame);
      const GroundFrame& g = ground[k];
      for (std::size_t c = 0; c < desc.channels.size(); ++c) {
        const MotionChannel& ch = desc.channels[c];
        const std::size_t slot = channel_slot[c];
        switch (ch.kind) {
          case MotionChannelKind::kBonePosition: {
            const glm::vec3 v = g.to_local(positions[std::size_t{k} * tracked.size() + slot] - g.origin);
            desc.raw_features.insert(desc.raw_features.end(), {v.x, v.y, v.z});
            break;
          }
          case MotionChannelKind::kBoneVelocity: {
            const glm::vec3 d = positions[std::size_t{k + 1} * tracked.size() + slot] - positions[std::size_t{k - 1} * tracked.size() + slot];
            const glm::vec3 v = g.to_local(d * half_rate);
            desc.raw_features.insert(desc.raw_features.end(), {v.x, v.y, v.z});
            break;
          }
          case MotionChannelKind::kTrajectoryPosition:
          case MotionChannelKind::kTrajectoryDirection:
            for (const float o : ch.offsets_s) {
              const auto m = static_cast<std::size_t>(kl + std::lround(static_cast<double>(o) * rate));
              const glm::vec3 v = g.to_local(ch.kind == MotionChannelKind::kTrajectoryPosition ? ground[m].origin - g.origin : ground[m].facing);
              desc.raw_features.insert(desc.raw_features.end(), {v.x, v.z});
            }
            break;
          case MotionChannelKind::kRootVelocity: {
            const glm::vec3 v = g.to_local((ground[k + 1].origin - ground[k - 1].origin) * half_rate);
            desc.raw_features.insert(desc.raw_features.end(), {v.x, v.z});
            break;
          }
        }
      }
    }
    if (progress) progress(ci + 1, clips.size());
  }
  const std::size_t n = desc.frames.size();
  if (n == 0) {
    return Error{file + ": no searchable frame: every clip is shorter than the keys its trajectory offsets, differences and skip_first_keys need, or excluded"};
  }
  std::vector<std::string> pointers;
  for (const MotionSchemaChannel& c : schema.channels) pointers.push_back(c.pointer);
  if (auto error = normalise_motion_features(desc, pointers)) return Error{file + ": " + error->message};
  Result<MotionDatabase> db = MotionDatabase::create(std::move(desc));
  if (!db) return Error{file + ": " + db.error().message};
  return db;
}

}  // namespace sinew
