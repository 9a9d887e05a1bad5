// Where a kind that keeps its own types stores them: its authored entries in
// GraphDesc::kind_items, its compiled nodes in Definition::kind_entries, its bound data in
// Binding::kind_bound, each a std::vector<T> in the kind's std::any slot. A kind's public
// accessors (for a kind X: X(desc), add_X, X_nodes, ...) are one line each over
// these.
#pragma once

#include <any>
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"

namespace sinew::graph::detail {

template <typename T>
std::span<const T> kind_items(const GraphDesc& desc, NodeKind kind) {
  const auto* items = std::any_cast<std::vector<T>>(&desc.kind_items[static_cast<std::size_t>(kind)]);
  return items != nullptr ? std::span<const T>(*items) : std::span<const T>();
}

// A new entry named `name` playing `input` (the kinds whose entries have one input).
template <typename T>
T& add_kind_item(GraphDesc& desc, NodeKind kind, std::string name, MotionDesc input) {
  std::any& slot = desc.kind_items[static_cast<std::size_t>(kind)];
  if (!slot.has_value()) slot = std::vector<T>{};
  T& item = std::any_cast<std::vector<T>&>(slot).emplace_back();
  item.name = std::move(name);
  item.input.push_back(std::move(input));
  return item;
}

inline MotionDesc kind_motion(NodeKind kind, std::string name) {
  MotionDesc m;
  m.kind = kind;
  m.name = std::move(name);
  return m;
}

template <typename T>
std::span<const T> kind_nodes(const Definition& definition, NodeKind kind) {
  const auto* nodes = definition.kind_entries<std::vector<T>>(kind);
  return nodes != nullptr ? std::span<const T>(*nodes) : std::span<const T>();
}

template <typename T>
std::span<const T> kind_bounds(const Binding& binding, NodeKind kind) {
  const auto* bound = binding.kind_bound<std::vector<T>>(kind);
  return bound != nullptr ? std::span<const T>(*bound) : std::span<const T>();
}

}  // namespace sinew::graph::detail
