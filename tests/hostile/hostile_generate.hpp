// The entries of the hostile corpus too big to commit (deep nesting, huge counts), written into a
// directory at test time, and files derived from assets/ (a truncated or patched FBX).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sinew::test {

struct GeneratedEntry {
  std::string kind;      // as the folders of tests/data/hostile: gltf, bvh, collada, fbx, graph, script, ...
  std::filesystem::path file;
  std::string expected;  // substring the output must contain, or "OK" when the command must succeed
};

// Writes every generated entry into `dir` (which exists) and lists them.
std::vector<GeneratedEntry> generate_hostile_entries(const std::filesystem::path& dir);

}  // namespace sinew::test
