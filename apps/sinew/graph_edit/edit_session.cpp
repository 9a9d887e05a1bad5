// EditSession: validation, rebuild and swap, saving, autosave, external changes.
#include "edit_session.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "graph_asset.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::cli {
namespace {

std::optional<std::string> read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<Error> write_file(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temp = file.string() + ".saving";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) return Error{file.string() + ": cannot write"};
  }
  std::error_code ec;
  std::filesystem::rename(temp, file, ec);
  if (ec) return Error{file.string() + ": cannot replace the file: " + ec.message()};
  return std::nullopt;
}

}  // namespace

Result<std::unique_ptr<EditSession>> EditSession::open(const std::filesystem::path& file, const std::string& new_asset) {
  auto s = std::make_unique<EditSession>();
  s->file_ = file;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    if (new_asset.empty()) return Error{file.string() + ": no such file (give --asset to start a new graph)"};
    s->document_ = editor::Document::empty(new_asset);
    s->saved_revision_ = static_cast<std::uint64_t>(-1);  // never saved: dirty
    return s;
  }
  if (!std::filesystem::is_regular_file(file, ec)) return Error{file.string() + ": not a regular file"};
  auto text = read_file(file);
  if (!text) return Error{file.string() + ": cannot open"};
  s->disk_text_ = *text;
  auto doc = editor::Document::from_text(*text, file.string());
  if (doc) {
    s->document_ = std::move(doc).value();
  } else {
    s->load_error_ = doc.error().message;
    s->document_ = editor::Document::empty(new_asset);
  }
  return s;
}

std::optional<Error> EditSession::ensure_asset(const graph::Definition& definition) {
  std::string key = definition.asset();
  for (const auto& c : definition.clip_files()) key += "\n" + c.path + "\t" + c.retarget;
  if (asset_ && key == asset_key_) return load_motion_databases(file_, definition, *asset_);
  // The viewer draws the asset loaded at opening: another one needs the editor reopened.
  if (asset_) return Error{file_.string() + ": /asset: the asset or clips_from changed: save and reopen the editor to load it"};
  auto loaded = import_graph_asset(file_, definition);
  if (!loaded) return loaded.error();
  // The live graph points into the old asset: it goes first.
  instance_.reset();
  binding_.reset();
  asset_ = std::make_unique<Asset>(std::move(loaded).value());
  asset_key_ = key;
  return std::nullopt;
}

std::optional<Error> EditSession::load_asset() {
  // The graph as it is, when it loads; else only its "asset" (its clips_from entries need a valid
  // graph), so that a file in error still opens on its model.
  const std::string source = file_.string();
  const std::string text = document_.data().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (auto desc = graph::parse_graph_json(text, source)) {
    if (auto definition = graph::compile(*desc, source)) return ensure_asset(*definition);
  }
  const nlohmann::json& d = document_.data();
  const std::string asset = d.contains("asset") && d["asset"].is_string() ? d["asset"].get<std::string>() : "";
  if (asset.empty()) return Error{source + ": /asset: the graph names no asset"};
  auto loaded = import_asset(file_.parent_path() / asset);
  if (!loaded) return Error{source + ": /asset: " + loaded.error().message};
  asset_ = std::make_unique<Asset>(std::move(loaded).value());
  asset_key_ = asset;  // what ensure_asset's key is for this asset without clips_from
  return std::nullopt;
}

