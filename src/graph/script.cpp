#include "sinew/graph/script.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace sinew::graph {

Result<Script> parse_script(std::string_view text, const std::string& source, const Definition& definition) {
  using nlohmann::json;
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error{source + ": JSON syntax error: " + e.what()};
  }
  const auto fail = [&](const std::string& path, const std::string& what) -> Result<Script> {
    return Error{source + ": " + path + ": " + what};
  };
  if (!doc.is_object() || !doc.contains("events") || !doc["events"].is_array()) {
    return fail("/events", "expected {\"events\": [...]}");
  }
  const auto param_of = [&](const std::string& name) { return definition.find_parameter(name); };
  Script script;
  const json& events = doc["events"];
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string path = "/events/" + std::to_string(i);
    const json& e = events[i];
    if (!e.is_object()) return fail(path, "expected an object");
    for (const auto& [key, value] : e.items()) {
      if (key != "t" && key != "set" && key != "fire") return fail(path + "/" + key, "unknown key '" + key + "'");
    }
    if (!e.contains("t") || !e["t"].is_number()) return fail(path + "/t", "expected a time in seconds");
    const double t_s = e["t"].get<double>();
    if (!std::isfinite(t_s) || t_s < 0.0) return fail(path + "/t", "expected a time >= 0");
    if (e.contains("fire")) {
      if (!e["fire"].is_string()) return fail(path + "/fire", "expected a trigger name");
      const std::string name = e["fire"].get<std::string>();
      const auto p = param_of(name);
      if (!p) return fail(path + "/fire", "unknown parameter '" + name + "'");
      if (definition.parameters()[*p].type != ParamType::kTrigger) {
        return fail(path + "/fire", "type mismatch: '" + name + "' is not a trigger");
      }
      script.events.push_back({t_s, *p, 1.0});
    }
    if (e.contains("set")) {
      if (!e["set"].is_object()) return fail(path + "/set", "expected {\"name\": value, ...}");
      for (const auto& [name, value] : e["set"].items()) {
        const std::string vpath = path + "/set/" + name;
        const auto p = param_of(name);
        if (!p) return fail(vpath, "unknown parameter '" + name + "'");
        const ParamType type = definition.parameters()[*p].type;
        const bool numeric = type == ParamType::kFloat || type == ParamType::kInt;
        if (numeric && !value.is_number()) return fail(vpath, "type mismatch: '" + name + "' takes a number");
        if (!numeric && !value.is_boolean()) return fail(vpath, "type mismatch: '" + name + "' takes true/false");
        const double v = numeric ? value.get<double>() : (value.get<bool>() ? 1.0 : 0.0);
        if (!std::isfinite(v)) return fail(vpath, "expected a finite number");
        script.events.push_back({t_s, *p, v});
      }
    }
    if (!e.contains("fire") && !e.contains("set")) return fail(path, "needs 'set' or 'fire'");
  }
  std::stable_sort(script.events.begin(), script.events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.t_s < b.t_s; });
  return script;
}

std::size_t apply_script(const Script& script, std::size_t next, double t_s, Instance& instance) {
  for (; next < script.events.size() && script.events[next].t_s <= t_s; ++next) {
    instance.set_number(script.events[next].param, script.events[next].value);
  }
  return next;
}

}  // namespace sinew::graph
