// The clip kind's editing description (sinew/graph/node_editing.hpp): clips have no entries of
// their own (a slot plays a clip by name): no slots, no new entry.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

extern const NodeEditing kClipEditing = {{}, "", "", {}, false, nullptr};

}  // namespace sinew::graph::detail
