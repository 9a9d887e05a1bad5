// The child-process sandbox of the Assimp path.
//
// How it works: fork(); the child redirects its stdout to /dev/null (Assimp's loggers must not
// mix into the caller's output) and its stderr to a memfd of at most 1 MiB (the parent puts
// Assimp's "ai_assert failure in FILE(LINE): EXPR" or glibc's heap-check line into the error
// and copies anything else, such as sanitizer reports, to its own stderr), lowers RLIMIT_AS to the
// address space mapped at the fork plus the memory limit and RLIMIT_CPU to the time limit plus
// one second, asks the kernel to kill it if the parent dies (PR_SET_PDEATHSIG), runs the work,
// writes one status byte and a message to a pipe and leaves with _exit (no atexit handlers, no
// flushing of the stdio buffers it inherited). The parent polls the pipe with a wall-clock
// deadline, checks the child with waitpid(WNOHANG) on every wake-up (so a descriptor held open
// by some other fork of another thread cannot stall it), SIGKILLs it at the deadline and always
// reaps it. EINTR is retried everywhere.
//
// Threads: fork copies only the calling thread. The child runs Assimp, which allocates; glibc's
// malloc resets its locks in the child, and no other lock of Sinew is taken there. A lock held
// by another thread of the caller at the fork (say inside a logger of the caller's) could
// deadlock the child: the deadline then kills it and the import fails with the time message.
//
// AddressSanitizer: ASan reserves terabytes of shadow memory, so any RLIMIT_AS breaks it. Under
// __SANITIZE_ADDRESS__ / __has_feature(address_sanitizer) no RLIMIT_AS is set; the time limit
// remains and ASan's allocator refuses absurd sizes itself (allocation-size-too-big, reported on
// stderr, the child then exits with status 1 and the import fails as a crash).
//
// Overhead: the file is imported twice (child, then parent), plus the fork. Measured importing
// assets/PabLocomotion/locomotions.fbx on the shared 2-core development machine (RelWithDebInfo,
// `assimp_hostile_test --gtest_filter=*NormalFbx*` prints both): at load average 3.4, best of 7
// 0.129 s with the child against 0.049 s without (median 0.180 s / 0.058 s); at load 7, best of
// 5 0.193 s against 0.083 s.
#include "assimp_sandbox.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define SINEW_SANDBOX_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SINEW_SANDBOX_ASAN 1
#endif
#endif

