// Loading an animation graph for the CLI: the graph file, the asset it names (relative to the
// graph file), the binding of the two, and parameter scripts. Shared by `sinew graph` and
// `sinew view GRAPH.json`.
#pragma once

#include <memory>
#include <string>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/script.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::cli {

// A graph bound to the asset it names. The asset is heap-held: the binding points into it.
struct LoadedGraph {
  std::unique_ptr<Asset> asset;
  std::shared_ptr<const graph::Definition> definition;
  std::shared_ptr<const graph::Binding> binding;
};

// Loads `graph_file`, imports the asset it names (a path relative to the graph file), adds the
// clips of the files in its "clips_from" list (relative to the graph file too; by joint name or
// retargeted: import_graph_asset) and binds them. Errors name the file (and the JSON path for graph errors).
Result<LoadedGraph> load_bound_graph(const std::string& graph_file);

// The whole file as text, or "<file>: cannot open".
Result<std::string> read_text(const std::string& file);

// A parameter script file ({"events":[...]}, graph/script.hpp) checked against `definition`.
Result<graph::Script> load_script(const std::string& script_file, const graph::Definition& definition);

}  // namespace sinew::cli
