// The machine kind's editing description (sinew/graph/node_editing.hpp): each state plays a motion;
// a new machine has no states yet.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

extern const NodeEditing kMachineEditing = {{}, "states", "", {}, false, R"({"states": []})"};

}  // namespace sinew::graph::detail
