// The Edit transaction and the command log's replay.
#include "edit.hpp"

#include <utility>

namespace sinew::editor {

void Edit::touch(const std::string& key) {
  if (before_.count(key) != 0) return;
  Before b;
  if (d_.doc_.contains(key)) b.value = d_.doc_[key];
  // Entries changed in place before: the whole value as it was.
  for (auto it = entry_before_.begin(); it != entry_before_.end();) {
    if (it->first.first != key) {
      ++it;
      continue;
    }
    (*b.value)[it->first.second] = std::move(it->second);
    it = entry_before_.erase(it);
  }
  if (const auto* ids = d_.ids_of(key)) b.ids = *ids;
  before_.emplace(key, std::move(b));
}

json& Edit::top(const std::string& key) {
  touch(key);
  return d_.doc_[key];
}

json& Edit::entry(const std::string& key, std::size_t index) {
  if (before_.count(key) == 0 && entry_before_.count({key, index}) == 0) entry_before_.emplace(std::make_pair(key, index), d_.doc_[key][index]);
  return d_.doc_[key][index];
}

json* Edit::array(const std::string& key) {
  touch(key);
  json& v = d_.doc_[key];
  if (v.is_null()) v = json::array();
  return v.is_array() ? &v : nullptr;
}

void Edit::erase(const std::string& key) {
  touch(key);
  d_.doc_.erase(key);
}

std::vector<NodeId>& Edit::ids(const std::string& key) {
  touch(key);
  d_.invalidate_places();  // the caller changes them next
  return d_.ids_[key];
}

void Edit::commit() {
  Command command{label_, {}};
  for (auto& [place, before] : entry_before_) {
    Change c;
    c.key = place.first;
    c.index = place.second;
    c.before = std::move(before);
    c.after = d_.doc_[c.key][c.index];
    if (c.before == c.after) continue;
    command.changes.push_back(std::move(c));
  }
  for (auto& [key, before] : before_) {
    Change c;
    c.key = key;
    c.before = std::move(before.value);
    if (d_.doc_.contains(key)) c.after = d_.doc_[key];
    c.ids_before = std::move(before.ids);
    if (const auto* ids = d_.ids_of(key)) c.ids_after = *ids;
    if (c.before == c.after && c.ids_before == c.ids_after) continue;
    command.changes.push_back(std::move(c));
  }
  done_ = true;
  d_.invalidate_places();
  if (command.changes.empty()) return;
  d_.log_.resize(d_.done_);
  d_.log_.push_back(std::move(command));
  d_.done_ = d_.log_.size();
  ++d_.revision_;
}

Edit::~Edit() {
  if (done_) return;
  d_.invalidate_places();
  for (auto& [place, before] : entry_before_) d_.doc_[place.first][place.second] = std::move(before);
  for (auto& [key, before] : before_) {
    if (before.value) {
      d_.doc_[key] = std::move(*before.value);
    } else {
      d_.doc_.erase(key);
    }
    if (before.ids) {
      d_.ids_[key] = std::move(*before.ids);
    } else {
      d_.ids_.erase(key);
    }
  }
}

void Document::apply(const Command& command, bool forward) {
  invalidate_places();
  // Entry changes first, then whole values, when redoing; the reverse when undoing.
  const std::size_t n = command.changes.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Change& c = command.changes[forward ? k : n - 1 - k];
    if (c.index != Change::kWhole) {
      doc_[c.key][c.index] = forward ? *c.after : *c.before;
      continue;
    }
    const auto& value = forward ? c.after : c.before;
    const auto& ids = forward ? c.ids_after : c.ids_before;
    if (value) {
      doc_[c.key] = *value;
    } else {
      doc_.erase(c.key);
    }
    if (ids) {
      ids_[c.key] = *ids;
    } else {
      ids_.erase(c.key);
    }
  }
  ++revision_;
}

bool Document::undo() {
  if (!can_undo()) return false;
  apply(log_[--done_], false);
  return true;
}

bool Document::redo() {
  if (!can_redo()) return false;
  apply(log_[done_++], true);
  return true;
}

std::string Document::undo_label() const { return can_undo() ? log_[done_ - 1].label : std::string(); }

json* object_at(json& root, const std::string& pointer) {
  if (pointer.empty()) return root.is_object() ? &root : nullptr;
  try {
    const json::json_pointer p(pointer);
    if (!root.contains(p)) return nullptr;
    json& v = root.at(p);
    return v.is_object() ? &v : nullptr;
  } catch (const json::exception&) {
    return nullptr;
  }
}

const json* object_at(const json& root, const std::string& pointer) {
  return object_at(const_cast<json&>(root), pointer);
}

}  // namespace sinew::editor
