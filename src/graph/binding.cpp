#include "sinew/graph/binding.hpp"

#include <charconv>
#include <string>
#include <utility>

namespace sinew::graph {

long find_clip_index(std::span<const Clip> clips, std::string_view name) {
  for (std::size_t i = 0; i < clips.size(); ++i) {
    if (clips[i].name() == name) return static_cast<long>(i);
  }
  if (name.size() >= 2 && name[0] == '#') {
    std::size_t index = 0;
    const char* last = name.data() + name.size();
    const auto [end, ec] = std::from_chars(name.data() + 1, last, index);
    if (ec == std::errc() && end == last && index < clips.size()) return static_cast<long>(index);
  }
  return -1;
}

Result<Binding> Binding::bind(std::shared_ptr<const Definition> definition, const Skeleton& skeleton,
                              std::span<const Clip> clips) {
  Binding b;
  for (const ClipNode& node : definition->clips()) {
    const long index = find_clip_index(clips, node.clip);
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
  return b;
}

}  // namespace sinew::graph
