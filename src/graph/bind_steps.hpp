// Internal: the parts of Binding::bind beyond clip names (bind_root_motion.cpp,
// bind_blend_space.cpp). Each returns the first error, naming the graph file and JSON pointer.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "sinew/graph/binding.hpp"

namespace sinew::graph {

struct BindSteps {
  static std::optional<Error> root_motion(Binding& b);
  static std::optional<Error> resolve_markers(Binding& b, std::size_t clip_node, const ClipSettingsDesc& settings,
                                              const std::string& path);
  static std::optional<Error> blend_spaces(Binding& b);
  static std::optional<Error> events(Binding& b);
  static std::optional<Error> sync_markers(Binding& b, std::size_t space);
  // bind_layers.cpp: mask weights, the layer root joint, additive references and baked clips.
  static std::optional<Error> layers(Binding& b);
  static std::optional<Error> ik(Binding& b);  // bind_ik.cpp
};

}  // namespace sinew::graph
