// The side panels of `sinew edit`: the palette of node kinds, the property panel of the selected
// node (slots with clip and node pickers, a machine's states and transitions, a blend space's
// samples with a point editor, a layer node's layers, every other key as JSON), the parameters
// with live sliders, and the legend of the keys the editor and this graph use.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "edit_canvas.hpp"
#include "sinew/editor/document.hpp"
#include "sinew/graph/instance.hpp"

namespace sinew::cli {

struct PanelContext {
  editor::Document& doc;
  EditCanvas& canvas;
  graph::Instance* instance;            // the live graph, or null
  const graph::Binding* current_binding;  // the live graph's binding when it is the document's, or null
  const Skeleton* skeleton;               // the asset's, for the mask editor's joint tree (or null)
  std::vector<std::string> clip_names;  // the asset's clips, for the pickers
  std::string message;                  // set by an operation that failed
};

void draw_palette(PanelContext& c);
void draw_properties(PanelContext& c, editor::NodeId id);
void draw_parameters(PanelContext& c);
void draw_legend(const editor::Document& doc);

// A one-line text field that applies on Enter: true with `out` set then.
bool text_field(const char* label, const std::string& current, std::string& out, float width = 0.0f);
// The JSON a user typed: the value when it parses, else the text as a string.
editor::json typed_json(const std::string& text);

}  // namespace sinew::cli
