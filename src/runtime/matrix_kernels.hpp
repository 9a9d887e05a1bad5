// The matrix kernels of the frame behind one table of function pointers, so that a runtime built
// for plain x86-64 can run a copy compiled for x86-64-v3 (AVX2, FMA) on CPUs that have it.
// Internal to the runtime; the public switch is sinew/runtime/kernel_isa.hpp.
#pragma once

#include <cstddef>

#include <glm/mat4x4.hpp>

#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::kernels {

struct MatrixKernels {
  void (*blend_two)(const Transform* a, const Transform* b, float weight_b, Transform* out, std::size_t count);
  void (*local_to_model)(const JointIndex* parents, const Transform* local, glm::mat4* model, std::size_t count,
                         const glm::mat4& model_from_root);
  void (*local_to_model_listed)(const JointIndex* parents, const JointIndex* joints, std::size_t joint_count,
                                const Transform* local, glm::mat4* model, const glm::mat4& model_from_root);
  void (*skinning_palette)(const JointIndex* joints, const glm::mat4* inverse_bind, const glm::mat4* model,
                           glm::mat4* palette, std::size_t count);
};

namespace build {
extern const MatrixKernels kKernels;  // compiled for the runtime's own level (matrix_kernels.cpp)
}
namespace x86_64_v3 {
extern const MatrixKernels kKernels;  // only when SINEW_HAVE_V3_KERNELS (matrix_kernels_v3.cpp)
}

// The table in use: chosen on first use (x86-64-v3 when built and the CPU has it, unless the
// environment variable SINEW_KERNEL_ISA is "build"), or by set_kernel_isa.
const MatrixKernels& active();

}  // namespace sinew::kernels
