// Internal to src/editor: one operation in progress. An operation touches top-level keys through
// an Edit, which remembers their values (and node ids) before the first change; commit() logs the
// step, an Edit dropped without commit() puts everything back.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sinew/editor/document.hpp"

namespace sinew::editor {

class Edit {
 public:
  Edit(Document& document, std::string label) : d_(document), label_(std::move(label)) {}
  Edit(const Edit&) = delete;
  Edit& operator=(const Edit&) = delete;
  ~Edit();

  const json& doc() const { return d_.doc_; }
  Document& document() { return d_; }
  // The top-level value `key`, to change (created null when absent).
  json& top(const std::string& key);
  // Entry `index` of the array `key`, to change in place (its array keeps its length and order
  // in this edit, unless top/array/erase/ids take the whole key later).
  json& entry(const std::string& key, std::size_t index);
  // The array `key` (created empty when absent; an error when it is not an array).
  json* array(const std::string& key);
  void erase(const std::string& key);
  // The ids of the items array `key` (touched with it).
  std::vector<NodeId>& ids(const std::string& key);
  NodeId new_id() { return d_.next_id_++; }
  // Logs the step (nothing when no value changed).
  void commit();

 private:
  struct Before {
    std::optional<json> value;
    std::optional<std::vector<NodeId>> ids;
  };
  void touch(const std::string& key);

  Document& d_;
  std::string label_;
  std::map<std::string, Before> before_;
  std::map<std::pair<std::string, std::size_t>, json> entry_before_;
  bool done_ = false;
};

// The JSON object at `pointer` inside `root` (nullptr when there is none or it is no object).
json* object_at(json& root, const std::string& pointer);
const json* object_at(const json& root, const std::string& pointer);

}  // namespace sinew::editor
