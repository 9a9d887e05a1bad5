// The additive kind's editing description (sinew/graph/node_editing.hpp): "base" and its own clip
// (its keys beside its name); a new one's reference is the first frame.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/base", ""};
constexpr const char* kClipOnlySlots[] = {""};
}  // namespace

extern const NodeEditing kAdditiveEditing = {kFixedSlots, "", "", kClipOnlySlots, false, R"({"reference": "first_frame"})"};

}  // namespace sinew::graph::detail
