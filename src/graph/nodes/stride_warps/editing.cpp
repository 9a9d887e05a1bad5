// The stride warps kind's editing description (sinew/graph/node_editing.hpp): "input"; a new one
// asks for 0 m/s, with an empty pelvis and no legs.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/input"};
}  // namespace

extern const NodeEditing kStrideWarpsEditing = {kFixedSlots, "", "", {}, false, R"({"speed": 0.0, "pelvis": "", "legs": []})"};

}  // namespace sinew::graph::detail
