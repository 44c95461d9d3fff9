// The ranks of a run started by mpirun (or srun), behind a small interface so
// that MPI's own types stay in cli/mpi/context.cc. Everything above it (the sweep
// work queue, batches spread over ranks) is written once against this
// interface; built without MPI (QUADTUNE_WITH_MPI off) or started without a
// launcher, the world is a single rank and that same code runs in-process.
//
// Messages are byte strings between rank 0 and the others. A rank that waits
// for one polls with a growing sleep (up to 2 ms) instead of spinning, so an
// idle rank leaves its core to the threads of the ranks that compute.
//
// Failures: every MPI call returns its error (MPI_ERRORS_RETURN) and a
// failing one throws std::runtime_error naming the call and MPI's message.
// A rank that dies (signal, exit without MPI_Finalize) is noticed by Open
// MPI's launcher, which kills the other ranks and reports which one died, so
// a run never hangs on a lost rank (see docs/scaling.md).
#pragma once

#include <string>
#include <string_view>

#include "quadtune/jobs/ranks.h"

namespace quadtune::cli {

// The jobs' message tags (jobs/ranks.h).
using MpiTag = jobs::RankTag;

class MpiContext final : public jobs::Ranks {
 public:
  // This process's world: MPI_COMM_WORLD once an MpiSession has started it,
  // else rank 0 of 1.
  static const MpiContext& World();
  // Rank 0 of 1, whatever the world: for work that stays in this process.
  static const MpiContext& Single();

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  // Sends `bytes` to rank `destination` (waits, polling, until sent). Only
  // with size() > 1; throws std::runtime_error on an MPI error.
  void Send(int destination, MpiTag tag, std::string_view bytes) const override;
  // Waits, polling, for a message of `tag` from `source` (or kAnySource) and
  // returns its bytes; *from (optional) receives the sender's rank.
  std::string Receive(int source, MpiTag tag, int* from = nullptr) const override;
  // Rank 0's `bytes` on every rank (rank 0 sends, the others receive; the
  // others' argument is ignored). With one rank, returns `bytes`.
  std::string Broadcast(const std::string& bytes) const;
  // Ends every rank of the run with `exit_code` (MPI_Abort); without MPI,
  // std::exit.
  [[noreturn]] void Abort(int exit_code) const;

 private:
  friend class MpiSession;
  int rank_ = 0;
  int size_ = 1;
};

// Starts MPI for main() when the process was started by a launcher (mpirun,
// mpiexec, srun: its environment says so) and finalizes it when destroyed;
// otherwise does nothing, so a plain `quadtune ...` never touches MPI.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // main()'s exit status, made safe for a run of several ranks: a failing
  // rank (status != 0) ends the whole run with its status, since the others
  // may be waiting for it. Rank 0 ends it at once; another rank waits a
  // second first, so that rank 0, when it fails the same way (a bad config),
  // gets to print its message before the run is torn down.
  int Exit(int status) const;

 private:
  bool started_ = false;
};

// Whether this binary was built with MPI (QUADTUNE_WITH_MPI).
bool MpiBuilt();

}  // namespace quadtune::cli
