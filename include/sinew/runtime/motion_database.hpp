// MotionDatabase: the in-memory form of a motion-matching database (docs/motion-matching.md): per
// searchable frame its clip, key and tags, its raw feature vector, and the normalised features laid
// out for the search (blocks of 16 frames, dimension-major, with bounding boxes). Immutable once
// created; built offline (sinew/offline/motion_database_build.hpp) or read from a file
// (sinew/import/motion_database_file.hpp). No files here.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew {

// What a channel measures (docs/motion-matching.md, "Channels"). The numbers are stored in files.
enum class MotionChannelKind : std::uint32_t {
  kBonePosition = 1,         // 3 dims: a joint's position in the character's ground frame
  kBoneVelocity = 2,         // 3 dims: its velocity (central difference), in the ground frame
  kTrajectoryPosition = 3,   // 2 dims per offset: the ground point at t + offset, in the ground frame
  kTrajectoryDirection = 4,  // 2 dims per offset: the facing at t + offset, in the ground frame
  kRootVelocity = 5,         // 2 dims: the ground point's velocity, in the ground frame
};

// Dimensions of one channel of `kind` with `offset_count` trajectory offsets.
std::uint32_t motion_channel_dims(MotionChannelKind kind, std::size_t offset_count);
// "bone_position", ... (the schema's "type" strings); "unknown" for other values.
const char* motion_channel_kind_name(MotionChannelKind kind);

struct MotionChannel {
  std::string name;                // unique within the database
  MotionChannelKind kind = MotionChannelKind::kBonePosition;
  std::string joint;               // bone channels: the joint's name; empty otherwise
  std::vector<float> offsets_s;    // trajectory channels: seconds from the frame (negative: past)
  float weight = 1.0f;             // > 0
  std::string group;               // channels of one group share one scale (empty: its own name)
  std::uint32_t first_dim = 0;     // where its dims start in a feature vector
  std::uint32_t dims = 0;
};

// One searchable frame: key `key` (time key / sample_rate_hz) of clip `clip`, and its tags (bit i
// set: tag i of MotionDatabase::tag_names).
struct MotionFrame {
  std::uint32_t clip = 0;
  std::uint32_t key = 0;
  std::uint32_t tags = 0;
};

struct MotionClipInfo {
  std::string name;
  float duration_s = 0.0f;
  std::uint32_t key_count = 0;  // keys sampled (at sample_rate_hz, from time 0)
};

// What the database is made of, before the search layout is derived from it.
struct MotionDatabaseDesc {
  float sample_rate_hz = 60.0f;
  std::string root_joint;
  glm::vec3 root_forward{0.0f, 0.0f, 1.0f};  // the root's facing axis in its own axes, unit length
  std::uint32_t skeleton_joint_count = 0;
  std::uint64_t skeleton_fingerprint = 0;  // skeleton_fingerprint() of the skeleton it was made for
  std::vector<MotionChannel> channels;     // in feature-vector order, dims contiguous
  std::vector<float> mean;                 // per dim: the mean subtracted
  std::vector<float> scale;                // per dim: weight / group scale, multiplied after
  std::vector<std::string> tag_names;      // at most 32
  std::vector<MotionClipInfo> clips;
  std::vector<MotionFrame> frames;         // searchable frames, clips in order, keys increasing per clip
  std::vector<float> raw_features;         // frames x dims, row-major, unnormalised
};

inline constexpr std::uint32_t kMotionBlockFrames = 16;  // frames per small box and SIMD block
inline constexpr std::uint32_t kMotionBoxBlocks = 8;     // small boxes per large box (128 frames)
inline constexpr std::uint32_t kMotionBoxLanes = 8;      // boxes whose bounds are computed together
inline constexpr std::uint32_t kMotionMaxDims = 1024;
inline constexpr std::uint32_t kNoMotionFrame = 0xFFFFFFFFu;

// FNV-1a (64 bits) over every joint in order: its parent index as two little-endian bytes
// (0xFFFF for none), its name's bytes, then one zero byte. Databases record the one they were
// built for; loading against another skeleton fails.
std::uint64_t skeleton_fingerprint(const Skeleton& skeleton);

class MotionDatabase {
 public:
  MotionDatabase() = default;

  // Checks `desc` (channel dims contiguous and covering the vector, finite means and positive
  // finite scales, frames in order and in range, finite raw features, at most 32 tags) and derives
  // the normalised features and the boxes. Errors name the field.
  static Result<MotionDatabase> create(MotionDatabaseDesc desc);

  const MotionDatabaseDesc& desc() const { return desc_; }
  std::uint32_t dims() const { return dims_; }
  std::uint32_t frame_count() const { return frame_count_; }
  std::span<const MotionChannel> channels() const { return desc_.channels; }
  std::span<const MotionFrame> frames() const { return desc_.frames; }
  // The index of channel `name`, or -1.
  int find_channel(const std::string& name) const;

