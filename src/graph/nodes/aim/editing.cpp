// The aim kind's editing description (sinew/graph/node_editing.hpp): "input"; a new one's chain is
// empty and its target +z.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/input"};
}  // namespace

extern const NodeEditing kAimEditing = {kFixedSlots, "", "", {}, false, R"({"chain": [], "target": [0.0, 0.0, 1.0]})"};

}  // namespace sinew::graph::detail
