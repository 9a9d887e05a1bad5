#include "sinew/graph/binding.hpp"

#include "bind_steps.hpp"
#include "nodes/kind_table.hpp"

#include <charconv>
#include <string>
#include <unordered_map>
#include <utility>

namespace sinew::graph {

namespace {

// "#N" with N < count -> N; otherwise -1.
long clip_number(std::string_view name, std::size_t count) {
  if (name.size() < 2 || name[0] != '#') return -1;
  std::size_t index = 0;
  const char* last = name.data() + name.size();
  const auto [end, ec] = std::from_chars(name.data() + 1, last, index);
  return ec == std::errc() && end == last && index < count ? static_cast<long>(index) : -1;
}

}  // namespace

long find_clip_index(std::span<const Clip> clips, std::string_view name) {
  for (std::size_t i = 0; i < clips.size(); ++i) {
    if (clips[i].name() == name) return static_cast<long>(i);
  }
  return clip_number(name, clips.size());
}

Result<Binding> Binding::bind(std::shared_ptr<const Definition> definition, const Skeleton& skeleton,
                              std::span<const Clip> clips, std::span<const Mesh> meshes,
                              std::span<const NamedMotionDatabase> motion_databases) {
  // Asset clip names hashed once (first of a name wins, as in find_clip_index): binding is
  // linear in clip nodes + asset clips.
  std::unordered_map<std::string_view, long> by_name;
  by_name.reserve(clips.size());
  for (std::size_t i = 0; i < clips.size(); ++i) by_name.emplace(clips[i].name(), static_cast<long>(i));
  Binding b;
  for (const ClipNode& node : definition->clips()) {
    const auto named = by_name.find(node.clip);
    const long index = named != by_name.end() ? named->second : clip_number(node.clip, clips.size());
    if (index < 0) {
      std::string known;
      for (const Clip& c : clips) known += (known.empty() ? "'" : ", '") + c.name() + "'";
      return Error{definition->source() + ": " + node.json_path + ": unknown clip '" + node.clip +
                   "' (the asset has " + (known.empty() ? "no clips" : known) + ")"};
    }
    b.clips_.push_back(&clips[static_cast<std::size_t>(index)]);
    b.clip_indices_.push_back(static_cast<std::size_t>(index));
  }
  b.definition_ = std::move(definition);
  b.skeleton_ = &skeleton;
  b.asset_clips_ = &clips;
  b.meshes_ = meshes;
  b.motion_databases_ = motion_databases;
  if (auto error = BindSteps::root_motion(b)) return *error;
  if (auto error = BindSteps::events(b)) return *error;
  if (auto error = BindSteps::contacts(b)) return *error;
  for (const detail::KindRow* row : detail::kind_rows()) {
    if (row->bind == nullptr) continue;
    if (auto error = row->bind(b)) return *error;
  }
  if (auto error = BindSteps::curves(b)) return *error;
  b.asset_clips_ = nullptr;
  b.meshes_ = {};
  b.motion_databases_ = {};
  return b;
}

}  // namespace sinew::graph
