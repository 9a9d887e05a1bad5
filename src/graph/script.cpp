#include "sinew/graph/script.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "common/json_guard.hpp"
#include "number_text.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph {
namespace {

using nlohmann::json;

struct ScriptError {
  std::string path;
  std::string message;
};

[[noreturn]] void fail(std::string path, std::string message) { throw ScriptError{std::move(path), std::move(message)}; }

void add_event(Script& script, const std::string& path, ScriptEvent event) {
  if (script.events.size() >= kMaxScriptEvents) {
    fail(path, "the script has more than " + std::to_string(kMaxScriptEvents) + " events (one per parameter set)");
  }
  script.events.push_back(event);
}

// Parameter names were resolved to indices once here (a hash lookup each), so applying the
// script per frame never looks a name up.
Script read_script(const json& doc, const Definition& definition) {
  if (!doc.is_object() || !doc.contains("events") || !doc["events"].is_array()) {
    fail("/events", "expected {\"events\": [...]}");
  }
  Script script;
  const json& events = doc["events"];
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string path = "/events/" + std::to_string(i);
    const json& e = events[i];
    if (!e.is_object()) fail(path, "expected an object");
    for (const auto& [key, value] : e.items()) {
      if (key != "t" && key != "set" && key != "fire") {
        fail(path + "/" + detail::pointer_token(key), "unknown key '" + key + "'");
      }
    }
    if (!e.contains("t") || !e["t"].is_number()) fail(path + "/t", "expected a time in seconds");
    const double t_s = e["t"].get<double>();
    if (!std::isfinite(t_s) || t_s < 0.0) fail(path + "/t", "expected a time >= 0");
    if (e.contains("fire")) {
      if (!e["fire"].is_string()) fail(path + "/fire", "expected a trigger name");
      const std::string& name = e["fire"].get_ref<const std::string&>();
      const auto p = definition.find_parameter(name);
      if (!p) fail(path + "/fire", "unknown parameter '" + name + "'");
      if (definition.parameters()[*p].type != ParamType::kTrigger) {
        fail(path + "/fire", "type mismatch: '" + name + "' is not a trigger");
      }
      add_event(script, path + "/fire", {t_s, *p, 1.0});
    }
    if (e.contains("set")) {
      if (!e["set"].is_object()) fail(path + "/set", "expected {\"name\": value, ...}");
      for (const auto& [name, value] : e["set"].items()) {
        const std::string vpath = path + "/set/" + detail::pointer_token(name);
        const auto p = definition.find_parameter(name);
        if (!p) fail(vpath, "unknown parameter '" + name + "'");
        const ParamType type = definition.parameters()[*p].type;
        if (type == ParamType::kVec3) {
          if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
              !value[2].is_number()) {
            fail(vpath, "type mismatch: '" + name + "' takes [x, y, z], three numbers");
          }
          ScriptEvent event{t_s, *p, 0.0};
          for (std::size_t c = 0; c < 3; ++c) {
            event.vec3[c] = value[c].get<double>();
            if (!std::isfinite(event.vec3[c])) fail(vpath + "/" + std::to_string(c), "expected a finite number");
          }
          add_event(script, vpath, event);
          continue;
        }
        const bool numeric = type == ParamType::kFloat || type == ParamType::kInt;
        if (numeric && !value.is_number()) fail(vpath, "type mismatch: '" + name + "' takes a number");
        if (!numeric && !value.is_boolean()) fail(vpath, "type mismatch: '" + name + "' takes true/false");
        const double v = numeric ? value.get<double>() : (value.get<bool>() ? 1.0 : 0.0);
        if (!std::isfinite(v)) fail(vpath, "expected a finite number");
        // int parameters round to the nearest integer (Instance::set_number), which must fit.
        if (type == ParamType::kInt && !detail::is_int32(std::round(v))) fail(vpath, detail::not_int32(v));
        add_event(script, vpath, {t_s, *p, v});
      }
    }
    if (!e.contains("fire") && !e.contains("set")) fail(path, "needs 'set' or 'fire'");
  }
  std::stable_sort(script.events.begin(), script.events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.t_s < b.t_s; });
  return script;
}

}  // namespace

Result<Script> parse_script(std::string_view text, const std::string& source, const Definition& definition) {
  if (auto problem = json_guard::check(text, kMaxJsonDepth)) return Error{source + ": " + *problem};
  try {
    return read_script(json::parse(text), definition);
  } catch (const ScriptError& e) {
    return Error{source + ": " + e.path + ": " + e.message};
  } catch (const json::exception& e) {
    return Error{source + ": /: " + json_guard::without_id(e.what())};
  }
}

std::size_t apply_script(const Script& script, std::size_t next, double t_s, Instance& instance) {
  for (; next < script.events.size() && script.events[next].t_s <= t_s; ++next) {
    const ScriptEvent& e = script.events[next];
    if (instance.definition().parameters()[e.param].type == ParamType::kVec3) {
      instance.set_vec3(e.param, glm::dvec3(e.vec3[0], e.vec3[1], e.vec3[2]));
    } else {
      instance.set_number(e.param, e.value);
    }
  }
  return next;
}

}  // namespace sinew::graph
