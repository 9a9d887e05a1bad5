// MotionDatabase: checking a description and deriving the normalised features and the search
// layout (docs/motion-matching.md, "Normalisation" and "Search").
#include "sinew/runtime/motion_database.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sinew {

std::uint32_t motion_channel_dims(MotionChannelKind kind, std::size_t offset_count) {
  switch (kind) {
    case MotionChannelKind::kBonePosition:
    case MotionChannelKind::kBoneVelocity: return 3;
    case MotionChannelKind::kTrajectoryPosition:
    case MotionChannelKind::kTrajectoryDirection: return static_cast<std::uint32_t>(2 * offset_count);
    case MotionChannelKind::kRootVelocity: return 2;
  }
  return 0;
}

const char* motion_channel_kind_name(MotionChannelKind kind) {
  switch (kind) {
    case MotionChannelKind::kBonePosition: return "bone_position";
    case MotionChannelKind::kBoneVelocity: return "bone_velocity";
    case MotionChannelKind::kTrajectoryPosition: return "trajectory_position";
    case MotionChannelKind::kTrajectoryDirection: return "trajectory_direction";
    case MotionChannelKind::kRootVelocity: return "root_velocity";
  }
  return "unknown";
}

std::uint64_t skeleton_fingerprint(const Skeleton& skeleton) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto byte = [&h](unsigned char b) {
    h ^= b;
    h *= 0x100000001b3ull;
  };
  for (std::size_t j = 0; j < skeleton.joint_count(); ++j) {
    const auto parent = static_cast<std::uint16_t>(skeleton.parents()[j]);
    byte(static_cast<unsigned char>(parent & 0xFF));
    byte(static_cast<unsigned char>(parent >> 8));
    for (const char c : skeleton.names()[j]) byte(static_cast<unsigned char>(c));
    byte(0);
  }
  return h;
}

namespace {

Error field_error(const std::string& field, const std::string& problem) { return Error{"motion database: " + field + ": " + problem}; }

}  // namespace

