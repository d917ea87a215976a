#include "sphereguard/common/parallel_for.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <thread>

namespace sg {

int workerCount(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallelFor(size_t count, int threads, const std::function<void(size_t)>& task) {
  const int workers = static_cast<int>(std::min<size_t>(count, static_cast<size_t>(workerCount(threads))));
  if (workers <= 1) {
    for (size_t i = 0; i < count; ++i) task(i);
    return;
  }
  // An arena of `workers` threads (the caller among them), one index per task: the tasks are
  // long (a link's fit, a simulated run), so stealing single indices balances them best.
  tbb::task_arena arena(workers);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 1), [&](const tbb::blocked_range<size_t>& range) {
      for (size_t i = range.begin(); i != range.end(); ++i) task(i);
    });
  });
}

}  // namespace sg