void EditSession::refresh() {
  if (document_.revision() == built_revision_) return;
  built_revision_ = document_.revision();
  const auto start = std::chrono::steady_clock::now();
  const std::string source = file_.string();
  auto desc = graph::parse_graph_json(document_.data().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), source);
  if (!desc) {
    issue_ = editor::place_error(document_, desc.error().message, source);
    return;
  }
  auto definition = graph::compile(*desc, source);
  if (!definition) {
    issue_ = editor::place_error(document_, definition.error().message, source);
    return;
  }
  if (auto error = ensure_asset(*definition)) {
    issue_ = editor::place_error(document_, error->message, source);
    return;
  }
  auto shared = std::make_shared<const graph::Definition>(std::move(definition).value());
  auto binding = graph::Binding::bind(shared, asset_->skeleton, asset_->clips, asset_->meshes, asset_->motion_databases);
  if (!binding) {
    issue_ = editor::place_error(document_, binding.error().message, source);
    return;
  }
  auto bound = std::make_shared<const graph::Binding>(std::move(binding).value());
  auto next = std::make_unique<graph::Instance>(bound);
  // Parameters carry over by name and type.
  if (instance_) {
    const graph::Definition& old_def = instance_->definition();
    const auto old_params = old_def.parameters();
    for (std::size_t p = 0; p < old_params.size(); ++p) {
      const auto index = shared->find_parameter(old_params[p].name);
      if (!index || shared->parameters()[*index].type != old_params[p].type) continue;
      const auto old_index = static_cast<graph::ParamIndex>(p);
      if (old_params[p].type == graph::ParamType::kVec3) {
        next->set_vec3(*index, instance_->vec3(old_index));
      } else if (old_params[p].type == graph::ParamType::kFloat || old_params[p].type == graph::ParamType::kInt) {
        next->set_number(*index, instance_->param(old_index));
      } else {
        next->set_bool(*index, instance_->param(old_index) != 0.0);
      }
    }
  }
  // Machines keep the state they were in, where the machine and the state still exist (by name).
  if (instance_) {
    const auto old_machines = instance_->definition().machines();
    const auto new_machines = shared->machines();
    for (std::size_t m = 0; m < new_machines.size(); ++m) {
      for (std::size_t o = 0; o < old_machines.size(); ++o) {
        if (old_machines[o].name != new_machines[m].name) continue;
        const std::string& state = instance_->definition().states()[old_machines[o].first_state + instance_->machine(o).current].name;
        for (std::uint32_t s = 0; s < new_machines[m].state_count; ++s) {
          if (shared->states()[new_machines[m].first_state + s].name == state) next->enter_state(m, s);
        }
        break;
      }
    }
  }
  instance_ = std::move(next);
  binding_ = std::move(bound);
  issue_.reset();
  last_rebuild_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ++rebuilds_;
}

Result<std::string> EditSession::save() {
  const std::string text = document_.text();
  if (auto error = write_file(file_, text)) return *error;
  disk_text_ = text;
  saved_revision_ = document_.revision();
  std::error_code ec;
  std::filesystem::remove(autosave_path(), ec);
  refresh();
  if (issue_) return "saved " + file_.filename().string() + " with an error: " + (issue_->pointer.empty() ? "" : issue_->pointer + ": ") + issue_->message;
  return "saved " + file_.filename().string();
}

std::filesystem::path EditSession::autosave_path() const { return file_.string() + ".autosave"; }

void EditSession::autosave(std::chrono::steady_clock::time_point now, std::chrono::seconds period) {
  if (document_.revision() == autosaved_revision_ || !dirty() || now - last_autosave_ < period) return;
  last_autosave_ = now;
  autosaved_revision_ = document_.revision();
  (void)write_file(autosave_path(), document_.text());
}

bool EditSession::changed_on_disk() {
  auto text = read_file(file_);
  return text && *text != disk_text_;
}

std::optional<Error> EditSession::reload() {
  auto text = read_file(file_);
  if (!text) return Error{file_.string() + ": cannot open"};
  auto doc = editor::Document::from_text(*text, file_.string());
  disk_text_ = *text;
  if (!doc) {
    load_error_ = doc.error().message;
    return doc.error();
  }
  load_error_.clear();
  document_ = std::move(doc).value();
  built_revision_ = static_cast<std::uint64_t>(-1);
  saved_revision_ = document_.revision();
  return std::nullopt;
}

}  // namespace sinew::cli
