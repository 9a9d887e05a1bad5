// The orientation warps kind's editing description (sinew/graph/node_editing.hpp): "input"; a new
// one has angle 0, an empty pelvis and no spine joints.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/input"};
}  // namespace

extern const NodeEditing kOrientationWarpsEditing = {kFixedSlots, "", "", {}, false, R"({"angle": 0.0, "pelvis": "", "spine": []})"};

}  // namespace sinew::graph::detail
