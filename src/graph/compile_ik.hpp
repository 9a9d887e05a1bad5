// Internal to compile*.cpp: the IK node kinds' checks and expansion (compile_ik.cpp). The Compiler
// (compiler.hpp) calls these from its motion switch; everything specific to the kinds is here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compile_support.hpp"
#include "sinew/graph/definition.hpp"

namespace sinew::graph {

namespace detail {

// Names of the three IK arrays (each kind has its own names, as blends and machines do).
struct IkNames {
  explicit IkNames(const GraphDesc& desc)
      : two_bone(desc.two_bone_iks), aim(desc.aims), feet(desc.foot_placements) {}
  std::optional<std::uint32_t> find(MotionDesc::Kind kind, const std::string& name) const;
  NameIndex two_bone;
  NameIndex aim;
  NameIndex feet;
};

bool is_ik_kind(MotionDesc::Kind kind);
// "/two_bone_iks/3", "/aims/3", "/foot_placements/3".
std::string ik_path(MotionDesc::Kind kind, std::uint32_t index);
// The node's one input motion.
const MotionDesc& ik_input(const GraphDesc& desc, MotionDesc::Kind kind, std::uint32_t index);

// A motion naming each entry of the IK arrays, with the entry's path (for the cycle checks).
struct IkMotion {
  MotionDesc motion;
  std::string path;
};
std::vector<IkMotion> ik_motions(const GraphDesc& desc);

}  // namespace detail

struct IkCompiler {
  // Every IK array entry's fields and the vec3 parameters' defaults; fills the vec3 slots.
  static void check(const GraphDesc& desc, Definition& def, const detail::IkNames& names);
  // Appends the compiled node of entry `index` of `kind` (its input still unset) and returns its
  // index in that kind's array.
  static std::uint32_t add(const GraphDesc& desc, Definition& def, MotionDesc::Kind kind, std::uint32_t index);
  static void set_input(Definition& def, MotionDesc::Kind kind, std::uint32_t node, std::uint32_t input);
  static NodeKind node_kind(MotionDesc::Kind kind);
};

}  // namespace sinew::graph