namespace sinew::assimp_detail {
namespace {

constexpr char kOk = 'O';
constexpr char kError = 'E';
constexpr char kOutOfMemory = 'M';
constexpr std::size_t kMaxMessage = 4096;
constexpr rlim_t kMaxStderr = 1 << 20;

// What the child wrote to stderr (captured in a memfd), at most its last 64 KiB.
std::string read_captured(int fd) {
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || st.st_size <= 0) return {};
  const auto size = static_cast<std::size_t>(st.st_size);
  const std::size_t keep = std::min<std::size_t>(size, 64 * 1024);
  std::string text(keep, '\0');
  const ssize_t n = ::pread(fd, text.data(), keep, static_cast<off_t>(size - keep));
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  return text;
}

// In sanitizer builds: "==123==ERROR: AddressSanitizer: attempting double-free on 0x6290..."
// becomes "found by AddressSanitizer: attempting double-free" (the report's kind, without the
// address and without the report's own "ERROR:" marker, which tests look for in this process).
std::string sanitizer_reason(const std::string& line) {
  const std::size_t at = line.find("ERROR: AddressSanitizer: ");
  if (at == std::string::npos) return {};
  std::string kind = line.substr(at + 25);  // "stack-overflow on address 0x...", "SEGV on unknown address ..."
  if (const std::size_t on = kind.find(" on "); on != std::string::npos) kind.resize(on);
  if (const std::size_t addr = kind.find(" 0x"); addr != std::string::npos) kind.resize(addr);
  return "found by AddressSanitizer: " + kind;
}

// The line of the child's stderr that says why it aborted: Assimp's "ai_assert failure in ...",
// glibc's heap-check message ("free(): double free detected in tcache 2"), or a sanitizer
// report's first line. Empty if none.
std::string abort_reason(const std::string& captured) {
  std::string found;
  std::size_t pos = 0;
  while (pos < captured.size()) {
    std::size_t end = captured.find('\n', pos);
    if (end == std::string::npos) end = captured.size();
    const std::string line = captured.substr(pos, end - pos);
    pos = end + 1;
    if (line.starts_with("ai_assert failure in ") || line.starts_with("free(): ") || line.starts_with("malloc(): ") ||
        line.starts_with("realloc(): ") || line.starts_with("double free or corruption")) {
      found = line.substr(0, 200);
    } else if (found.empty()) {
      found = sanitizer_reason(line).substr(0, 200);
    }
  }
  for (char& c : found) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return found;
}

// Bytes of address space mapped now (first field of /proc/self/statm, in pages); 0 if unknown.
std::uint64_t mapped_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long long pages = 0;
  const int got = std::fscanf(f, "%llu", &pages);
  std::fclose(f);
  const long page = sysconf(_SC_PAGESIZE);
  return got == 1 && page > 0 ? pages * static_cast<std::uint64_t>(page) : 0;
}

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void child_main(int out, int err, std::uint64_t as_limit, double time_limit_s, const SandboxWork& work,
                             const std::string& path) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (devnull >= 0) ::dup2(devnull, STDOUT_FILENO);
  if (err >= 0) {
    ::dup2(err, STDERR_FILENO);
    // At most kMaxStderr bytes; past that writes fail (EFBIG) instead of raising SIGXFSZ.
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit r{kMaxStderr, kMaxStderr};
    ::setrlimit(RLIMIT_FSIZE, &r);
  }
  if (as_limit > 0) {
    const rlimit r{as_limit, as_limit};
    ::setrlimit(RLIMIT_AS, &r);
  }
  if (time_limit_s > 0) {
    const auto cpu = static_cast<rlim_t>(std::ceil(time_limit_s)) + 1;
    const rlimit r{cpu, cpu + 1};
    ::setrlimit(RLIMIT_CPU, &r);
  }
  std::string reply;
  try {
    std::optional<std::string> message = work();
    reply = message ? kError + *message : std::string(1, kOk);
  } catch (const std::bad_alloc&) {
    reply.assign(1, kOutOfMemory);
  } catch (const std::exception& e) {
    reply = kError + path + ": Assimp could not import it: " + e.what();
  } catch (...) {
    reply = kError + path + ": Assimp could not import it: unknown exception";
  }
  if (reply.size() > kMaxMessage) reply.resize(kMaxMessage);
  write_all(out, reply.data(), reply.size());
  ::_exit(0);
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGABRT: return "SIGABRT";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGTRAP: return "SIGTRAP";
    case SIGSYS: return "SIGSYS";
    case SIGXCPU: return "SIGXCPU";
    default: return "signal " + std::to_string(sig);
  }
}

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

bool sandbox_limits_memory() {
#if defined(SINEW_SANDBOX_ASAN)
  return false;
#else
  return true;
#endif
}

std::string format_bytes(std::uint64_t bytes) {
  constexpr double kMiB = 1024.0 * 1024.0, kGiB = kMiB * 1024.0;
  char buf[48];
  const double b = static_cast<double>(bytes);
  if (b >= kGiB) std::snprintf(buf, sizeof buf, "%g GiB", b / kGiB);
  else if (b >= kMiB) std::snprintf(buf, sizeof buf, "%g MiB", b / kMiB);
  else std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
  return buf;
}

