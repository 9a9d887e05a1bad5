#include "graph_asset.hpp"

#include <string>
#include <vector>

#include "retarget_clips.hpp"
#include "sinew/graph/nodes/motion_matchers.hpp"
#include "sinew/import/motion_database_file.hpp"
#include "sinew/import/motion_schema_file.hpp"
#include "sinew/offline/motion_database_build.hpp"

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
    const std::string& source = entries[i].source_profile;
    if (auto error = add_retargeted_clips(*asset, asset_path.string(), *clips, clip_paths[i].string(), setting,
                                          {at, at + "/retarget", at + "/source_profile"},
                                          source.empty() ? std::string() : (folder / source).string())) {
      return *error;
    }
  }
  if (auto error = load_motion_databases(graph_file, definition, *asset)) return *error;
  return asset;
}

std::optional<Error> load_motion_databases(const std::filesystem::path& graph_file, const graph::Definition& definition, Asset& asset) {
  const std::filesystem::path folder = graph_file.parent_path();
  for (const graph::MotionMatchersNode& n : graph::motion_matchers_nodes(definition)) {
    bool loaded = false;
    for (const NamedMotionDatabase& named : asset.motion_databases) loaded = loaded || named.source == n.source;
    if (loaded) continue;
    const std::string at = graph_file.string() + ": " + n.json_path + (n.from_database ? "/database: " : "/schema: ");
    const std::filesystem::path file = folder / n.source;
    Result<MotionDatabase> db = Error{};
    if (n.from_database) {
      db = read_motion_database(file, &asset.skeleton);
    } else {
      auto schema = load_motion_schema(file);
      if (!schema) return Error{at + schema.error().message};
      db = build_motion_database(*schema, asset.skeleton, asset.clips);
    }
    if (!db) return Error{at + db.error().message};
    asset.motion_databases.push_back({n.source, std::make_shared<const MotionDatabase>(std::move(db).value())});
  }
  return std::nullopt;
}

}  // namespace sinew::cli
