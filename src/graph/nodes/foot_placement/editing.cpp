// The foot placement kind's editing description (sinew/graph/node_editing.hpp): "input"; a new
// one's pelvis is empty and it has no legs.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/input"};
}  // namespace

extern const NodeEditing kFootPlacementEditing = {kFixedSlots, "", "", {}, false, R"({"pelvis": "", "legs": []})"};

}  // namespace sinew::graph::detail
