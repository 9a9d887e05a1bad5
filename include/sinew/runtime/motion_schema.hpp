// The motion-matching schema: which channels a database's feature vectors hold, their weights and
// groups, the key rate, the root joint, tags and excluded ranges (docs/motion-matching.md, "The
// schema file"). Plain data: read from JSON by sinew/import/motion_schema_file.hpp, built into a
// database by sinew/offline/motion_database_build.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "sinew/runtime/motion_database.hpp"

namespace sinew {

struct MotionSchemaChannel {
  std::string name;
  MotionChannelKind kind = MotionChannelKind::kBonePosition;
  std::string joint;              // bone channels
  std::vector<float> offsets_s;   // trajectory channels, seconds (negative: the past)
  float weight = 1.0f;
  std::string group;              // empty: the channel's own name
  std::string pointer;            // its JSON pointer in the schema file ("/channels/2"), for errors
};

// Frames of clip `clip` (every clip when empty) whose time t satisfies from_s <= t <= to_s.
struct MotionTimeRange {
  std::string clip;
  double from_s = 0.0;
  double to_s = 0.0;
  std::string tag;                // tag ranges: the tag's name
  std::string pointer;
};

struct MotionSchema {
  std::string source;             // the file name errors start with
  float sample_rate_hz = 60.0f;   // keys sampled at k / rate from time 0
  std::string root_joint;         // its ground projection and facing make the character's ground frame
  glm::vec3 root_forward{0.0f, 0.0f, 1.0f};  // the root's facing axis in its own (model-rotated) axes
  std::uint32_t skip_first_keys = 0;          // keys dropped from every clip before anything else
  std::vector<MotionSchemaChannel> channels;
  std::vector<std::string> tags;  // in bit order
  std::vector<MotionTimeRange> tag_ranges;
  std::vector<MotionTimeRange> exclude;
};

}  // namespace sinew
