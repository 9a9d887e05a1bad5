#include "graph_rig.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

namespace sinew::fuzz {

const Asset& robot_asset() {
  static const Asset asset = [] {
    Result<Asset> imported = import_asset(std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb");
    if (!imported.ok()) {
      std::fprintf(stderr, "%s\n", imported.error().message.c_str());
      std::abort();
    }
    return std::move(imported).value();
  }();
  return asset;
}

std::shared_ptr<const graph::Binding> bind_to_robot(std::shared_ptr<const graph::Definition> definition) {
  const Asset& robot = robot_asset();
  Result<graph::Binding> binding = graph::Binding::bind(std::move(definition), robot.skeleton, robot.clips);
  if (!binding.ok()) return nullptr;
  return std::make_shared<const graph::Binding>(std::move(binding).value());
}

void run_frames(graph::Instance& instance, int frames, double dt_s, std::span<const std::uint8_t> seed) {
  const auto& params = instance.definition().parameters();
  std::vector<Transform> pose(instance.binding().skeleton().joint_count());
  std::vector<float> weights(instance.definition().clips().size());
  for (int frame = 0; frame < frames; ++frame) {
    if (!params.empty() && !seed.empty()) {
      const std::uint8_t byte = seed[static_cast<std::size_t>(frame) % seed.size()];
      const auto param = static_cast<graph::ParamIndex>(byte % params.size());
      if (params[param].type == graph::ParamType::kFloat || params[param].type == graph::ParamType::kInt) {
        instance.set_number(param, (static_cast<double>(byte) - 100.0) / 16.0);
      } else {
        instance.set_bool(param, (byte & 1) != 0);
      }
    }
    instance.update(dt_s);
    instance.evaluate(pose);
    for (const Transform& joint : pose) {
      const float sum = joint.translation.x + joint.translation.y + joint.translation.z + joint.rotation.x +
                        joint.rotation.y + joint.rotation.z + joint.rotation.w + joint.scale.x;
      if (sum != sum) broken_promise("the graph evaluated a NaN pose");
    }
    instance.clip_weights(weights);
  }
}

}  // namespace sinew::fuzz
