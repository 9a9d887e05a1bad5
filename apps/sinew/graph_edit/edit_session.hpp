// One file open in `sinew edit` (docs/editor.md): the editor model, the asset its graph names,
// and the live graph the character plays. Every change of the document is validated; a valid one
// is compiled, bound and swapped in (parameters kept by name), an invalid one keeps the last valid
// graph playing and its error is placed on its node. Saving, autosave beside the file and the
// detection of changes made to the file by others. No UI here.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sinew/editor/document.hpp"
#include "sinew/editor/validation.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/import/asset.hpp"

namespace sinew::cli {

class EditSession {
 public:
  // Opens `file`: a missing file starts an empty graph playing `new_asset`; a file that is not
  // JSON opens empty with its error kept in load_error() (the file is not overwritten until a
  // save); shape and meaning errors open the document with the error shown.
  static Result<std::unique_ptr<EditSession>> open(const std::filesystem::path& file, const std::string& new_asset);

  editor::Document& document() { return document_; }
  const editor::Document& document() const { return document_; }
  const std::filesystem::path& file() const { return file_; }
  const std::string& load_error() const { return load_error_; }

  // Validates and, when valid, swaps the rebuilt graph into the live instance. Call once a frame:
  // it does the work only when the document's revision moved.
  void refresh();
  // The current problem, placed (nothing when the graph is live and current).
  const std::optional<editor::Issue>& issue() const { return issue_; }
  // The live graph (null until a valid one was built), and the time its last rebuild took.
  graph::Instance* instance() { return instance_.get(); }
  const graph::Binding* binding() const { return binding_.get(); }
  const Asset* asset() const { return asset_.get(); }
  double last_rebuild_ms() const { return last_rebuild_ms_; }
  std::size_t rebuilds() const { return rebuilds_; }

  // Imports the asset the document names (and its clips_from files), when it is not loaded yet.
  std::optional<Error> load_asset();

  // Writes the canonical text to the file. The message says what happened ("saved", "saved
  // with an error: ..."); errors are the file's.
  Result<std::string> save();
  bool dirty() const { return document_.revision() != saved_revision_; }
  // Writes "<file>.autosave" when the document changed since the last autosave and `period`
  // has passed; removed by save().
  void autosave(std::chrono::steady_clock::time_point now, std::chrono::seconds period);
  std::filesystem::path autosave_path() const;
  // True once the file on disk differs from what this session last read or wrote.
  bool changed_on_disk();
  // Reads the file again (a new document: the undo log starts over).
  std::optional<Error> reload();

 private:
  // Imports the asset of `definition` (graph_asset.hpp) when its asset or clips_from changed.
  std::optional<Error> ensure_asset(const graph::Definition& definition);

  std::filesystem::path file_;
  editor::Document document_ = editor::Document::empty("");
  std::string load_error_;
  std::string disk_text_;  // the file's bytes as last read or written
  std::uint64_t built_revision_ = static_cast<std::uint64_t>(-1);
  std::uint64_t saved_revision_ = 0;
  std::uint64_t autosaved_revision_ = 0;
  std::chrono::steady_clock::time_point last_autosave_{};
  std::optional<editor::Issue> issue_;
  std::string asset_key_;  // asset and clip files of the loaded asset
  std::unique_ptr<Asset> asset_;
  std::shared_ptr<const graph::Binding> binding_;
  std::unique_ptr<graph::Instance> instance_;
  double last_rebuild_ms_ = 0.0;
  std::size_t rebuilds_ = 0;
};

}  // namespace sinew::cli
