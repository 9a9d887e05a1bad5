// Reading a motion-matching schema from JSON (docs/motion-matching.md, "The schema file"): every
// field checked, errors naming the file and the JSON pointer.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sinew/runtime/motion_schema.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew {

// Parses and checks a schema; errors start with `file_name` and give the JSON pointer of the field.
Result<MotionSchema> parse_motion_schema(std::string_view json_text, const std::string& file_name);
// Reads `file` (at most 16 MiB) and parses it.
Result<MotionSchema> load_motion_schema(const std::filesystem::path& file);

}  // namespace sinew
