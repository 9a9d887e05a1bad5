// JSON readers of inputs the kinds share: [x, y, z], vec3 and number inputs (a parameter's name
// or a constant), a node's one input motion. Shape errors only, with JSON pointers.
#include <string>

#include "load_json_support.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph::load_detail {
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

}  // namespace sinew::graph::load_detail
