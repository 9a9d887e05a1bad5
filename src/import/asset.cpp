#include "sinew/import/asset.hpp"

#include <algorithm>
#include <charconv>

namespace sinew {

std::optional<std::size_t> Asset::find_clip(std::string_view name) const {
  for (std::size_t i = 0; i < clips.size(); ++i) {
    if (clips[i].name() == name) return i;
  }
  if (name.size() > 1 && name[0] == '#') {
    std::size_t index = 0;
    const char* end = name.data() + name.size();
    auto [ptr, ec] = std::from_chars(name.data() + 1, end, index);
    if (ec == std::errc() && ptr == end && index < clips.size()) return index;
  }
  return std::nullopt;
}

std::string Asset::clip_label(std::size_t clip) const {
  const std::string& name = clips[clip].name();
  return name.empty() ? "#" + std::to_string(clip) : name;
}

Result<Asset> import_asset(const std::filesystem::path& file, const ImportOptions& options) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".gltf" || ext == ".glb") return import_gltf(file, options);
  return import_with_assimp(file, options);
}

}  // namespace sinew
