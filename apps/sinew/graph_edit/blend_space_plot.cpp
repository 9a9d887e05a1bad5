// The blend-space plot's data: the binding's layout when it is the document's, else the file's.
#include "blend_space_plot.hpp"

namespace sinew::cli {

using editor::json;

BlendSpacePlot blend_space_plot(const editor::Document& doc, editor::NodeId space, const graph::Binding* current) {
  BlendSpacePlot plot;
  const json& e = doc.entry(space);
  const json samples = e.contains("samples") && e["samples"].is_array() ? e["samples"] : json::array();
  plot.two_d = e.contains("parameters") && e["parameters"].is_array() && e["parameters"].size() == 2;
  if (current != nullptr) {
    const auto spaces = current->definition().blend_spaces();
    for (std::size_t i = 0; i < spaces.size(); ++i) {
      if (spaces[i].name != doc.name(space) || spaces[i].sample_count != samples.size()) continue;
      const graph::BlendSpaceLayout& layout = current->blend_space_layout(i);
      plot.bound = true;
      plot.two_d = spaces[i].axis_count == 2;
      plot.points = layout.positions;
      plot.triangles = layout.triangles;
      plot.order = layout.order;
      return plot;
    }
  }
  for (const json& s : samples) {
    const json p = s.is_object() && s.contains("position") ? s["position"] : json();
    std::array<double, 2> at{0.0, 0.0};
    if (p.is_number()) at[0] = p.get<double>();
    for (std::size_t a = 0; p.is_array() && a < p.size() && a < 2; ++a) {
      if (p[a].is_number()) at[a] = p[a].get<double>();
    }
    plot.points.push_back(at);
  }
  return plot;
}

}  // namespace sinew::cli
