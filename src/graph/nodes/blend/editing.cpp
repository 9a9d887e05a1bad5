// The blend kind's editing description (sinew/graph/node_editing.hpp): "from" and "to"; a new
// blend's parameter is empty and its range [0, 1].
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/from", "/to"};
}  // namespace

extern const NodeEditing kBlendEditing = {kFixedSlots, "", "", {}, false, R"({"parameter": "", "range": [0.0, 1.0]})"};

}  // namespace sinew::graph::detail
