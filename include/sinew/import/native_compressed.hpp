// The compressed clips of a .sinew file: its kind-7 sections (written by `sinew convert --keys
// compressed`) decoded with CompressedClip::from_bytes and matched to the file's clips.
//
// How a section finds its clip: the kind-7 sections come in clip order, one for each clip the
// compressor brought within its tolerance (a clip it could not is written raw and has none).
// Each carries the name of the clip it compresses, and is matched to the first clip after the
// previous section's clip whose name is the same. A section that matches no clip is an error.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/compressed_clip.hpp"

namespace sinew {

inline constexpr std::size_t kNoCompressedClip = static_cast<std::size_t>(-1);

struct NativeCompressedClips {
  std::vector<CompressedClip> clips;  // one per kind-7 section, in file order
  std::vector<std::size_t> twin;      // per clip of the asset: its index in `clips`, or kNoCompressedClip
  // The compressed twin of the asset's clip `clip`, or nullptr when the file holds that clip raw only.
  const CompressedClip* twin_of(std::size_t clip) const {
    return clip < twin.size() && twin[clip] != kNoCompressedClip ? &clips[twin[clip]] : nullptr;
  }
};

// The kind-7 sections of `bytes` (a .sinew file whose decoded Asset is `asset`), each validated
// against `asset`'s skeleton and matched to one of its clips. A file without kind-7 sections gives
// none (every twin kNoCompressedClip). Errors name `file_name`, the section (index, payload offset)
// and what is wrong: the container's, from_bytes's, or a section that matches no clip.
Result<NativeCompressedClips> decode_compressed_clips(std::span<const std::byte> bytes,
                                                      const std::filesystem::path& file_name, const Asset& asset,
                                                      const ImportLimits& limits = {});
// Reads `file` and decodes its compressed clips; `asset` is import_native(file).
Result<NativeCompressedClips> load_compressed_clips(const std::filesystem::path& file, const Asset& asset,
                                                    const ImportLimits& limits = {});

}  // namespace sinew
