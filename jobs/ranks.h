// The processes a job's work is spread over, as the job sees them: a rank
// number, a count, and byte messages between rank 0 and the others. The
// jobs (a tuning's batches, a sweep's points) are written once against this
// interface; the CLI implements it with MPI (cli/mpi/context.h), and a
// caller without ranks passes SingleRank(), on which the same code runs
// in-process.
#pragma once

#include <string>
#include <string_view>

namespace quadtune::jobs {

// Message tags, one per kind of message, so that protocols never mix.
enum class RankTag : int {
  kBroadcast = 1,    // rank 0 -> every other rank: shared setup
  kQueueReport = 2,  // worker -> rank 0: ready, or a point's result
  kQueueWork = 3,    // rank 0 -> worker: a point index, or empty to stop
  kBatch = 4,        // rank 0 -> worker: a slice of a batch, or empty to stop
  kSlice = 5,        // worker -> rank 0: the slice's evaluations
};

class Ranks {
 public:
  static constexpr int kAnySource = -1;
  virtual ~Ranks() = default;

  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }

  // Sends `bytes` to rank `destination` (waits until sent). Only with
  // size() > 1; throws std::runtime_error when the transport fails.
  virtual void Send(int destination, RankTag tag, std::string_view bytes) const = 0;
  // Waits for a message of `tag` from `source` (or kAnySource) and returns
  // its bytes; *from (optional) receives the sender's rank.
  virtual std::string Receive(int source, RankTag tag, int* from = nullptr) const = 0;
};

// Rank 0 of 1: for work that stays in this process. Send and Receive throw
// std::logic_error (there is no one to talk to).
const Ranks& SingleRank();

}  // namespace quadtune::jobs
