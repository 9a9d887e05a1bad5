// The bone-mask editor of `sinew edit` (docs/editor.md, "Masks"): a mask (a named one of the
// top-level "masks", or a layer's inline one) edited on the asset's joint tree: its branch (a
// joint's "branch" button), its blend depth, and per joint a listed weight (the "joints" entries);
// beside each joint the weight the runtime computed for it at bind (Binding::mask_weights), when
// the graph playing is the document's.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "edit_panels.hpp"
#include "sinew/editor/document.hpp"
#include "sinew/graph/binding.hpp"

namespace sinew::cli {

// Lists `joint` in the "joints" of the mask object at `pointer` inside node `owner`'s entry
// (kGraph: `pointer` is in the document, "/masks/0") with `weight`, replacing its entry, or, for
// nothing, unlists it ("joints" goes when it is left empty). One undo step.
editor::Status set_mask_joint(editor::Document& doc, editor::NodeId owner, const std::string& pointer, const std::string& joint,
                              std::optional<double> weight);

// The per-joint weights the binding computed for the mask at `document_pointer` ("/masks/0",
// "/layers/0/layers/1/mask"), or nothing (no such mask in `current`, or no binding).
std::optional<std::span<const float>> live_mask_weights(const graph::Binding* current, const std::string& document_pointer);

// The editor of one mask (see above); `document_pointer` is where it is in the whole file.
void mask_editor(PanelContext& c, editor::NodeId owner, const std::string& pointer, const std::string& document_pointer);
// The panel of the named masks: each one's editor, add (by name) and remove.
void draw_masks(PanelContext& c);

}  // namespace sinew::cli
