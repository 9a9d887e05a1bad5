// The motion matchers kind's editing description (sinew/graph/node_editing.hpp): a leaf (it plays
// its database's clips, no input); a new one names no schema yet and asks for no velocity.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

extern const NodeEditing kMotionMatchersEditing = {{}, "", "", {}, false, R"({"schema": "", "velocity": [0.0, 0.0, 0.0]})"};

}  // namespace sinew::graph::detail
