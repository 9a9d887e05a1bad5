// Compiling the inputs the kinds share: entry and joint names, soft starts, unit directions,
// vec3 and number inputs (docs/graph-format.md, "Vector parameters").
#include <cmath>
#include <string>

#include "compile_support.hpp"

namespace sinew::graph::detail {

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

void check_entry_name(const std::string& name, std::optional<std::uint32_t> first, std::uint32_t i,
                      const std::string& path, const char* what) {
  if (name.empty()) fail(path + "/name", std::string("empty ") + what + " name");
  if (first != i) fail(path + "/name", std::string("duplicate ") + what + " " + quoted(name));
}

void check_joint_name(const std::string& name, const std::string& path) {
  if (name.empty()) fail(path, "empty joint name");
}

void check_soft_start(double s, const std::string& path) {
  if (!std::isfinite(s) || !(s > 0.0) || s > 1.0) fail(path, "soft_start must be in (0, 1] (1 = hard clamp at full reach)");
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

}  // namespace sinew::graph::detail
