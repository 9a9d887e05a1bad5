// Internal: runs a piece of work (the Assimp import) in a forked child process with a memory and a
// time limit, so that a crash, an abort, a hang or runaway allocation inside Assimp becomes an
// error naming the file instead of ending or stalling this process. POSIX only.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "sinew/runtime/result.hpp"

namespace sinew::assimp_detail {

struct SandboxLimits {
  double time_limit_s = 120.0;  // wall-clock seconds the child may run; <= 0 or not finite: no limit
  // Bytes of address space the child may add to what the process had mapped at the fork (RLIMIT_AS);
  // 0: no limit. Not applied in AddressSanitizer builds (see assimp_sandbox.cpp).
  std::uint64_t memory_limit_bytes = std::uint64_t{8} << 30;
};

// What the child's work reports: std::nullopt on success, else an error message (already naming
// the file). Runs in the child only; it must not rely on other threads of the parent.
using SandboxWork = std::function<std::optional<std::string>()>;

// Runs `work` in a child process. Returns std::nullopt when the child reported success; the
// child's own message when it reported an error; otherwise an error "PATH: Assimp crashed reading
// it (SIGSEGV); ...", "PATH: Assimp ran out of the 8 GiB memory limit reading it", "PATH: Assimp
// took longer than 120 s reading it; ...". `path` is the file named in those messages.
std::optional<Error> run_in_child(const std::string& path, const SandboxLimits& limits, const SandboxWork& work);

// "8 GiB", "64 MiB", "1.5 GiB": how the messages print a byte limit.
std::string format_bytes(std::uint64_t bytes);

// Whether RLIMIT_AS is applied in this build (false under AddressSanitizer).
bool sandbox_limits_memory();

}  // namespace sinew::assimp_detail
