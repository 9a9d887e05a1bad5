// Binding: a Definition tied to one asset's skeleton and clips (clip names resolved once).
// Immutable and shareable by every character that uses this graph with this asset.
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "sinew/graph/definition.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::graph {

class Binding {
 public:
  // Resolves every clip node's name against `clips`: the first clip with that name, else "#N"
  // for clip index N. Errors read "<graph source>: <json pointer>: unknown clip 'Wlk'".
  // `skeleton` and `clips` are referenced, not copied: they must outlive the Binding and every
  // Instance made from it.
  static Result<Binding> bind(std::shared_ptr<const Definition> definition, const Skeleton& skeleton,
                              std::span<const Clip> clips);

  const Definition& definition() const { return *definition_; }
  const Skeleton& skeleton() const { return *skeleton_; }
  // The clip played by clip node `clip_node` (index into Definition::clips()).
  const Clip& clip(std::size_t clip_node) const { return *clips_[clip_node]; }
  // Index into the asset's clips of clip node `clip_node`.
  std::size_t asset_clip_index(std::size_t clip_node) const { return clip_indices_[clip_node]; }

 private:
  std::shared_ptr<const Definition> definition_;
  const Skeleton* skeleton_ = nullptr;
  std::vector<const Clip*> clips_;
  std::vector<std::size_t> clip_indices_;
};

// The clip `name` names in `clips`: an exact name match (first one), else "#N". -1 when none.
long find_clip_index(std::span<const Clip> clips, std::string_view name);

}  // namespace sinew::graph
