#include "graph_loading.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "common/file_kind.hpp"
#include "graph_asset.hpp"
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
  auto definition = graph::load_definition(graph_file);
  if (!definition) return definition.error();
  auto shared = std::make_shared<const graph::Definition>(std::move(definition).value());
  auto asset = import_graph_asset(graph_file, *shared);
  if (!asset) return asset.error();
  LoadedGraph loaded;
  loaded.asset = std::make_unique<Asset>(std::move(asset).value());
  auto binding = graph::Binding::bind(shared, loaded.asset->skeleton, loaded.asset->clips, loaded.asset->meshes, loaded.asset->motion_databases);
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
