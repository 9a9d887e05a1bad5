// 'name': how messages quote a name (compile and bind errors). Overloads for std::string and C
// strings, so they win over std::quoted (found by argument-dependent lookup wherever <iomanip>
// is included).
#pragma once

#include <string>
#include <string_view>

namespace sinew::graph::detail {

inline std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }
inline std::string quoted(const std::string& s) { return "'" + s + "'"; }
inline std::string quoted(const char* s) { return quoted(std::string_view(s)); }

}  // namespace sinew::graph::detail
