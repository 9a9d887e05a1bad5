// Curves in a graph file (docs/graph-format.md, "Curves"): reading the clips' authored "curves",
// checking them, and the table of curve names the compiler builds from every place that names one.
#include <algorithm>
#include <cmath>
#include <string>

#include "compiler.hpp"
#include "load_json_support.hpp"
#include "number_text.hpp"
#include "quoted.hpp"
#include "sinew/graph/curves.hpp"

namespace sinew::graph {

namespace load_detail {

void read_clip_curves(const Object& clip, ClipSettingsDesc& out) {
  if (!clip.has("curves")) return;
  const json& j = clip.get("curves");
  const std::string path = clip.at("curves");
  if (!j.is_object()) {
    fail(path, std::string("expected an object of curves, {\"Blink\": {\"interpolation\": \"LINEAR\", \"times\": [...], "
                           "\"values\": [...]}}, got ") + json_type(j));
  }
  if (j.size() > kMaxClipCurves) fail(path, "more than " + std::to_string(kMaxClipCurves) + " curves");
  for (const auto& [name, keys] : j.items()) {
    const Object o(keys, path + "/" + detail::pointer_token(name), {"interpolation", "times", "values"});
    CurveKeysDesc c;
    c.name = name;
    c.interpolation = o.choice<Interpolation>(
        "interpolation",
        {{"LINEAR", Interpolation::kLinear}, {"STEP", Interpolation::kStep}, {"CUBICSPLINE", Interpolation::kCubicSpline}},
        Interpolation::kLinear);
    const auto numbers = [&](const char* key, std::vector<float>& into) {
      const json& a = o.get(key);
      if (!a.is_array()) fail(o.at(key), std::string("expected an array of numbers, got ") + json_type(a));
      if (a.size() > 3 * kMaxCurveKeys) fail(o.at(key), "more than " + std::to_string(kMaxCurveKeys) + " keys");
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (!a[i].is_number()) fail(item(o.at(key), i), std::string("expected a number, got ") + json_type(a[i]));
        into.push_back(a[i].get<float>());
      }
    };
    numbers("times", c.times_s);
    numbers("values", c.values);
    out.curves.push_back(std::move(c));
  }
}

}  // namespace load_detail

using detail::fail;

std::uint32_t Compiler::curve(const std::string& name, const std::string& path, bool produced) {
  detail::DefinitionParts& d = def_.p_;
  const auto found = std::find(d.curve_names_.begin(), d.curve_names_.end(), name);
  if (found != d.curve_names_.end()) {
    const auto k = static_cast<std::size_t>(found - d.curve_names_.begin());
    if (produced) d.curve_produced_[k] = 1;
    return static_cast<std::uint32_t>(k);
  }
  if (d.curve_names_.size() >= kMaxCurves) fail(path, "the graph names more than " + std::to_string(kMaxCurves) + " curves");
  d.curve_names_.push_back(name);
  d.curve_paths_.push_back(path);
  d.curve_produced_.push_back(produced ? 1 : 0);
  return static_cast<std::uint32_t>(d.curve_names_.size() - 1);
}

void Compiler::map_expression_curves(Expression& e, const std::string& path) {
  for (Instruction& in : e.code) {
    if (in.op == OpCode::kCurve) in.index = static_cast<std::uint16_t>(curve(e.curves[in.index], path, false));
  }
}

void Compiler::check_clip_curves() {
  for (std::size_t c = 0; c < desc_.clip_settings.size(); ++c) {
    const auto& curves = desc_.clip_settings[c].curves;
    if (curves.size() > kMaxClipCurves) fail("/clips/" + std::to_string(c) + "/curves", "more than " + std::to_string(kMaxClipCurves) + " curves");
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const CurveKeysDesc& keys = curves[k];
      const std::string path = "/clips/" + std::to_string(c) + "/curves/" + detail::pointer_token(keys.name);
      if (keys.name.empty()) fail(path, "empty curve name");
      for (std::size_t other = 0; other < k; ++other) {
        if (curves[other].name == keys.name) fail(path, "curve " + detail::quoted(keys.name) + " given twice");
      }
      const std::size_t n = keys.times_s.size();
      if (n == 0) fail(path + "/times", "a curve needs at least one key");
      if (n > kMaxCurveKeys) fail(path + "/times", "more than " + std::to_string(kMaxCurveKeys) + " keys");
      for (std::size_t i = 0; i < n; ++i) {
        const float t = keys.times_s[i];
        if (!std::isfinite(t) || t < 0.0f) fail(path + "/times/" + std::to_string(i), "key times are finite seconds >= 0");
        if (i > 0 && !(t > keys.times_s[i - 1])) fail(path + "/times/" + std::to_string(i), "key times must increase strictly");
      }
      const std::size_t per_key = keys.interpolation == Interpolation::kCubicSpline ? 3 : 1;
      if (keys.values.size() != n * per_key) {
        fail(path + "/values", std::to_string(n) + " keys need " + std::to_string(n * per_key) + " values" +
                                   (per_key == 3 ? " (in-tangent, value, out-tangent per key)" : "") + ", got " +
                                   std::to_string(keys.values.size()));
      }
      for (std::size_t i = 0; i < keys.values.size(); ++i) {
        if (!std::isfinite(keys.values[i])) fail(path + "/values/" + std::to_string(i), "values must be finite");
      }
      curve(keys.name, path, true);
    }
  }
}

}  // namespace sinew::graph