  // Frame `frame`'s raw / normalised feature vector (dims() floats).
  std::span<const float> raw_features(std::uint32_t frame) const {
    return std::span<const float>(desc_.raw_features).subspan(std::size_t{frame} * dims_, dims_);
  }
  std::span<const float> features(std::uint32_t frame) const {
    return std::span<const float>(normalised_).subspan(std::size_t{frame} * dims_, dims_);
  }
  // The frame playing on from `frame` (the next key of the same clip), or kNoMotionFrame when that
  // key is not searchable (the clip's end, an excluded range).
  std::uint32_t next_frame(std::uint32_t frame) const;
  // The database frame of key `key` of clip `clip`, or kNoMotionFrame.
  std::uint32_t frame_of(std::uint32_t clip, std::uint32_t key) const;

  // normalised[d] = (raw[d] - mean[d]) * scale[d] in float arithmetic, for a query. Fails, naming
  // the channel and component, when a raw value is not finite. Both spans hold dims() floats.
  std::optional<Error> normalise(std::span<const float> raw, std::span<float> normalised) const;

  // The search layout. Block b holds frames [16 b, 16 b + 16): block_features(b)[d * 16 + i] is
  // dimension d of frame 16 b + i (padding frames past the end repeat the last frame). Its box:
  // box_min(b, d) <= every frame's dimension d <= box_max(b, d). Large box L covers blocks
  // [8 L, 8 L + 8) and bounds them the same way.
  std::uint32_t block_count() const { return block_count_; }
  std::uint32_t large_box_count() const { return (block_count_ + kMotionBoxBlocks - 1) / kMotionBoxBlocks; }
  const float* block_features(std::uint32_t block) const { return blocks_.data() + std::size_t{block} * dims_ * kMotionBlockFrames; }
  float box_min(std::uint32_t block, std::uint32_t d) const { return small_lo_[lane_index(block, d)]; }
  float box_max(std::uint32_t block, std::uint32_t d) const { return small_hi_[lane_index(block, d)]; }
  float large_box_min(std::uint32_t box, std::uint32_t d) const { return large_lo_[lane_index(box, d)]; }
  float large_box_max(std::uint32_t box, std::uint32_t d) const { return large_hi_[lane_index(box, d)]; }
  // The order box bounds sum the dims in: by decreasing variance of the normalised values over
  // the database (ties: lower dim first), so that a bound passes the best cost early.
  std::span<const std::uint32_t> bound_order() const { return bound_order_; }
  // The boxes in lanes of eight for the search: boxes 8 g .. 8 g + 7, dimension bound_order()[k]
  // at [k * 8 + lane] of the group's dims() x 8 floats. Lanes past the last box hold 3e38 as both
  // bounds, so that their distance bound is infinite.
  const float* small_box_lanes_min(std::uint32_t group) const { return small_lo_.data() + std::size_t{group} * dims_ * kMotionBoxLanes; }
  const float* small_box_lanes_max(std::uint32_t group) const { return small_hi_.data() + std::size_t{group} * dims_ * kMotionBoxLanes; }
  const float* large_box_lanes_min(std::uint32_t group) const { return large_lo_.data() + std::size_t{group} * dims_ * kMotionBoxLanes; }
  const float* large_box_lanes_max(std::uint32_t group) const { return large_hi_.data() + std::size_t{group} * dims_ * kMotionBoxLanes; }
  // Per block: the OR and the AND of its frames' tags.
  std::uint32_t block_tags_any(std::uint32_t block) const { return block_tags_any_[block]; }
  std::uint32_t block_tags_all(std::uint32_t block) const { return block_tags_all_[block]; }

 private:
  MotionDatabaseDesc desc_;
  std::uint32_t dims_ = 0;
  std::uint32_t frame_count_ = 0;
  std::uint32_t block_count_ = 0;
  std::vector<float> normalised_;  // frames x dims
  std::vector<float> blocks_;      // block_count x dims x 16
  std::size_t lane_index(std::uint32_t box, std::uint32_t d) const {
    return (std::size_t{box / kMotionBoxLanes} * dims_ + bound_position_[d]) * kMotionBoxLanes + box % kMotionBoxLanes;
  }
  std::vector<std::uint32_t> bound_order_, bound_position_;  // the order and its inverse
  std::vector<float> small_lo_, small_hi_, large_lo_, large_hi_;  // in lanes of eight boxes
  std::vector<std::uint32_t> block_tags_any_, block_tags_all_;
  std::vector<std::uint32_t> clip_first_frame_;  // per clip: its first database frame; clip_count + 1
};

// A database an application loaded or built for an animation graph, under the name the graph file
// gives it (a "motion_matchers" entry's "database" or "schema" string, as written). Shared: the
// graph's binding points at it, and copies of the holder share it.
struct NamedMotionDatabase {
  std::string source;
  std::shared_ptr<const MotionDatabase> database;
};

}  // namespace sinew
