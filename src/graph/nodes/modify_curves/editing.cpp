// The modify curves kind's editing description (sinew/graph/node_editing.hpp): "input"; a new one
// modifies no curve yet.
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const char* kFixedSlots[] = {"/input"};
}  // namespace

extern const NodeEditing kModifyCurvesEditing = {kFixedSlots, "", "", {}, false, R"({"curves": []})"};

}  // namespace sinew::graph::detail
