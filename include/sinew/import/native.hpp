// The native `.sinew` file: an Asset (skeleton, skins, clips, meshes, materials, images) in a
// versioned little-endian container of sections, loaded with one read and every offset and
// size validated. Specification: docs/clip-formats.md, "The .sinew format".
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/import/asset.hpp"

namespace sinew {

inline constexpr std::uint16_t kNativeVersionMajor = 1;  // readers reject another major version
inline constexpr std::uint16_t kNativeVersionMinor = 0;  // and accept any minor (unknown sections are skipped)

enum class NativeSectionKind : std::uint32_t {
  kSkeleton = 1,        // exactly one
  kSkin = 2,            // one per skin, in Asset::skins order
  kClip = 3,            // one per clip, in Asset::clips order (source keys or reduced keys)
  kMesh = 4,            // one per mesh
  kMaterials = 5,       // at most one: every material
  kImages = 6,          // at most one: every image, decoded RGBA8
  kCompressedClip = 7,  // opaque payload of the compressed-clip codec; not read by import_native
  kMotionDatabase = 8,  // a motion-matching database (docs/motion-matching.md); not read by import_native
};

// One section of a validated container: its kind and its payload, a view into the file's bytes.
struct NativeSection {
  std::uint32_t kind = 0;
  std::uint32_t flags = 0;
  std::uint64_t offset = 0;  // of the payload, from the start of the file
  std::span<const std::byte> payload;
};

struct NativeContainer {
  std::uint16_t version_major = 0;
  std::uint16_t version_minor = 0;
  std::vector<NativeSection> sections;  // in table order
};

// Checks the header and the section table of `bytes` (magic, version, sizes, every section
// inside the file, aligned, not overlapping) without reading any payload. Errors name
// `file_name` and the field. The sections view `bytes`.
Result<NativeContainer> parse_native_container(std::span<const std::byte> bytes, std::string_view file_name);

// How a clip section's keys came about, recorded in the file (informative for readers).
struct NativeClipOrigin {
  bool reduced = false;           // keys dropped by reduce_keys
  float tolerance_m = 0;          // its settings, when reduced
  float virtual_vertex_distance_m = 0;
};

// An extra section written as given (the compressed-clip codec's kCompressedClip blobs).
struct NativeExtraSection {
  std::uint32_t kind = 0;
  std::vector<std::byte> payload;
};

struct NativeWriteOptions {
  bool meshes = true;  // skins, meshes, materials and images; false writes skeleton and clips only
  std::vector<NativeClipOrigin> clip_origins;  // empty, or one per clip of the asset
  std::vector<NativeExtraSection> extra_sections;
};

// The bytes of a .sinew file holding `asset`. Fails on an asset the format cannot hold (more than
// 2^32 - 1 elements in one array, clip_origins of the wrong size).
Result<std::vector<std::byte>> encode_native(const Asset& asset, const NativeWriteOptions& options = {});
// encode_native written to `file`; errors name the file.
Result<std::size_t> write_native(const std::filesystem::path& file, const Asset& asset,
                                 const NativeWriteOptions& options = {});

// An Asset from the bytes of a .sinew file, every field checked against the section holding it,
// the limits and the skeleton (joint, skin, material, image and vertex indices in range). Errors
// name `file_name`, the section and the field. Unknown and compressed-clip sections are skipped
// (a warning for unknown kinds).
Result<Asset> decode_native(std::span<const std::byte> bytes, const std::filesystem::path& file_name,
                            const ImportOptions& options = {});
// Reads `file` with one read and decodes it (import_asset does this for `.sinew`).
Result<Asset> import_native(const std::filesystem::path& file, const ImportOptions& options = {});

}  // namespace sinew
