// Which compiled copy of the matrix kernels (blend_two, local_to_model, compute_skinning_palette)
// the runtime runs. A runtime built below x86-64-v3 (SINEW_X86_64_LEVEL=v1 or v2) also carries a
// copy compiled for x86-64-v3 and uses it on CPUs that have AVX2 and FMA; the results agree with
// the baseline copy to float rounding (fused multiply-adds round once), not bit for bit.
#pragma once

namespace sinew {

enum class KernelIsa {
  kBuild,      // compiled for the level the runtime was built for
  kX86_64_v3,  // AVX2 + FMA copy (only in builds below v3, on CPUs with x86-64-v3)
};

// The copy in use. Chosen on first use: kX86_64_v3 when built and supported, unless the
// environment variable SINEW_KERNEL_ISA is "build" (to measure the baseline on any machine).
KernelIsa kernel_isa();

// Switches copies; returns false, changing nothing, when `isa` is not in this build or not
// supported by this CPU. For tests and benchmarks: not to be called while another thread runs
// the kernels.
bool set_kernel_isa(KernelIsa isa);

}  // namespace sinew
