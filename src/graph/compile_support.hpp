// Internal to compile*.cpp: the error thrown while compiling, name lookups and the checks the
// version 1 and version 2 parts share.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/graph/param_names.hpp"

namespace sinew::graph::detail {

// Thrown inside the compiler only; compile() turns it into an Error.
struct CompileError {
  std::string path;
  std::string message;
};

[[noreturn]] inline void fail(std::string path, std::string message) {
  throw CompileError{std::move(path), std::move(message)};
}

inline std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// Name -> index of the first item of that name, over names that outlive it (the GraphDesc's).
// Lookups are O(1), so duplicate checks and references stay linear in the graph's size.
class NameIndex {
 public:
  template <typename T>
  explicit NameIndex(const std::vector<T>& items) : NameIndex(items, &T::name) {}
  template <typename T>
  NameIndex(const std::vector<T>& items, std::string T::*key) {
    index_.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) index_.emplace(items[i].*key, static_cast<std::uint32_t>(i));
  }
  std::optional<std::uint32_t> find(std::string_view name) const {
    const auto it = index_.find(name);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }

 private:
  std::unordered_map<std::string_view, std::uint32_t> index_;
};

// `name` is a float or int parameter; `what` names its user in the message ("blend").
void check_number_parameter(const GraphDesc& desc, const ParamNames& names, const std::string& name,
                            const std::string& path, const char* what);
// A clip motion's playback keys: speed finite, start time >= 0 (paths under `base`).
void check_clip_playback(const MotionDesc& clip, const std::string& base);
// Version 2 (compile_locomotion.cpp): blend space `b`, and the "clips" settings with the unit.
void check_blend_space(const GraphDesc& desc, const ParamNames& names, const NameIndex& space_names, std::size_t b);
void check_clip_settings(const GraphDesc& desc);
// Events of the "clips" settings (compile_events.cpp): names, times, weights; returns the graph's
// event names, each once, in order of first appearance.
std::vector<std::string> check_events(const GraphDesc& desc);

// Layers (compile_layers.cpp): the Definition's masks (named ones, then inline ones in file
// order) and, per declared layer entry and additive, its mask and weight.
struct LayerPlan {
  std::vector<MaskNode> masks;
  std::vector<std::vector<std::uint32_t>> entry_masks;  // [layer][entry] -> mask index or kNoMask
  std::vector<std::vector<NodeWeight>> entry_weights;   // [layer][entry]
  std::vector<std::uint32_t> additive_masks;
  std::vector<NodeWeight> additive_weights;
};
// Checks masks, layers and additives apart from the motions they name (Compiler::check_layer_motions
// checks those).
LayerPlan check_layers(const GraphDesc& desc, const ParamNames& names);
// A weight: a float/int parameter (`what` names its user) or a finite number.
NodeWeight check_weight(const GraphDesc& desc, const ParamNames& names, const WeightDesc& weight,
                        const std::string& path, const char* what);

}  // namespace sinew::graph::detail
