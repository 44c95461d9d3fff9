// A work queue over the ranks of an Ranks, for jobs that are whole
// units (sweep points): rank 0 hands out indices one at a time to whichever
// worker asks next, so uneven jobs balance themselves, and receives each
// job's result as bytes.
//
// With one rank the same call runs every job in-process, in order. With K > 1
// ranks, rank 0 only serves (it computes nothing) and ranks 1..K-1 compute.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "quadtune/jobs/ranks.h"

namespace quadtune::jobs {

struct WorkQueueCallbacks {
  // Runs job `index` (on a worker; on rank 0 with one rank) and returns its
  // result. An exception fails the run on rank 0, naming the job and rank.
  std::function<std::string(size_t index)> work;
  // Rank 0: a job's result arrived. Returning false hands out no further
  // jobs (those running still finish and arrive).
  std::function<bool(size_t index, const std::string& result)> done;
  // Rank 0, optional: job `index` is handed to rank `rank`.
  std::function<void(size_t index, int rank)> dispatched;
};

// Every rank calls it; `indices` (rank 0's, in the order to hand them out)
// is ignored elsewhere. Returns when every handed-out job has arrived on rank
// 0 and every worker has been told to stop. Throws std::runtime_error on rank
// 0 when a job failed on a worker.
void RunWorkQueue(const Ranks& mpi, const std::vector<size_t>& indices,
                  const WorkQueueCallbacks& callbacks);

}  // namespace quadtune::jobs
