// The canonical form of a graph file, as the editor saves it (docs/editor.md, "Canonical form"):
// object keys in one documented order, a value on one line when it fits in 120 columns, else
// one member or element per line, two spaces per level, a final newline.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sinew::editor {

// The line width a one-line value must fit in, its indentation and key included.
inline constexpr std::size_t kCanonicalLineWidth = 120;

// `document` (any JSON value) in the canonical form, ending in a newline.
std::string canonical_json(const nlohmann::json& document);

// True when key `a` is written before key `b` in an object (the order of docs/editor.md).
bool canonical_key_less(std::string_view a, std::string_view b);

}  // namespace sinew::editor
