#pragma once
// The project's one parallel loop (fitting, evaluation, validation batches, audits, report
// figures), on oneTBB's work-stealing scheduler. Each index writes only its own results, so
// what comes out does not depend on the number of threads or the order the tasks run in.
#include <cstddef>
#include <functional>

namespace sg {

// The worker count `threads` asks for: itself when > 0, else the hardware's.
int workerCount(int threads);

// Runs task(i) for every i in [0, count) on at most workerCount(threads) threads (inline on
// the caller's thread when that is 1). The first exception a task throws is rethrown here,
// after the running tasks finish; the tasks not yet started are skipped.
void parallelFor(size_t count, int threads, const std::function<void(size_t)>& task);

}  // namespace sg
