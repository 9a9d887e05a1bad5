// A two-joint skeleton built in code, posed and put in model space: the runtime needs no files.
#include <cstdio>
#include <vector>

#include <sinew/runtime/pose_ops.hpp>
#include <sinew/runtime/skeleton.hpp>

int main() {
  sinew::Transform tip;
  tip.translation = {0.0f, 2.0f, 0.0f};
  auto skeleton = sinew::Skeleton::create({sinew::kNoJoint, 0}, {"root", "tip"}, {sinew::Transform{}, tip});
  if (!skeleton) return std::fprintf(stderr, "%s\n", skeleton.error().message.c_str()), 1;
  std::vector<glm::mat4> model(2);
  sinew::local_to_model(skeleton->parents(), skeleton->rest_local(), model);
  std::printf("tip: %.1f %.1f %.1f\n", model[1][3].x, model[1][3].y, model[1][3].z);
}
