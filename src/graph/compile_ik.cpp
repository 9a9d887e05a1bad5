// Compiling the IK node kinds (docs/graph-format.md, "Vector parameters", "Two-bone IK", "Aim",
// "Foot placement"): field checks, vec3 parameter slots, the compiled node structs, and the
// Compiler's expansion of an IK node (compiler.hpp).
#include <cmath>
#include <string>

#include "compile_ik.hpp"
#include "compiler.hpp"
#include "sinew/runtime/aim.hpp"
#include "sinew/runtime/foot_placement.hpp"

namespace sinew::graph {
namespace detail {

namespace {

constexpr double kRadiansPerDegree = 0.017453292519943295769236907684886;

void check_vec3_input(const GraphDesc& desc, const ParamNames& names, const Vec3InputDesc& in, const std::string& path) {
  if (in.parameter.empty()) {
    for (const double c : in.value) {
      if (!std::isfinite(c)) fail(path, "expected three finite numbers");
    }
    return;
  }
  const auto p = names.find(in.parameter);
  if (!p) fail(path, "unknown parameter " + quoted(in.parameter));
  if (desc.parameters[*p].type != ParamType::kVec3) {
    fail(path, "type mismatch: parameter " + quoted(in.parameter) + " is " +
                   param_type_name(desc.parameters[*p].type) + ", this input takes a vec3");
  }
}

void check_number_input(const GraphDesc& desc, const ParamNames& names, const NumberInputDesc& in,
                        const std::string& path, const char* what) {
  if (!in.parameter.empty()) return check_number_parameter(desc, names, in.parameter, path, what);
  if (!std::isfinite(in.value)) fail(path, "expected a finite number");
}

// A unit direction from a constant: finite, not zero.
std::array<double, 3> unit(const std::array<double, 3>& v, const std::string& path) {
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!std::isfinite(length) || length < 1e-9) fail(path, "expected a direction: three finite numbers, not all zero");
  return {v[0] / length, v[1] / length, v[2] / length};
}

void check_name(const std::string& name, const NameIndex& names, std::uint32_t i, const std::string& path,
                const char* what) {
  if (name.empty()) fail(path + "/name", std::string("empty ") + what + " name");
  if (names.find(name) != i) fail(path + "/name", std::string("duplicate ") + what + " " + quoted(name));
}

void check_joint_name(const std::string& name, const std::string& path) {
  if (name.empty()) fail(path, "empty joint name");
}

void check_soft_start(double s, const std::string& path) {
  if (!std::isfinite(s) || !(s > 0.0) || s > 1.0) fail(path, "soft_start must be in (0, 1] (1 = hard clamp at full reach)");
}

void check_two_bone(const GraphDesc& desc, const ParamNames& params, const IkNames& names, std::uint32_t i) {
  const TwoBoneIkDesc& ik = desc.two_bone_iks[i];
  const std::string path = ik_path(MotionDesc::Kind::kTwoBoneIk, i);
  check_name(ik.name, names.two_bone, i, path, "two-bone IK");
  if (ik.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
  check_joint_name(ik.root, path + "/root");
  check_joint_name(ik.mid, path + "/mid");
  check_joint_name(ik.end, path + "/end");
  check_vec3_input(desc, params, ik.target, path + "/target");
  if (ik.bend == IkBend::kPole) check_vec3_input(desc, params, ik.pole, path + "/pole");
  if (ik.bend == IkBend::kHinge) unit(ik.hinge_axis, path + "/hinge_axis");
  check_soft_start(ik.soft_start, path + "/soft_start");
  check_number_input(desc, params, ik.weight, path + "/weight", "weight");
}

void check_aim(const GraphDesc& desc, const ParamNames& params, const IkNames& names, std::uint32_t i) {
  const AimDesc& aim = desc.aims[i];
  const std::string path = ik_path(MotionDesc::Kind::kAim, i);
  check_name(aim.name, names.aim, i, path, "aim");
  if (aim.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
  if (aim.chain.empty() || aim.chain.size() > kMaxAimChainJoints) {
    fail(path + "/chain", "an aim chain has 1 to " + std::to_string(kMaxAimChainJoints) + " joints");
  }
  for (std::size_t j = 0; j < aim.chain.size(); ++j) check_joint_name(aim.chain[j], path + "/chain/" + std::to_string(j));
  if (!aim.shares.empty() && aim.shares.size() != aim.chain.size()) {
    fail(path + "/shares", "expected one share per chain joint (" + std::to_string(aim.chain.size()) + "), got " +
                               std::to_string(aim.shares.size()));
  }
  for (std::size_t j = 0; j < aim.shares.size(); ++j) {
    if (!std::isfinite(aim.shares[j]) || aim.shares[j] < 0.0) fail(path + "/shares/" + std::to_string(j), "a share is a number >= 0");
  }
  unit(aim.axis, path + "/axis");
  check_vec3_input(desc, params, aim.target, path + "/target");
  if (!std::isfinite(aim.max_angle_deg) || !(aim.max_angle_deg > 0.0)) {
    fail(path + "/max_angle", "max_angle must be a number > 0 (degrees; 180 or more = no limit)");
  }
  check_number_input(desc, params, aim.weight, path + "/weight", "weight");
}

void check_feet(const GraphDesc& desc, const ParamNames& params, const IkNames& names, std::uint32_t i) {
  const FootPlacementDesc& feet = desc.foot_placements[i];
  const std::string path = ik_path(MotionDesc::Kind::kFootPlacement, i);
  check_name(feet.name, names.feet, i, path, "foot placement");
  if (feet.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
  check_joint_name(feet.pelvis, path + "/pelvis");
  if (feet.legs.empty() || feet.legs.size() > kMaxFeet) fail(path + "/legs", "a foot placement has 1 to 4 legs");
  for (std::size_t l = 0; l < feet.legs.size(); ++l) {
    const FootLegDesc& leg = feet.legs[l];
    const std::string lpath = path + "/legs/" + std::to_string(l);
    check_joint_name(leg.hip, lpath + "/hip");
    check_joint_name(leg.knee, lpath + "/knee");
    check_joint_name(leg.ankle, lpath + "/ankle");
    if (!std::isfinite(leg.ankle_height) || leg.ankle_height < 0.0) fail(lpath + "/ankle_height", "ankle_height must be a number >= 0");
    check_vec3_input(desc, params, leg.ground_point, lpath + "/ground_point");
    check_vec3_input(desc, params, leg.ground_normal, lpath + "/ground_normal");
    if (leg.ground_normal.parameter.empty()) unit(leg.ground_normal.value, lpath + "/ground_normal");
    check_soft_start(leg.soft_start, lpath + "/soft_start");
  }
  unit(feet.up, path + "/up");
  if (!std::isfinite(feet.animation_ground_height)) fail(path + "/animation_ground_height", "expected a finite number");
  if (!std::isfinite(feet.max_pelvis_drop) || feet.max_pelvis_drop < 0.0) fail(path + "/max_pelvis_drop", "max_pelvis_drop must be a number >= 0");
  if (!std::isfinite(feet.max_slope_deg) || feet.max_slope_deg < 0.0 || feet.max_slope_deg > 90.0) {
    fail(path + "/max_slope", "max_slope must be in [0, 90] degrees");
  }
  if (!std::isfinite(feet.align_release_height) || feet.align_release_height < 0.0) {
    fail(path + "/align_release_height", "align_release_height must be a number >= 0");
  }
  check_number_input(desc, params, feet.weight, path + "/weight", "weight");
}

Vec3Input vec3_input(const Definition& def, const Vec3InputDesc& in) {
  Vec3Input out;
  out.value = in.value;
  if (!in.parameter.empty()) out.parameter = *def.find_parameter(in.parameter);
  return out;
}

NumberInput number_input(const Definition& def, const NumberInputDesc& in) {
  NumberInput out;
  out.value = in.value;
  if (!in.parameter.empty()) out.parameter = *def.find_parameter(in.parameter);
  return out;
}

}  // namespace

std::optional<std::uint32_t> IkNames::find(MotionDesc::Kind kind, const std::string& name) const {
  switch (kind) {
    case MotionDesc::Kind::kTwoBoneIk: return two_bone.find(name);
    case MotionDesc::Kind::kAim: return aim.find(name);
    case MotionDesc::Kind::kFootPlacement: return feet.find(name);
    default: return std::nullopt;
  }
}

bool is_ik_kind(MotionDesc::Kind kind) {
  return kind == MotionDesc::Kind::kTwoBoneIk || kind == MotionDesc::Kind::kAim || kind == MotionDesc::Kind::kFootPlacement;
}

std::string ik_path(MotionDesc::Kind kind, std::uint32_t index) {
  const char* array = kind == MotionDesc::Kind::kTwoBoneIk ? "/two_bone_iks/" : kind == MotionDesc::Kind::kAim ? "/aims/" : "/foot_placements/";
  return array + std::to_string(index);
}

const MotionDesc& ik_input(const GraphDesc& desc, MotionDesc::Kind kind, std::uint32_t index) {
  switch (kind) {
    case MotionDesc::Kind::kTwoBoneIk: return desc.two_bone_iks[index].input.front();
    case MotionDesc::Kind::kAim: return desc.aims[index].input.front();
    default: return desc.foot_placements[index].input.front();
  }
}

std::vector<IkMotion> ik_motions(const GraphDesc& desc) {
  std::vector<IkMotion> out;
  const auto add = [&](MotionDesc::Kind kind, std::uint32_t i, const std::string& name) {
    out.push_back({ik_motion(kind, name), ik_path(kind, i)});
  };
  for (std::uint32_t i = 0; i < desc.two_bone_iks.size(); ++i) add(MotionDesc::Kind::kTwoBoneIk, i, desc.two_bone_iks[i].name);
  for (std::uint32_t i = 0; i < desc.aims.size(); ++i) add(MotionDesc::Kind::kAim, i, desc.aims[i].name);
  for (std::uint32_t i = 0; i < desc.foot_placements.size(); ++i) {
    add(MotionDesc::Kind::kFootPlacement, i, desc.foot_placements[i].name);
  }
  return out;
}

}  // namespace detail

void IkCompiler::check(const GraphDesc& desc, Definition& def, const detail::IkNames& names) {
  using detail::fail;
  def.vec3_slots_.assign(desc.parameters.size(), kNoParameter);
  for (std::size_t p = 0; p < desc.parameters.size(); ++p) {
    if (desc.parameters[p].type != ParamType::kVec3) continue;
    for (const double c : desc.parameters[p].default_vec3) {
      if (!std::isfinite(c)) fail("/parameters/" + std::to_string(p) + "/default", "default must be three finite numbers");
    }
    def.vec3_slots_[p] = static_cast<std::uint16_t>(def.vec3_count_++);
  }
  const auto check_count = [](std::size_t n, const char* key) {
    if (n > kMaxIkNodes) fail(std::string("/") + key, "the graph declares more than " + std::to_string(kMaxIkNodes) + " " + key);
  };
  check_count(desc.two_bone_iks.size(), "two_bone_iks");
  check_count(desc.aims.size(), "aims");
  check_count(desc.foot_placements.size(), "foot_placements");
  const ParamNames& params = def.parameter_names_;
  for (std::uint32_t i = 0; i < desc.two_bone_iks.size(); ++i) detail::check_two_bone(desc, params, names, i);
  for (std::uint32_t i = 0; i < desc.aims.size(); ++i) detail::check_aim(desc, params, names, i);
  for (std::uint32_t i = 0; i < desc.foot_placements.size(); ++i) detail::check_feet(desc, params, names, i);
}

std::uint32_t IkCompiler::add(const GraphDesc& desc, Definition& def, MotionDesc::Kind kind, std::uint32_t index) {
  using detail::number_input;
  using detail::vec3_input;
  const std::string path = detail::ik_path(kind, index);
  if (kind == MotionDesc::Kind::kTwoBoneIk) {
    const TwoBoneIkDesc& d = desc.two_bone_iks[index];
    TwoBoneIkNode n;
    n.name = d.name;
    n.json_path = path;
    n.root = d.root;
    n.mid = d.mid;
    n.end = d.end;
    n.target = vec3_input(def, d.target);
    n.bend = d.bend;
    n.pole = vec3_input(def, d.pole);
    if (d.bend == IkBend::kHinge) n.hinge_axis = detail::unit(d.hinge_axis, path + "/hinge_axis");
    n.soft_start = d.soft_start;
    n.weight = number_input(def, d.weight);
    def.two_bone_iks_.push_back(std::move(n));
    return static_cast<std::uint32_t>(def.two_bone_iks_.size() - 1);
  }
  if (kind == MotionDesc::Kind::kAim) {
    const AimDesc& d = desc.aims[index];
    AimNode n;
    n.name = d.name;
    n.json_path = path;
    n.chain = d.chain;
    for (const double s : d.shares) n.shares.push_back(static_cast<float>(s));
    n.axis = detail::unit(d.axis, path + "/axis");
    n.target = vec3_input(def, d.target);
    n.max_angle_rad = d.max_angle_deg >= 180.0 ? 3.14159265358979323846 : d.max_angle_deg * detail::kRadiansPerDegree;
    n.weight = number_input(def, d.weight);
    def.aims_.push_back(std::move(n));
    return static_cast<std::uint32_t>(def.aims_.size() - 1);
  }
  const FootPlacementDesc& d = desc.foot_placements[index];
  FootPlacementNode n;
  n.name = d.name;
  n.json_path = path;
  n.pelvis = d.pelvis;
  for (const FootLegDesc& leg : d.legs) {
    n.legs.push_back({leg.hip, leg.knee, leg.ankle, leg.ankle_height, vec3_input(def, leg.ground_point),
                      vec3_input(def, leg.ground_normal), leg.soft_start});
  }
  n.up = detail::unit(d.up, path + "/up");
  n.animation_ground_height = d.animation_ground_height;
  n.max_pelvis_drop = d.max_pelvis_drop;
  n.max_slope_rad = d.max_slope_deg * detail::kRadiansPerDegree;
  n.align_release_height = d.align_release_height;
  n.weight = number_input(def, d.weight);
  def.foot_placements_.push_back(std::move(n));
  return static_cast<std::uint32_t>(def.foot_placements_.size() - 1);
}

void IkCompiler::set_input(Definition& def, MotionDesc::Kind kind, std::uint32_t node, std::uint32_t input) {
  switch (kind) {
    case MotionDesc::Kind::kTwoBoneIk: def.two_bone_iks_[node].input = input; break;
    case MotionDesc::Kind::kAim: def.aims_[node].input = input; break;
    default: def.foot_placements_[node].input = input; break;
  }
}

NodeKind IkCompiler::node_kind(MotionDesc::Kind kind) {
  switch (kind) {
    case MotionDesc::Kind::kTwoBoneIk: return NodeKind::kTwoBoneIk;
    case MotionDesc::Kind::kAim: return NodeKind::kAim;
    default: return NodeKind::kFootPlacement;
  }
}

// An IK node: its compiled struct (IkCompiler::add), then its one input below it.
NodeIndex Compiler::expand_ik(const MotionDesc& m, const std::string& path) {
  enter(m, path);
  const std::uint32_t i = *ik_names_.find(m.kind, m.name);
  const std::uint32_t index = IkCompiler::add(desc_, def_, m.kind, i);
  const NodeIndex node = add_node(IkCompiler::node_kind(m.kind), index, path);
  IkCompiler::set_input(def_, m.kind, index, expand(detail::ik_input(desc_, m.kind, i), detail::ik_path(m.kind, i) + "/input"));
  open_.pop_back();
  return node;
}

}  // namespace sinew::graph
