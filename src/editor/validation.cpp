// The loader's first error, placed on a node and a field.
#include "sinew/editor/validation.hpp"

#include <string>

#include "sinew/graph/load.hpp"

namespace sinew::editor {

namespace {

constexpr const char* kSource = "graph";

}  // namespace

Issue place_error(const Document& d, const std::string& message, const std::string& source) {
  Issue issue;
  std::string rest = message.rfind(source + ": ", 0) == 0 ? message.substr(source.size() + 2) : message;
  const std::size_t colon = rest.find(": ");
  if (rest.empty() || rest[0] != '/' || colon == std::string::npos) {
    issue.message = rest;
    return issue;
  }
  issue.pointer = rest.substr(0, colon);
  issue.message = rest.substr(colon + 2);
  issue.field = issue.pointer;
  // "/<items_key>/<index>/<field...>" lies in a node.
  const std::size_t second = issue.pointer.find('/', 1);
  if (second == std::string::npos) return issue;
  const std::string key = issue.pointer.substr(1, second - 1);
  const std::size_t third = issue.pointer.find('/', second + 1);
  const std::string index = issue.pointer.substr(second + 1, third == std::string::npos ? std::string::npos : third - second - 1);
  if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos || index.size() > 9) return issue;
  const NodeId node = d.at(key, std::stoul(index));
  if (node == kGraph) return issue;
  issue.node = node;
  issue.field = third == std::string::npos ? std::string() : issue.pointer.substr(third);
  return issue;
}

std::optional<Issue> validate(const Document& d) {
  const auto loaded = graph::load_definition_from_string(d.data().dump(-1, ' ', false, json::error_handler_t::replace), kSource);
  if (loaded) return std::nullopt;
  return place_error(d, loaded.error().message, kSource);
}

}  // namespace sinew::editor
