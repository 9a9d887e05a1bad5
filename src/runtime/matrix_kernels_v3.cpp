// The matrix kernels again, compiled with -march=x86-64-v3 (src/runtime/CMakeLists.txt) in a
// runtime built below v3; matrix_kernels.cpp picks them on CPUs that have AVX2 and FMA.
#define SINEW_KERNELS_NS x86_64_v3
#define SINEW_KERNELS_TABLE kKernels
#include "matrix_kernels.inl"
