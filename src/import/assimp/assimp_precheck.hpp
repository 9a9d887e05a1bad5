// Internal: checks run on a file's bytes before Assimp sees them, so that the common hostile
// inputs (deep nesting that would overflow Assimp's recursive parsers, declared counts that make
// it allocate without bytes behind them, values that trip its asserts) get a precise error
// naming the file, the line or byte, the item and the limit. Each check is a streaming scan with
// no recursion; memory is proportional to the nesting depth and the number of accessors.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::assimp_detail {

// Reads the file (at most limits.max_file_bytes) and runs the check of its format, found from
// its bytes ("HIERARCHY", "Kaydara FBX Binary", "<COLLADA", "FBXHeaderExtension") or else its
// extension. Formats without a check pass.
std::optional<Error> precheck_for_assimp(const std::filesystem::path& file, const ImportLimits& limits);

// One format each; `path` is the name used in the messages.
std::optional<Error> precheck_bvh(std::string_view text, const std::string& path, const ImportLimits& limits);
std::optional<Error> precheck_collada(std::string_view text, const std::string& path, const ImportLimits& limits);
std::optional<Error> precheck_fbx_binary(std::string_view bytes, const std::string& path, const ImportLimits& limits);
std::optional<Error> precheck_fbx_ascii(std::string_view text, const std::string& path, const ImportLimits& limits);
std::optional<Error> precheck_obj(std::string_view text, const std::string& path, const ImportLimits& limits);

// Helpers shared by the checks.
namespace precheck {
inline std::uint64_t sat_mul(std::uint64_t a, std::uint64_t b) {
  return a != 0 && b > UINT64_MAX / a ? UINT64_MAX : a * b;
}
inline std::uint64_t sat_add(std::uint64_t a, std::uint64_t b) { return b > UINT64_MAX - a ? UINT64_MAX : a + b; }
inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// FBX Model objects and their "OO" connections, as both FBX scans collect them. `where` is the
// "line N" / "byte N" of a connection, for the message.
struct FbxLinks {
  struct Link {
    std::uint64_t child, parent;
    std::string where;
  };
  std::vector<std::uint64_t> models;
  std::vector<Link> links;
};

// Assimp 5.2.5's FBXConverter::ConvertNodes recurses from object 0 through the Models connected
// to it, once per path: the Model hierarchy reachable from 0 must be acyclic, at most
// max_hierarchy_depth deep, and expand to at most max_nodes nodes; at most max_nodes Models.
std::optional<Error> check_fbx_models(const FbxLinks& links, const std::string& path, const ImportLimits& limits);
}  // namespace precheck

}  // namespace sinew::assimp_detail
