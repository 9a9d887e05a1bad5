// The two bone ik kind's editing description (sinew/graph/node_editing.hpp): "input"; a new one's
// joints are empty, its target at the origin, its pole +z.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/input"};
}  // namespace

extern const NodeEditing kTwoBoneIkEditing = {kFixedSlots, "", "", {}, false, R"({"root": "", "mid": "", "end": "", "target": [0.0, 0.0, 0.0], "pole": [0.0, 0.0, 1.0]})"};

}  // namespace sinew::graph::detail