Result<MotionDatabase> MotionDatabase::create(MotionDatabaseDesc desc) {
  if (!(desc.sample_rate_hz > 0.0f) || !std::isfinite(desc.sample_rate_hz)) {
    return field_error("sample_rate_hz", std::to_string(desc.sample_rate_hz) + " is not a positive number");
  }
  {
    const glm::vec3 f = desc.root_forward;
    if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z) || !(std::abs(f.x * f.x + f.y * f.y + f.z * f.z - 1.0f) < 1e-3f)) {
      return field_error("root_forward", "not a unit vector");
    }
  }
  if (desc.channels.empty()) return field_error("channels", "none (a database needs at least one)");
  std::uint32_t dims = 0;
  for (std::size_t c = 0; c < desc.channels.size(); ++c) {
    const MotionChannel& ch = desc.channels[c];
    const std::string where = "channel " + std::to_string(c) + " ('" + ch.name + "')";
    if (ch.name.empty()) return field_error(where, "has no name");
    for (std::size_t o = 0; o < c; ++o) {
      if (desc.channels[o].name == ch.name) return field_error(where, "the name is used by channel " + std::to_string(o) + " too");
    }
    if (ch.dims != motion_channel_dims(ch.kind, ch.offsets_s.size()) || ch.dims == 0) {
      return field_error(where, std::string(motion_channel_kind_name(ch.kind)) + " with " + std::to_string(ch.offsets_s.size()) +
                                    " offsets cannot have " + std::to_string(ch.dims) + " dims");
    }
    if (ch.first_dim != dims) return field_error(where, "first_dim " + std::to_string(ch.first_dim) + ", expected " + std::to_string(dims));
    if (!(ch.weight > 0.0f) || !std::isfinite(ch.weight)) return field_error(where, "weight must be a positive number");
    for (const float o : ch.offsets_s) {
      if (!std::isfinite(o)) return field_error(where, "an offset is not finite");
    }
    dims += ch.dims;
    if (dims > kMotionMaxDims) return field_error("channels", "more than " + std::to_string(kMotionMaxDims) + " dims");
  }
  if (desc.mean.size() != dims || desc.scale.size() != dims) {
    return field_error("mean/scale", std::to_string(desc.mean.size()) + " and " + std::to_string(desc.scale.size()) +
                                         " values for " + std::to_string(dims) + " dims");
  }
  for (std::uint32_t d = 0; d < dims; ++d) {
    if (!std::isfinite(desc.mean[d])) return field_error("mean " + std::to_string(d), "not finite");
    if (!(desc.scale[d] > 0.0f) || !std::isfinite(desc.scale[d])) return field_error("scale " + std::to_string(d), "not a positive number");
  }
  if (desc.tag_names.size() > 32) return field_error("tags", std::to_string(desc.tag_names.size()) + " tags (at most 32)");
  if (desc.frames.empty()) return field_error("frames", "no searchable frame");
  if (desc.frames.size() >= kNoMotionFrame / kMotionMaxDims) return field_error("frames", "too many");
  const std::uint32_t tag_mask = desc.tag_names.size() == 32 ? 0xFFFFFFFFu : (1u << desc.tag_names.size()) - 1u;
  for (std::size_t f = 0; f < desc.frames.size(); ++f) {
    const MotionFrame& fr = desc.frames[f];
    const std::string where = "frame " + std::to_string(f);
    if (fr.clip >= desc.clips.size()) return field_error(where, "clip " + std::to_string(fr.clip) + " of " + std::to_string(desc.clips.size()));
    if (fr.key >= desc.clips[fr.clip].key_count) {
      return field_error(where, "key " + std::to_string(fr.key) + " past the clip's " + std::to_string(desc.clips[fr.clip].key_count));
    }
    if (f > 0) {
      const MotionFrame& prev = desc.frames[f - 1];
      if (fr.clip < prev.clip || (fr.clip == prev.clip && fr.key <= prev.key)) return field_error(where, "out of order (clips in order, keys increasing)");
    }
    if ((fr.tags & ~tag_mask) != 0) return field_error(where, "tag bits past the " + std::to_string(desc.tag_names.size()) + " tags");
  }
  const std::size_t n = desc.frames.size();
  if (desc.raw_features.size() != n * dims) {
    return field_error("features", std::to_string(desc.raw_features.size()) + " floats for " + std::to_string(n) + " frames of " +
                                       std::to_string(dims) + " dims");
  }
  for (std::size_t i = 0; i < desc.raw_features.size(); ++i) {
    if (!std::isfinite(desc.raw_features[i])) {
      return field_error("frame " + std::to_string(i / dims), "feature " + std::to_string(i % dims) + " is not finite");
    }
  }

  MotionDatabase db;
  db.dims_ = dims;
  db.frame_count_ = static_cast<std::uint32_t>(n);
  db.normalised_.resize(n * dims);
  for (std::size_t f = 0; f < n; ++f) {
    for (std::uint32_t d = 0; d < dims; ++d) {
      db.normalised_[f * dims + d] = (desc.raw_features[f * dims + d] - desc.mean[d]) * desc.scale[d];
    }
  }
  std::vector<double> variance(dims, 0.0), mean(dims, 0.0);
  for (std::size_t f = 0; f < n; ++f)
    for (std::uint32_t d = 0; d < dims; ++d) mean[d] += static_cast<double>(db.normalised_[f * dims + d]);
  for (std::uint32_t d = 0; d < dims; ++d) mean[d] /= static_cast<double>(n);
  for (std::size_t f = 0; f < n; ++f) {
    for (std::uint32_t d = 0; d < dims; ++d) {
      const double x = static_cast<double>(db.normalised_[f * dims + d]) - mean[d];
      variance[d] += x * x;
    }
  }
  db.bound_order_.resize(dims);
  for (std::uint32_t d = 0; d < dims; ++d) db.bound_order_[d] = d;
  std::stable_sort(db.bound_order_.begin(), db.bound_order_.end(), [&](std::uint32_t a, std::uint32_t b) { return variance[a] > variance[b]; });
  db.bound_position_.resize(dims);
  for (std::uint32_t k = 0; k < dims; ++k) db.bound_position_[db.bound_order_[k]] = k;
  const std::uint32_t blocks = (db.frame_count_ + kMotionBlockFrames - 1) / kMotionBlockFrames;
  db.block_count_ = blocks;
  const std::uint32_t large = db.large_box_count();
  const std::size_t small_groups = (blocks + kMotionBoxLanes - 1) / kMotionBoxLanes;
  const std::size_t large_groups = (large + kMotionBoxLanes - 1) / kMotionBoxLanes;
  constexpr float kFar = 3e38f;  // padding lanes: a box no query is inside or near
  db.blocks_.resize(std::size_t{blocks} * dims * kMotionBlockFrames);
  db.small_lo_.assign(small_groups * dims * kMotionBoxLanes, kFar);
  db.small_hi_.assign(small_groups * dims * kMotionBoxLanes, kFar);
  db.large_lo_.assign(large_groups * dims * kMotionBoxLanes, kFar);
  db.large_hi_.assign(large_groups * dims * kMotionBoxLanes, kFar);
  db.block_tags_any_.assign(blocks, 0u);
  db.block_tags_all_.assign(blocks, 0xFFFFFFFFu);
  for (std::uint32_t b = 0; b < blocks; ++b) {
    const std::uint32_t l = b / kMotionBoxBlocks;
    for (std::uint32_t i = 0; i < kMotionBlockFrames; ++i) {
      const std::size_t f = std::min<std::size_t>(std::size_t{b} * kMotionBlockFrames + i, n - 1);
      db.block_tags_any_[b] |= desc.frames[f].tags;
      db.block_tags_all_[b] &= desc.frames[f].tags;
      for (std::uint32_t d = 0; d < dims; ++d) {
        const float v = db.normalised_[f * dims + d];
        db.blocks_[(std::size_t{b} * dims + d) * kMotionBlockFrames + i] = v;
        const bool first_of_block = i == 0;
        const bool first_of_large = first_of_block && b % kMotionBoxBlocks == 0;
        float& lo = db.small_lo_[db.lane_index(b, d)];
        float& hi = db.small_hi_[db.lane_index(b, d)];
        lo = first_of_block ? v : std::min(lo, v);
        hi = first_of_block ? v : std::max(hi, v);
        float& large_lo = db.large_lo_[db.lane_index(l, d)];
        float& large_hi = db.large_hi_[db.lane_index(l, d)];
        large_lo = first_of_large ? v : std::min(large_lo, v);
        large_hi = first_of_large ? v : std::max(large_hi, v);
      }
    }
  }
  db.clip_first_frame_.assign(desc.clips.size() + 1, db.frame_count_);
  for (std::size_t f = n; f-- > 0;) db.clip_first_frame_[desc.frames[f].clip] = static_cast<std::uint32_t>(f);
  for (std::size_t c = desc.clips.size(); c-- > 0;) {
    db.clip_first_frame_[c] = std::min(db.clip_first_frame_[c], db.clip_first_frame_[c + 1]);
  }
  db.desc_ = std::move(desc);
  return db;
}

