// Parameter name -> index in O(1), built once per parameter list (by compile, and kept by each
// Definition), so that loading, scripts and tools never scan the list per name.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include "sinew/graph/desc.hpp"

namespace sinew::graph {

class ParamNames {
 public:
  ParamNames() = default;
  // The first parameter of each name wins (compile rejects duplicates); at most 65535 entries.
  explicit ParamNames(std::span<const ParamDesc> params);

  // Index of the parameter called `name`.
  std::optional<std::uint16_t> find(std::string_view name) const;
  std::size_t size() const { return index_.size(); }

 private:
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, std::uint16_t, Hash, std::equal_to<>> index_;
};

}  // namespace sinew::graph
