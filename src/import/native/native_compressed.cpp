// The kind-7 sections of a .sinew file decoded and matched to its clips (native_compressed.hpp).
#include "sinew/import/native_compressed.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "native_bytes.hpp"
#include "sinew/import/native.hpp"

namespace sinew {

Result<NativeCompressedClips> decode_compressed_clips(std::span<const std::byte> bytes,
                                                      const std::filesystem::path& file_name, const Asset& asset,
                                                      const ImportLimits& limits) {
  const std::string file = file_name.string();
  if (bytes.size() > limits.max_file_bytes) {
    return Error{file + ": " + std::to_string(bytes.size()) + " bytes exceed the limit of " + std::to_string(limits.max_file_bytes)};
  }
  Result<NativeContainer> container = parse_native_container(bytes, file);
  if (!container) return container.error();
  NativeCompressedClips out;
  out.twin.assign(asset.clips.size(), kNoCompressedClip);
  std::size_t next_clip = 0;  // sections come in clip order: a match is searched from here on
  const std::vector<NativeSection>& sections = container->sections;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    if (sections[i].kind != static_cast<std::uint32_t>(NativeSectionKind::kCompressedClip)) continue;
    const std::string where = file + ": section " + std::to_string(i) + " (" + native::kind_name(sections[i].kind) +
                              ", payload at byte " + std::to_string(sections[i].offset) + "): ";
    Result<CompressedClip> clip = CompressedClip::from_bytes(sections[i].payload, asset.skeleton.joint_count());
    if (!clip) return Error{where + clip.error().message};
    std::size_t c = next_clip;
    while (c < asset.clips.size() && asset.clips[c].name() != clip->name()) ++c;
    if (c == asset.clips.size()) {
      return Error{where + "compressed clip '" + clip->name() + "' matches no clip of the file" +
                   (next_clip > 0 ? " after clip " + asset.clip_label(next_clip - 1) +
                                        " (kind-7 sections come in clip order, at most one per clip)"
                                  : std::string())};
    }
    out.twin[c] = out.clips.size();
    out.clips.push_back(std::move(clip).value());
    next_clip = c + 1;
  }
  return out;
}

Result<NativeCompressedClips> load_compressed_clips(const std::filesystem::path& file, const Asset& asset,
                                                    const ImportLimits& limits) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return Error{file.string() + ": cannot read it: " + ec.message()};
  if (size > limits.max_file_bytes) {
    return Error{file.string() + ": " + std::to_string(size) + " bytes exceed the limit of " + std::to_string(limits.max_file_bytes)};
  }
  std::ifstream in(file, std::ios::binary);
  std::vector<std::byte> bytes(static_cast<std::size_t>(size));
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()))) {
    return Error{file.string() + ": cannot read it" + (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string())};
  }
  return decode_compressed_clips(bytes, file, asset, limits);
}

}  // namespace sinew
