// The layer kind's editing description (sinew/graph/node_editing.hpp): "base" and each layer's
// "motion"; a new layer node has no layers.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/base"};
}  // namespace

extern const NodeEditing kLayerEditing = {kFixedSlots, "layers", "/motion", {}, false, R"({"layers": []})"};

}  // namespace sinew::graph::detail
