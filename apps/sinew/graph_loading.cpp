#include "graph_loading.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "common/file_kind.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::cli {

Result<std::string> read_text(const std::string& file) {
  if (auto problem = files::not_regular_file(file)) return Error{file + ": " + *problem};
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file + ": cannot open"};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Result<LoadedGraph> load_bound_graph(const std::string& graph_file) {
  // parse + compile rather than load_definition: the Definition does not keep "clips_from".
  auto text = read_text(graph_file);
  if (!text) return text.error();
  auto desc = graph::parse_graph_json(*text, graph_file);
  if (!desc) return desc.error();
  auto definition = graph::compile(*desc, graph_file);
  if (!definition) return definition.error();
  auto shared = std::make_shared<const graph::Definition>(std::move(definition).value());
  if (shared->asset().empty()) return Error{graph_file + ": /asset: the graph names no asset"};
  const std::filesystem::path folder = std::filesystem::path(graph_file).parent_path();
  auto asset = import_asset(folder / shared->asset());
  if (!asset) return Error{graph_file + ": /asset: " + asset.error().message};
  // Each clip file's clips after the asset's, in the order listed (add_clips_from).
  std::vector<std::filesystem::path> clip_paths;
  for (const std::string& f : desc->clip_files) clip_paths.push_back(folder / f);
  for (const std::size_t i : distinct_files(clip_paths)) {  // a file listed twice is added once
    auto clips = import_asset(clip_paths[i]);
    if (!clips) return Error{graph_file + ": /clips_from/" + std::to_string(i) + ": " + clips.error().message};
    if (auto error = add_clips_from(*asset, *clips)) {
      return Error{graph_file + ": /clips_from/" + std::to_string(i) + ": " + error->message};
    }
  }
  LoadedGraph loaded;
  loaded.asset = std::make_unique<Asset>(std::move(asset).value());
  auto binding = graph::Binding::bind(shared, loaded.asset->skeleton, loaded.asset->clips);
  if (!binding) return binding.error();
  loaded.definition = std::move(shared);
  loaded.binding = std::make_shared<const graph::Binding>(std::move(binding).value());
  return loaded;
}

Result<graph::Script> load_script(const std::string& script_file, const graph::Definition& definition) {
  auto text = read_text(script_file);
  if (!text) return text.error();
  return graph::parse_script(*text, script_file, definition);
}

}  // namespace sinew::cli
