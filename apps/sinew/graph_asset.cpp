#include "graph_asset.hpp"

#include <string>
#include <vector>

#include "retarget_clips.hpp"

namespace sinew::cli {

Result<Asset> import_graph_asset(const std::filesystem::path& graph_file, const graph::Definition& definition) {
  const std::string graph = graph_file.string();
  if (definition.asset().empty()) return Error{graph + ": /asset: the graph names no asset"};
  const std::filesystem::path folder = graph_file.parent_path();
  const std::filesystem::path asset_path = folder / definition.asset();
  auto asset = import_asset(asset_path);
  if (!asset) return Error{graph + ": /asset: " + asset.error().message};
  const std::span<const graph::ClipFileDesc> entries = definition.clip_files();
  std::vector<std::filesystem::path> clip_paths;
  for (const graph::ClipFileDesc& entry : entries) clip_paths.push_back(folder / entry.path);
  for (const std::size_t i : distinct_files(clip_paths)) {
    const std::string at = graph + ": /clips_from/" + std::to_string(i);
    auto clips = import_asset(clip_paths[i]);
    if (!clips) return Error{at + ": " + clips.error().message};
    const std::string& retarget = entries[i].retarget;
    if (retarget.empty()) {
      if (auto error = add_clips_from(*asset, *clips)) return Error{at + ": " + error->message};
      continue;
    }
    // A profile is relative to the graph file, like the clip files; "humanoid" is the auto map.
    const std::string setting = retarget == "humanoid" ? retarget : (folder / retarget).string();
    if (auto error = add_retargeted_clips(*asset, asset_path.string(), *clips, clip_paths[i].string(), setting,
                                          {at, at + "/retarget"})) {
      return *error;
    }
  }
  return asset;
}

}  // namespace sinew::cli
