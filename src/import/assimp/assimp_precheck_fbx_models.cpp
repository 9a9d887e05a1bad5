// The FBX Model hierarchy check shared by the binary and ASCII FBX pre-checks (see
// assimp_precheck.hpp): Kahn's algorithm over the Models reachable from object 0, counting
// each Model's depth and the number of paths that reach it (how often Assimp converts it).
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "assimp_precheck.hpp"

namespace sinew::assimp_detail::precheck {

std::optional<Error> check_fbx_models(const FbxLinks& links, const std::string& path, const ImportLimits& limits) {
  if (links.models.size() > limits.max_nodes) {
    return Error{path + ": " + std::to_string(links.models.size()) + " Model objects, more than " + std::to_string(limits.max_nodes) +
                 " (limit max_nodes)"};
  }
  const std::unordered_set<std::uint64_t> models(links.models.begin(), links.models.end());
  // Parent -> model children (the links Assimp follows), the scene root being object 0.
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> children;
  for (std::size_t i = 0; i < links.links.size(); ++i) {
    const FbxLinks::Link& l = links.links[i];
    if (models.count(l.child) != 0 && (l.parent == 0 || models.count(l.parent) != 0)) children[l.parent].push_back(i);
  }
  // The Models reachable from 0, and how many links into each come from reachable parents.
  std::unordered_map<std::uint64_t, std::size_t> pending;
  std::vector<std::uint64_t> stack{0};
  std::unordered_set<std::uint64_t> seen{0};
  while (!stack.empty()) {
    const std::uint64_t id = stack.back();
    stack.pop_back();
    auto it = children.find(id);
    if (it == children.end()) continue;
    for (std::size_t li : it->second) {
      const std::uint64_t c = links.links[li].child;
      ++pending[c];
      if (seen.insert(c).second) stack.push_back(c);
    }
  }
  struct State {
    std::uint64_t depth = 0, paths = 0;
  };
  std::unordered_map<std::uint64_t, State> state;
  state[0] = {0, 1};
  std::vector<std::uint64_t> ready{0};
  std::uint64_t total = 0;
  std::size_t done = 0;
  while (!ready.empty()) {
    const std::uint64_t id = ready.back();
    ready.pop_back();
    ++done;
    const State here = state[id];
    auto it = children.find(id);
    if (it == children.end()) continue;
    for (std::size_t li : it->second) {
      const FbxLinks::Link& l = links.links[li];
      State& s = state[l.child];
      s.depth = std::max(s.depth, here.depth + 1);
      s.paths = sat_add(s.paths, here.paths);
      total = sat_add(total, here.paths);
      if (s.depth > limits.max_hierarchy_depth) {
        return Error{path + ": " + l.where + ": the Model hierarchy of its connections nests deeper than " +
                     std::to_string(limits.max_hierarchy_depth) + " levels (limit max_hierarchy_depth)"};
      }
      if (total > limits.max_nodes) {
        return Error{path + ": " + l.where + ": the Model connections expand to more than " + std::to_string(limits.max_nodes) +
                     " scene nodes (limit max_nodes)"};
      }
      if (--pending[l.child] == 0) ready.push_back(l.child);
    }
  }
  if (done < seen.size()) {
    for (const FbxLinks::Link& l : links.links) {
      auto p = pending.find(l.child);
      if (p != pending.end() && p->second > 0 && seen.count(l.parent) != 0 && models.count(l.child) != 0) {
        return Error{path + ": " + l.where + ": the Model connections form a cycle (Assimp 5.2.5 would recurse without end)"};
      }
    }
  }
  return std::nullopt;
}

}  // namespace sinew::assimp_detail::precheck
