// The mirror kind's editing description (sinew/graph/node_editing.hpp): "input"; a new one mirrors
// across x.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/input"};
}  // namespace

extern const NodeEditing kMirrorEditing = {kFixedSlots, "", "", {}, false, R"({"axis": "x"})"};

}  // namespace sinew::graph::detail
