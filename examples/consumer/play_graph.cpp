// Loads a graph and the model it names, walks for a second at 60 Hz, prints the model-space
// position of one joint. Usage: play_graph GRAPH.json JOINT
#include <cstdio>
#include <memory>
#include <vector>

#include <sinew/graph/binding.hpp>
#include <sinew/graph/instance.hpp>
#include <sinew/graph/load.hpp>
#include <sinew/import/asset.hpp>
#include <sinew/runtime/pose_ops.hpp>

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: play_graph GRAPH.json JOINT\n"), 2;
  auto definition = sinew::graph::load_definition(argv[1]);
  if (!definition) return std::fprintf(stderr, "%s\n", definition.error().message.c_str()), 1;
  auto shared = std::make_shared<const sinew::graph::Definition>(std::move(definition).value());
  auto asset = sinew::import_asset(std::filesystem::path(argv[1]).parent_path() / shared->asset());
  if (!asset) return std::fprintf(stderr, "%s\n", asset.error().message.c_str()), 1;
  auto binding = sinew::graph::Binding::bind(shared, asset->skeleton, asset->clips);
  if (!binding) return std::fprintf(stderr, "%s\n", binding.error().message.c_str()), 1;
  const sinew::JointIndex joint = asset->skeleton.find(argv[2]);
  if (joint == sinew::kNoJoint) return std::fprintf(stderr, "no joint '%s'\n", argv[2]), 1;

  sinew::graph::Instance character(std::make_shared<const sinew::graph::Binding>(std::move(binding).value()));
  if (auto speed = shared->find_parameter("speed")) character.set_number(*speed, 1.0);
  std::vector<sinew::Transform> local(asset->skeleton.joint_count());
  std::vector<glm::mat4> model(local.size());
  for (int frame = 0; frame < 60; ++frame) character.update(1.0 / 60.0);
  character.evaluate(local);
  sinew::local_to_model(asset->skeleton.parents(), local, model);
  const glm::vec4 p = model[static_cast<std::size_t>(joint)][3];
  std::printf("%s after 1 s: %.6f %.6f %.6f\n", argv[2], p.x, p.y, p.z);
}
