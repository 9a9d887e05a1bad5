// Internal to compile*.cpp: the error thrown while compiling, name lookups and the checks the
// version 1 and version 2 parts share.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "quoted.hpp"
#include "sinew/graph/param_names.hpp"

namespace sinew::graph {
class Compiler;
}

namespace sinew::graph::detail {

// Thrown inside the compiler only; compile() turns it into an Error.
struct CompileError {
  std::string path;
  std::string message;
};

[[noreturn]] inline void fail(std::string path, std::string message) {
  throw CompileError{std::move(path), std::move(message)};
}


// Name -> index of the first item of that name, over names that outlive it (the GraphDesc's).
// Lookups are O(1), so duplicate checks and references stay linear in the graph's size.
class NameIndex {
 public:
  NameIndex() = default;
  template <typename T>
  explicit NameIndex(const std::vector<T>& items) : NameIndex(items, &T::name) {}
  template <typename T>
  NameIndex(const std::vector<T>& items, std::string T::*key) {
    index_.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) index_.emplace(items[i].*key, static_cast<std::uint32_t>(i));
  }
  // Keeps the first index of a name.
  void add(std::string_view name, std::uint32_t i) { index_.emplace(name, i); }
  std::optional<std::uint32_t> find(std::string_view name) const {
    const auto it = index_.find(name);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }

 private:
  std::unordered_map<std::string_view, std::uint32_t> index_;
};

// `name` is a float or int parameter; `what` names its user in the message (the kind's noun).
void check_number_parameter(const GraphDesc& desc, const ParamNames& names, const std::string& name,
                            const std::string& path, const char* what);
// A clip motion's playback keys: speed finite, start time >= 0 (paths under `base`).
void check_clip_playback(const MotionDesc& clip, const std::string& base);
// Version 2 (compile_locomotion.cpp): blend space `b`, and the "clips" settings with the unit.
void check_blend_space(const GraphDesc& desc, const ParamNames& names, const NameIndex& space_names, std::size_t b);
void check_clip_settings(const GraphDesc& desc);
// contact_setup.cpp: the "contacts" object and the clips' authored contacts; returns the curve names.
std::vector<std::string> check_contacts(const GraphDesc& desc);
// Events of the "clips" settings (compile_events.cpp): names, times, weights; returns the graph's
// event names, each once, in order of first appearance.
std::vector<std::string> check_events(const GraphDesc& desc);

// compile_masks.cpp: the named masks ("masks") into the Definition; a mask reference's index
// (inline masks are checked and appended); a weight: a float/int parameter (`what` names its user)
// or a finite number.
void check_named_masks(Compiler& c);
std::uint32_t resolve_mask(Compiler& c, const MaskRefDesc& ref, const std::string& path);
NodeWeight check_weight(const GraphDesc& desc, const ParamNames& names, const WeightDesc& weight,
                        const std::string& path, const char* what);

// compile_inputs.cpp: the inputs the kinds share. An entry's name (not empty, not a duplicate in
// `names`; `what` names the kind in messages); a joint name (not empty); a soft start in (0, 1];
// a unit direction from a constant; vec3 and number inputs (a parameter of the right type or a
// finite constant), and their compiled forms.
inline constexpr double kRadiansPerDegree = 0.017453292519943295769236907684886;
void check_entry_name(const std::string& name, std::optional<std::uint32_t> first, std::uint32_t i,
                      const std::string& path, const char* what);
void check_joint_name(const std::string& name, const std::string& path);
void check_soft_start(double s, const std::string& path);
std::array<double, 3> unit(const std::array<double, 3>& v, const std::string& path);
void check_vec3_input(const GraphDesc& desc, const ParamNames& names, const Vec3InputDesc& in, const std::string& path);
void check_number_input(const GraphDesc& desc, const ParamNames& names, const NumberInputDesc& in,
                        const std::string& path, const char* what);
Vec3Input vec3_input(const Definition& def, const Vec3InputDesc& in);
NumberInput number_input(const Definition& def, const NumberInputDesc& in);

}  // namespace sinew::graph::detail