int MotionDatabase::find_channel(const std::string& name) const {
  for (std::size_t c = 0; c < desc_.channels.size(); ++c) {
    if (desc_.channels[c].name == name) return static_cast<int>(c);
  }
  return -1;
}

std::uint32_t MotionDatabase::next_frame(std::uint32_t frame) const {
  if (frame + 1 >= frame_count_) return kNoMotionFrame;
  const MotionFrame& a = desc_.frames[frame];
  const MotionFrame& b = desc_.frames[frame + 1];
  return (a.clip == b.clip && b.key == a.key + 1) ? frame + 1 : kNoMotionFrame;
}

std::uint32_t MotionDatabase::frame_of(std::uint32_t clip, std::uint32_t key) const {
  if (clip >= desc_.clips.size()) return kNoMotionFrame;
  const auto begin = desc_.frames.begin() + clip_first_frame_[clip];
  const auto end = desc_.frames.begin() + clip_first_frame_[clip + 1];
  const auto it = std::lower_bound(begin, end, key, [](const MotionFrame& f, std::uint32_t k) { return f.key < k; });
  if (it == end || it->key != key) return kNoMotionFrame;
  return static_cast<std::uint32_t>(it - desc_.frames.begin());
}

std::optional<Error> MotionDatabase::normalise(std::span<const float> raw, std::span<float> normalised) const {
  for (const MotionChannel& ch : desc_.channels) {
    for (std::uint32_t i = 0; i < ch.dims; ++i) {
      const std::uint32_t d = ch.first_dim + i;
      if (!std::isfinite(raw[d])) return Error{"motion query: channel '" + ch.name + "' component " + std::to_string(i) + " is not finite"};
      normalised[d] = (raw[d] - desc_.mean[d]) * desc_.scale[d];
    }
  }
  return std::nullopt;
}

}  // namespace sinew
