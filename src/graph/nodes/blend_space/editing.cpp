// The blend space kind's editing description (sinew/graph/node_editing.hpp): each sample plays a
// clip; a new space has no parameters and no samples.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

extern const NodeEditing kBlendSpaceEditing = {{}, "samples", "", {}, true, R"({"parameters": [], "samples": []})"};

}  // namespace sinew::graph::detail
