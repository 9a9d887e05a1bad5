// Pool: runs a loop over [0, count) on several threads (oneTBB underneath, hidden here), for the
// layers above the runtime: the scene's World and `sinew bench` update many characters at once.
// The runtime itself stays single-threaded and reentrant; each index must touch only its own
// data, so the result never depends on the thread count or on scheduling.
#pragma once

#include <cstddef>
#include <memory>

namespace sinew::parallel {

// Hardware threads this process may use (at least 1).
std::size_t hardware_threads();

class Pool {
 public:
  // Up to `threads` threads, the calling thread included; 0, or more than hardware_threads()
  // (oneTBB starts no more workers than that), means hardware_threads(). With one thread every
  // loop runs inline on the caller and oneTBB is never entered.
  explicit Pool(std::size_t threads = 0);
  ~Pool();
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  std::size_t threads() const { return threads_; }
  // Inside a for_ranges body: which of the pool's threads runs it, 0 <= index < threads(), for
  // per-thread scratch buffers. 0 on a thread outside any pool.
  static std::size_t thread_index();

  // Calls body(begin, end) on disjoint contiguous ranges that together cover [0, count),
  // concurrently, and returns when all are done. Ranges are split down to about `grain` indices
  // and handed to whichever thread is idle (oneTBB's work stealing), so a thread that another
  // process preempts does not hold the loop up; which thread gets which range varies from call
  // to call. body must not throw. Does not call operator new after the pool's construction
  // (oneTBB's task pools are its own and are warmed up there).
  template <typename Body>
  void for_ranges(std::size_t count, std::size_t grain, Body& body) {
    if (count == 0) return;
    if (threads_ <= 1 || count <= grain) {
      body(std::size_t{0}, count);
      return;
    }
    run(count, grain == 0 ? 1 : grain,
        [](void* context, std::size_t begin, std::size_t end) { (*static_cast<Body*>(context))(begin, end); },
        &body);
  }

 private:
  using RangeFn = void (*)(void* context, std::size_t begin, std::size_t end);
  void run(std::size_t count, std::size_t grain, RangeFn fn, void* context);

  struct Arena;
  std::size_t threads_;
  std::unique_ptr<Arena> arena_;  // nullptr with one thread
};

}  // namespace sinew::parallel
