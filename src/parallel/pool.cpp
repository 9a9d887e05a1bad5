// Pool over a oneTBB task arena limited to the pool's thread count.
#include "sinew/parallel/pool.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

namespace sinew::parallel {

std::size_t hardware_threads() {
  const int n = oneapi::tbb::info::default_concurrency();
  return n > 0 ? static_cast<std::size_t>(n) : 1;
}

std::size_t Pool::thread_index() {
  const int index = oneapi::tbb::this_task_arena::current_thread_index();
  return index >= 0 ? static_cast<std::size_t>(index) : 0;
}

struct Pool::Arena {
  explicit Arena(std::size_t threads) : arena(static_cast<int>(threads)) {}
  oneapi::tbb::task_arena arena;
};

Pool::Pool(std::size_t threads)
    : threads_(threads == 0 || threads > hardware_threads() ? hardware_threads() : threads) {
  if (threads_ > 1) {
    arena_ = std::make_unique<Arena>(threads_);
    arena_->arena.initialize();
    // oneTBB allocates on the first loop it runs (once per process); do it here, not in a frame.
    auto nothing = [](std::size_t, std::size_t) {};
    for_ranges(threads_ * 4, 1, nothing);
  }
}

Pool::~Pool() = default;

void Pool::run(std::size_t count, std::size_t grain, RangeFn fn, void* context) {
  arena_->arena.execute([&] {
    // auto_partitioner: chunks stolen by idle threads (a thread preempted by another process does
    // not hold the frame up).
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<std::size_t>(0, count, grain),
        [&](const oneapi::tbb::blocked_range<std::size_t>& r) { fn(context, r.begin(), r.end()); },
        oneapi::tbb::auto_partitioner());
  });
}

}  // namespace sinew::parallel
