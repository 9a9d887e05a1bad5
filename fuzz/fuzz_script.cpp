// libFuzzer target: parameter scripts through parse_script against examples/robot-locomotion.json
// (loaded once); scripts that parse are played on an instance for a few simulated seconds.
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string_view>

#include "fuzz_support.hpp"
#include "graph_rig.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/script.hpp"

namespace {

const std::shared_ptr<const sinew::graph::Binding>& locomotion() {
  static const std::shared_ptr<const sinew::graph::Binding> binding = [] {
    auto definition = sinew::graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json");
    if (!definition.ok()) {
      std::fprintf(stderr, "%s\n", definition.error().message.c_str());
      std::abort();
    }
    auto bound = sinew::fuzz::bind_to_robot(std::make_shared<const sinew::graph::Definition>(std::move(definition).value()));
    if (bound == nullptr) std::abort();
    return bound;
  }();
  return binding;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& binding = locomotion();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sinew::Result<sinew::graph::Script> script = sinew::graph::parse_script(text, "fuzz-script.json", binding->definition());
  if (!script.ok()) return 0;
  for (std::size_t i = 1; i < script->events.size(); ++i) {
    if (script->events[i].t_s < script->events[i - 1].t_s) sinew::fuzz::broken_promise("script events out of time order");
  }
  sinew::graph::Instance instance(binding);
  std::size_t next = 0;
  const double dt_s = 1.0 / 10.0;
  for (int frame = 0; frame <= 30; ++frame) {
    next = sinew::graph::apply_script(*script, next, frame * dt_s, instance);
    sinew::fuzz::run_frames(instance, 1, dt_s, {});
  }
  next = sinew::graph::apply_script(*script, next, std::numeric_limits<double>::infinity(), instance);
  if (next != script->events.size()) sinew::fuzz::broken_promise("apply_script left events after t = infinity");
  sinew::fuzz::run_frames(instance, 2, 1.0, {});
  return 0;
}