std::optional<Error> run_in_child(const std::string& path, const SandboxLimits& requested, const SandboxWork& work) {
  SandboxLimits limits = requested;  // NaN, infinite or negative: no time limit; at most ~30 years
  limits.time_limit_s = std::isfinite(limits.time_limit_s) && limits.time_limit_s > 0 ? std::min(limits.time_limit_s, 1e9) : 0.0;
  const std::string hint = "; the file is malformed or uses something Assimp 5.2.5 cannot read";
  std::uint64_t as_limit = 0;
  if (limits.memory_limit_bytes > 0 && sandbox_limits_memory()) {
    const std::uint64_t base = mapped_bytes();
    as_limit = base + limits.memory_limit_bytes < base ? 0 : base + limits.memory_limit_bytes;
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    return Error{path + ": cannot start the Assimp child process (pipe: " + std::strerror(errno) + ")"};
  }
  // The child's stderr goes to a memory file: the parent names an abort's reason in its message
  // and passes anything else (sanitizer reports) on to its own stderr.
  const int err_fd = ::memfd_create("sinew-assimp-stderr", MFD_CLOEXEC);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    if (err_fd >= 0) ::close(err_fd);
    return Error{path + ": cannot start the Assimp child process (fork: " + std::strerror(err) + ")"};
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], err_fd, as_limit, limits.time_limit_s, work, path);
  }
  ::close(fds[1]);
  const int in = fds[0];
  ::fcntl(in, F_SETFL, ::fcntl(in, F_GETFL) | O_NONBLOCK);

  using Clock = std::chrono::steady_clock;
  const bool timed = limits.time_limit_s > 0;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timed ? limits.time_limit_s : 0.0));
  std::string reply;
  bool eof = false, reaped = false, timed_out = false;
  int status = 0;
  auto drain = [&] {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(in, buf, sizeof buf);
      if (n > 0) {
        if (reply.size() < kMaxMessage) reply.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n == 0) eof = true;
      else if (errno == EINTR) continue;
      return;
    }
  };
  auto try_reap = [&](int flags) {
    for (;;) {
      const pid_t r = ::waitpid(pid, &status, flags);
      if (r == pid) reaped = true;
      if (r < 0 && errno == EINTR) continue;
      if (r < 0 && errno == ECHILD) {  // SIGCHLD ignored by the caller: the kernel reaped it
        reaped = true;
        status = 0;
      }
      return;
    }
  };
  while (!reaped) {
    int wait_ms = 50;
    if (timed) {
      // Rounded up: truncating killed the child up to 1 ms before the limit (a test saw 0.19998 s
      // for a 0.2 s limit, and the message says "longer than 0.2 s").
      const auto now = Clock::now();
      const auto left = now >= deadline ? 0 : std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count();
      if (left <= 0) {
        ::kill(pid, SIGKILL);
        timed_out = true;
        try_reap(0);
        break;
      }
      wait_ms = static_cast<int>(std::min<long long>(left, wait_ms));
    }
    if (!eof) {
      pollfd p{in, POLLIN, 0};
      const int r = ::poll(&p, 1, wait_ms);
      if (r > 0) drain();
    } else {
      ::poll(nullptr, 0, 1);  // the pipe is closed: the child is exiting
    }
    try_reap(WNOHANG);
  }
  drain();
  ::close(in);
  const std::string captured = read_captured(err_fd);
  if (err_fd >= 0) ::close(err_fd);
  const std::string reason = abort_reason(captured);
  // Pass on what the child said that no message carries; a sanitizer report on Assimp's code is
  // summarised in the message instead (its full text only with SINEW_ASSIMP_CHILD_STDERR=1).
  const bool sanitizer_report = reason.starts_with("found by ");
  if (!captured.empty() && (reason.empty() || captured.size() > reason.size() + 1) &&
      (!sanitizer_report || std::getenv("SINEW_ASSIMP_CHILD_STDERR") != nullptr)) {
    write_all(STDERR_FILENO, captured.data(), captured.size());
  }

  if (!timed_out && !reply.empty()) {
    if (reply[0] == kOk) return std::nullopt;
    if (reply[0] == kError) return Error{reply.substr(1)};
    if (reply[0] == kOutOfMemory) {
      return Error{path + ": Assimp ran out of the " + format_bytes(limits.memory_limit_bytes) + " memory limit reading it"};
    }
  }
  const std::string limit_s = format_seconds(limits.time_limit_s);
  if (timed_out || (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)) {
    return Error{path + ": Assimp took longer than " + limit_s + " s reading it (the time limit)" + hint};
  }
  const std::string memory = path + ": Assimp ran out of the " + format_bytes(limits.memory_limit_bytes) + " memory limit reading it";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    // std::terminate on a bad_alloc thrown where Assimp cannot pass it on: the memory limit.
    if (sig == SIGABRT && captured.find("std::bad_alloc") != std::string::npos) return Error{memory};
    if (sig == SIGKILL) {
      return Error{path + ": Assimp's child process was killed (SIGKILL) reading it, perhaps by the system running out of memory"};
    }
    return Error{path + ": Assimp crashed reading it (" + signal_name(sig) + (reason.empty() ? "" : ": " + reason) + ")" + hint};
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (sanitizer_report) return Error{path + ": Assimp crashed reading it (" + reason + ")" + hint};
  return Error{path + ": Assimp crashed reading it (its child process exited with status " + std::to_string(code) +
               " and no result)" + hint};
}

}  // namespace sinew::assimp_detail
