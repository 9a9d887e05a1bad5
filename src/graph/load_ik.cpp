// JSON -> the IK parts of a GraphDesc (version 2): "two_bone_iks", "aims", "foot_placements"
// and vec3 values. Shape errors only, with JSON pointers; meaning is compile_ik.cpp's.
#include <string>

#include "load_json_support.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph::load_detail {
namespace {

std::string item(const std::string& path, std::size_t i) { return path + "/" + std::to_string(i); }

Vec3InputDesc read_vec3_input(const Object& o, const char* key) {
  const json& v = o.get(key);
  Vec3InputDesc in;
  if (v.is_string()) {
    in.parameter = v.get<std::string>();
    if (in.parameter.empty()) fail(o.at(key), "expected a vec3 parameter name or [x, y, z]");
  } else {
    in.value = read_vec3(v, o.at(key));
  }
  return in;
}

Vec3InputDesc read_vec3_input_or(const Object& o, const char* key, std::array<double, 3> fallback) {
  if (o.has(key)) return read_vec3_input(o, key);
  Vec3InputDesc in;
  in.value = fallback;
  return in;
}

NumberInputDesc read_number_input(const Object& o, const char* key, double fallback) {
  NumberInputDesc in;
  in.value = fallback;
  if (!o.has(key)) return in;
  const json& v = o.get(key);
  if (v.is_string()) {
    in.parameter = v.get<std::string>();
    if (in.parameter.empty()) fail(o.at(key), "expected a parameter name or a number");
  } else if (v.is_number()) {
    in.value = v.get<double>();
  } else {
    fail(o.at(key), std::string("expected a parameter name or a number, got ") + json_type(v));
  }
  return in;
}

std::array<double, 3> vec3_or(const Object& o, const char* key, std::array<double, 3> fallback) {
  return o.has(key) ? read_vec3(o.get(key), o.at(key)) : fallback;
}

std::vector<MotionDesc> read_input(const Object& o) {
  return {read_motion_object(o.get("input"), o.at("input"))};
}

TwoBoneIkDesc read_two_bone_ik(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "input", "root", "mid", "end", "target", "bend", "pole", "hinge_axis", "soft_start", "weight"});
  TwoBoneIkDesc ik;
  ik.name = o.string("name");
  ik.input = read_input(o);
  ik.root = o.string("root");
  ik.mid = o.string("mid");
  ik.end = o.string("end");
  ik.target = read_vec3_input(o, "target");
  ik.bend = o.choice<IkBend>("bend", {{"pole", IkBend::kPole}, {"hinge", IkBend::kHinge}, {"plane", IkBend::kPlane}},
                             IkBend::kPole);
  if (ik.bend == IkBend::kPole) {
    if (!o.has("pole")) fail(path, "missing key 'pole' (\"bend\": \"pole\", the default, bends the mid joint toward it)");
    ik.pole = read_vec3_input(o, "pole");
  } else if (o.has("pole")) {
    fail(o.at("pole"), "'pole' applies to \"bend\": \"pole\" only");
  }
  if (ik.bend != IkBend::kHinge && o.has("hinge_axis")) fail(o.at("hinge_axis"), "'hinge_axis' applies to \"bend\": \"hinge\" only");
  ik.hinge_axis = vec3_or(o, "hinge_axis", {1.0, 0.0, 0.0});
  ik.soft_start = o.number_or("soft_start", 1.0);
  ik.weight = read_number_input(o, "weight", 1.0);
  return ik;
}

AimDesc read_aim(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "input", "chain", "shares", "axis", "target", "max_angle", "weight"});
  AimDesc aim;
  aim.name = o.string("name");
  aim.input = read_input(o);
  const json& chain = o.get("chain");
  if (!chain.is_array()) fail(o.at("chain"), std::string("expected an array of joint names, got ") + json_type(chain));
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (!chain[i].is_string()) fail(item(o.at("chain"), i), "expected a joint name");
    aim.chain.push_back(chain[i].get<std::string>());
  }
  const json& shares = o.array_or_empty("shares");
  for (std::size_t i = 0; i < shares.size(); ++i) {
    if (!shares[i].is_number()) fail(item(o.at("shares"), i), "expected a number");
    aim.shares.push_back(shares[i].get<double>());
  }
  aim.axis = vec3_or(o, "axis", {0.0, 0.0, 1.0});
  aim.target = read_vec3_input(o, "target");
  aim.max_angle_deg = o.number_or("max_angle", 180.0);
  aim.weight = read_number_input(o, "weight", 1.0);
  return aim;
}

