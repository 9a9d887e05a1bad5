// The asset a graph file plays: the file its "asset" names with the clips of its "clips_from"
// entries added, matched by joint name or retargeted (docs/graph-format.md, "Clips from other
// files"). Shared by the CLI (`sinew graph`, `sinew view GRAPH.json`) and the Python module.
#pragma once

#include <filesystem>
#include <optional>

#include "sinew/graph/definition.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::cli {

// Imports `definition`'s asset and each of its clips_from files (paths relative to the folder of
// `graph_file`, as are retarget profiles), in the order listed, a file listed again added once at
// its first entry. Errors start with `graph_file` and the JSON pointer of the entry at fault
// ("/asset", "/clips_from/N", "/clips_from/N/retarget").
// Then the motion-matching databases its "motion_matchers" entries name (load_motion_databases).
Result<Asset> import_graph_asset(const std::filesystem::path& graph_file, const graph::Definition& definition);

// Adds to `asset.motion_databases` each database `definition`'s "motion_matchers" entries name
// that is not there yet (by source string): a "database" file (relative to the graph file) read
// and checked against the asset's skeleton, or a "schema" file built on the asset's clips (all of
// them, in the asset's order: docs/motion-matching.md). Errors start with `graph_file` and the
// entry's JSON pointer ("/motion_matchers/0/database: ...").
std::optional<Error> load_motion_databases(const std::filesystem::path& graph_file, const graph::Definition& definition, Asset& asset);

}  // namespace sinew::cli
