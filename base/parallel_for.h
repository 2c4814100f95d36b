#pragma once
// The one parallel loop of the project: std::thread workers pulling indices
// from an atomic counter. Chosen over TBB/OpenMP because the work items
// (spans, runs) are coarse and uneven, so a shared counter balances them
// without a dependency, and callers write results by index, so the output
// never depends on the thread count or the schedule.

#include <cstddef>
#include <functional>

namespace tpfit {

// Runs task(i) for every i in [0, count) on `threads` workers (0: all
// cores; never more workers than items). Returns when all are done. Tasks
// must not throw and must only write state owned by their index.
void ParallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& task);

}  // namespace tpfit
