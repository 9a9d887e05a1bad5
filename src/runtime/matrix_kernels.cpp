// The matrix kernels compiled for the runtime's own level, and the choice between them and the
// x86-64-v3 copy (matrix_kernels_v3.cpp).
#include "sinew/runtime/kernel_isa.hpp"

#include <cstdlib>
#include <cstring>

#define SINEW_KERNELS_NS build
#define SINEW_KERNELS_TABLE kKernels
#include "matrix_kernels.inl"

namespace sinew {
namespace {

bool v3_available() {
#if defined(SINEW_HAVE_V3_KERNELS)
  __builtin_cpu_init();
  return __builtin_cpu_supports("x86-64-v3");
#else
  return false;
#endif
}

const kernels::MatrixKernels* table_for(KernelIsa isa) {
#if defined(SINEW_HAVE_V3_KERNELS)
  if (isa == KernelIsa::kX86_64_v3) return &kernels::x86_64_v3::kKernels;
#else
  (void)isa;
#endif
  return &kernels::build::kKernels;
}

const kernels::MatrixKernels*& active_table() {
  static const kernels::MatrixKernels* table = [] {
    const char* forced = std::getenv("SINEW_KERNEL_ISA");
    const bool build_only = forced != nullptr && std::strcmp(forced, "build") == 0;
    return table_for(v3_available() && !build_only ? KernelIsa::kX86_64_v3 : KernelIsa::kBuild);
  }();
  return table;
}

}  // namespace

const kernels::MatrixKernels& kernels::active() { return *active_table(); }

KernelIsa kernel_isa() {
  return active_table() == &kernels::build::kKernels ? KernelIsa::kBuild : KernelIsa::kX86_64_v3;
}

bool set_kernel_isa(KernelIsa isa) {
  if (isa == KernelIsa::kX86_64_v3 && !v3_available()) return false;
  active_table() = table_for(isa);
  return true;
}

}  // namespace sinew
