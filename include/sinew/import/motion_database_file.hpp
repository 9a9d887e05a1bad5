// The motion-matching database file: a .sinew container holding the skeleton it was built for
// (section 1) and one motion-database section (kind 8), every count and size checked before it is
// allocated, the payload version, and the skeleton's fingerprint checked against the skeleton it
// is loaded for (docs/motion-matching.md, "The database file").
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sinew/runtime/motion_database.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew {

inline constexpr std::uint32_t kMotionDatabaseVersion = 2;  // of the section's payload; others are rejected

// The file's bytes: `skeleton` (which must be the one the database was built for) and `db`.
Result<std::vector<std::byte>> encode_motion_database(const MotionDatabase& db, const Skeleton& skeleton);
Result<std::size_t> write_motion_database(const std::filesystem::path& file, const MotionDatabase& db, const Skeleton& skeleton);

// The database in `bytes`; when `made_for` is given, fails unless the database was built for a
// skeleton with the same joint names and parents. Errors start with `file_name`.
Result<MotionDatabase> decode_motion_database(std::span<const std::byte> bytes, const std::string& file_name,
                                              const Skeleton* made_for = nullptr);
// Reads `file` (at most `max_file_bytes`) and decodes it.
Result<MotionDatabase> read_motion_database(const std::filesystem::path& file, const Skeleton* made_for = nullptr,
                                            std::uint64_t max_file_bytes = std::uint64_t{1} << 31);

// Fails, naming `file_name`, unless `db` was built for `skeleton` (joint count and fingerprint).
std::optional<Error> check_motion_database_skeleton(const MotionDatabase& db, const Skeleton& skeleton, const std::string& file_name);

}  // namespace sinew
