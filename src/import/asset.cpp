#include "sinew/import/asset.hpp"

#include <algorithm>
#include <charconv>
#include <new>

#include "common/file_kind.hpp"
#include "common/utf8.hpp"
#include "sinew/import/native.hpp"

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

namespace {

// One warning per file for names that are not valid UTF-8 (an FBX saved in a legacy code page):
// they are kept as they are, so that clips and graphs still find them by name.
void warn_invalid_names(Asset& asset) {
  std::size_t count = 0;
  std::string first;
  auto check = [&](std::string_view kind, std::size_t index, const std::string& name) {
    if (utf8::valid(name)) return;
    if (count++ == 0) first = std::string(kind) + " " + std::to_string(index) + " '" + utf8::escape_invalid(name) + "'";
  };
  for (std::size_t j = 0; j < asset.skeleton.joint_count(); ++j) check("joint", j, asset.skeleton.names()[j]);
  for (std::size_t c = 0; c < asset.clips.size(); ++c) check("clip", c, asset.clips[c].name());
  for (std::size_t m = 0; m < asset.meshes.size(); ++m) check("mesh", m, asset.meshes[m].name);
  for (std::size_t m = 0; m < asset.materials.size(); ++m) check("material", m, asset.materials[m].name);
  for (std::size_t i = 0; i < asset.images.size(); ++i) check("image", i, asset.images[i].name);
  if (count > 0) {
    asset.warnings.push_back(asset.source.string() + ": " + std::to_string(count) +
                             " names are not valid UTF-8 (the first: " + first +
                             "); JSON output writes their invalid bytes as \\xNN");
  }
}

}  // namespace

std::vector<std::size_t> distinct_files(const std::vector<std::filesystem::path>& files) {
  std::vector<std::size_t> out;
  std::vector<std::filesystem::path> seen;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::path key = std::filesystem::weakly_canonical(files[i], ec);
    if (ec) key = files[i].lexically_normal();
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(std::move(key));
    out.push_back(i);
  }
  return out;
}

Result<Asset> import_asset(const std::filesystem::path& file, const ImportOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    return Error{file.string() + ": is a folder, not a model file (name a file in it: .glb, .gltf, .fbx, .dae, .bvh, ...)"};
  }
  // A FIFO or a device would block or never end in open() / read(): what the path is, first.
  if (auto problem = files::not_regular_file(file)) return Error{file.string() + ": " + *problem};
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // The importers check every size before they allocate for it; these catches are the last line,
  // so that whatever slips through still names the file rather than ending the caller.
  try {
    Result<Asset> asset = ext == ".sinew"                   ? import_native(file, options)
                          : ext == ".gltf" || ext == ".glb" ? import_gltf(file, options)
                                                            : import_with_assimp(file, options);
    if (asset) warn_invalid_names(*asset);
    return asset;
  } catch (const std::bad_alloc&) {
    return Error{file.string() + ": out of memory while importing it"};
  } catch (const std::exception& e) {
    return Error{file.string() + ": import failed: " + e.what()};
  }
}

}  // namespace sinew
