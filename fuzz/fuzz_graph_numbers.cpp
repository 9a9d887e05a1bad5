// libFuzzer target (issue 25, classes 2 and 9): the numeric fields of a graph at their extremes.
// A version-2 graph over the robot's clips (a looping and a ping-pong clip with events, a blend
// space, an additive) whose speeds, start times, event times and weights, blend-space positions,
// additive weight, transition duration and the update steps all come from the input (NaN,
// infinities, 1e300, -2.5e47, denormals, raw bits). A graph either fails to load with an error
// naming a JSON pointer, or runs: every update ends (bounded by construction), every clock stays in
// its clip and every pose is finite (run_frames checks it).
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "fuzz_support.hpp"
#include "fuzz_support_numbers.hpp"
#include "graph_rig.hpp"
#include "sinew/graph/load.hpp"

namespace {

// A JSON number for `v`, or an out-of-range literal where JSON has none (the loader must refuse
// 1e999 as "number overflow").
std::string json_number(double v) {
  if (std::isnan(v)) return "1e999";
  if (std::isinf(v)) return v > 0 ? "1e400" : "-1e400";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::InputReader in({data, size});
  auto n = [&] { return json_number(in.number()); };
  const std::string text =
      R"({"format":"sinew-graph","version":2,"asset":"robot.glb",)"
      R"("parameters":[{"name":"x","type":"float","default":)" + n() + R"(},{"name":"go","type":"trigger"}],)"
      R"("clips":[{"clip":"Walking","events":[{"name":"a","time":)" + n() + R"(,"min_weight":)" + n() + R"(},{"name":"b","time":)" + n() + R"(}]},)"
      R"({"clip":"Running","events":[{"name":"c","time":)" + n() + R"(}]}],)"
      R"("blend_spaces":[{"name":"bs","parameters":["x"],"speed":)" + n() + R"(,"smoothing":)" + n() + R"(,)"
      R"("samples":[{"clip":"Walking","position":)" + n() + R"(},{"clip":"Running","position":)" + n() + R"(}]}],)"
      R"("additives":[{"name":"nod","base":{"blend_space":"bs"},"clip":"Yes","weight":)" + n() + R"(}],)"
      R"("machines":[{"name":"m","states":[{"name":"walk","motion":{"clip":"Walking","speed":)" + n() + R"(,"start_time":)" + n() + R"(}},)"
      R"({"name":"pp","motion":{"clip":"Walking","mode":"ping_pong","speed":)" + n() + R"(}},{"name":"add","motion":{"additive":"nod"}}],)"
      R"("transitions":[{"from":"walk","to":"pp","when":"go","duration":)" + n() + R"(},)"
      R"({"from":"pp","to":"add","when":"x > 0.5","duration":)" + n() + R"(}]}],"root":{"machine":"m"}})";
  auto definition = sinew::graph::load_definition_from_string(text, "fuzz.json");
  if (!definition) {
    if (definition.error().message.rfind("fuzz.json: ", 0) != 0) {
      sinew::fuzz::broken_promise("a graph error that does not name the file");
    }
    return 0;
  }
  auto binding = sinew::fuzz::bind_to_robot(std::make_shared<const sinew::graph::Definition>(std::move(definition).value()));
  if (binding == nullptr) return 0;
  sinew::graph::Instance instance(binding);
  const auto start = std::chrono::steady_clock::now();
  for (int step = 0; step < 6 && !in.empty(); ++step) {
    const double dt = in.number();
    // Parameters take finite values (the script reader and Python refuse others); any finite one.
    if (const double x = in.number(); std::isfinite(x)) instance.set_number(0, x);
    if (in.byte() % 2) instance.fire(1);
    sinew::fuzz::run_frames(instance, 2, dt, {data, size < 32 ? size : 32});
    for (std::size_t c = 0; c < instance.definition().clips().size(); ++c) {
      const sinew::graph::Player& p = instance.clip(c).player;
      if (!(p.time_s() >= 0.0 && p.time_s() <= p.duration_s())) sinew::fuzz::broken_promise("a clip's clock left its clip");
    }
  }
  if (std::chrono::steady_clock::now() - start > std::chrono::seconds(5)) {
    sinew::fuzz::broken_promise("six updates took more than 5 s (an unbounded loop over wraps or crossings)");
  }
  return 0;
}
