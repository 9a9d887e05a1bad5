// libFuzzer target: graph JSON through load_definition_from_string; graphs that compile are bound
// to the robot (when their clip names resolve) and run for a few frames with changing parameters.
#include <memory>
#include <string_view>

#include "graph_rig.hpp"
#include "sinew/graph/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sinew::Result<sinew::graph::Definition> definition = sinew::graph::load_definition_from_string(text, "fuzz.json");
  if (!definition.ok()) return 0;
  auto binding = sinew::fuzz::bind_to_robot(
      std::make_shared<const sinew::graph::Definition>(std::move(definition).value()));
  if (binding == nullptr) return 0;
  sinew::graph::Instance instance(binding);
  sinew::fuzz::run_frames(instance, 12, 1.0 / 15.0, {data, size < 64 ? size : 64});
  instance.reset();
  sinew::fuzz::run_frames(instance, 2, 5.0, {data, size});
  return 0;
}