FootLegDesc read_leg(const json& j, const std::string& path, const std::array<double, 3>& up) {
  const Object o(j, path, {"hip", "knee", "ankle", "ankle_height", "ground_point", "ground_normal", "soft_start"});
  FootLegDesc leg;
  leg.hip = o.string("hip");
  leg.knee = o.string("knee");
  leg.ankle = o.string("ankle");
  leg.ankle_height = o.number_or("ankle_height", 0.0);
  leg.ground_point = read_vec3_input(o, "ground_point");
  leg.ground_normal = read_vec3_input_or(o, "ground_normal", up);
  leg.soft_start = o.number_or("soft_start", 1.0);
  return leg;
}

FootPlacementDesc read_foot_placement(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "input", "pelvis", "legs", "up", "animation_ground_height", "max_pelvis_drop", "max_slope",
                  "align_release_height", "weight"});
  FootPlacementDesc feet;
  feet.name = o.string("name");
  feet.input = read_input(o);
  feet.pelvis = o.string("pelvis");
  feet.up = vec3_or(o, "up", {0.0, 1.0, 0.0});
  const json& legs = o.get("legs");
  if (!legs.is_array()) fail(o.at("legs"), std::string("expected an array of legs, got ") + json_type(legs));
  if (legs.empty() || legs.size() > 4) fail(o.at("legs"), "a foot placement has 1 to 4 legs");
  for (std::size_t i = 0; i < legs.size(); ++i) feet.legs.push_back(read_leg(legs[i], item(o.at("legs"), i), feet.up));
  feet.animation_ground_height = o.number_or("animation_ground_height", 0.0);
  feet.max_pelvis_drop = o.number_or("max_pelvis_drop", 0.5);
  feet.max_slope_deg = o.number_or("max_slope", 40.0);
  feet.align_release_height = o.number_or("align_release_height", 0.0);
  feet.weight = read_number_input(o, "weight", 1.0);
  return feet;
}

template <typename T, typename Read>
void read_array(const Object& graph, const char* key, std::vector<T>& out, Read read) {
  const json& items = graph.array_or_empty(key);
  if (items.size() > kMaxIkNodes) fail(graph.at(key), "more than " + std::to_string(kMaxIkNodes) + " entries");
  for (std::size_t i = 0; i < items.size(); ++i) out.push_back(read(items[i], item(graph.at(key), i)));
}

}  // namespace

std::array<double, 3> read_vec3(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) {
    fail(path, std::string("expected [x, y, z], three numbers, got ") +
                   (j.is_array() ? "an array of " + std::to_string(j.size()) : std::string(json_type(j))));
  }
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!j[i].is_number()) fail(item(path, i), std::string("expected a number, got ") + json_type(j[i]));
    v[i] = j[i].get<double>();
  }
  return v;
}

void read_ik_nodes(const Object& graph, GraphDesc& out) {
  read_array(graph, "two_bone_iks", out.two_bone_iks, read_two_bone_ik);
  read_array(graph, "aims", out.aims, read_aim);
  read_array(graph, "foot_placements", out.foot_placements, read_foot_placement);
}

void check_ik_motion_version(const Object& motion, MotionDesc::Kind kind) {
  const char* key = kind == MotionDesc::Kind::kTwoBoneIk ? "two_bone_ik"
                    : kind == MotionDesc::Kind::kAim     ? "aim"
                    : kind == MotionDesc::Kind::kFootPlacement ? "foot_placement"
                                                               : nullptr;
  if (key != nullptr && t_version < 2) fail(motion.at(key), std::string("'") + key + "' needs \"version\": 2");
}

}  // namespace sinew::graph::load_detail
