#include "cli/mpi/context.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <thread>

#ifdef QUADTUNE_WITH_MPI
#include <mpi.h>
#endif

namespace quadtune::cli {
namespace {

MpiContext& MutableWorld() {
  static MpiContext world;
  return world;
}

// Sleeps a little longer each time it is called: the wait between two polls.
class Backoff {
 public:
  void Wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(sleep_us_));
    sleep_us_ = std::min(sleep_us_ * 2, 2000);
  }

 private:
  int sleep_us_ = 20;
};

#ifdef QUADTUNE_WITH_MPI
// Whether a launcher started this process: Open MPI's mpirun sets
// OMPI_COMM_WORLD_SIZE, PMIx launchers (srun --mpi=pmix, prterun) PMIX_RANK,
// PMI-1/2 launchers (srun --mpi=pmi2, MPICH's hydra) PMI_RANK.
bool StartedByLauncher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

void Check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char message[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, message, &length);
  throw std::runtime_error(std::string(call) + " failed: " + std::string(message, length));
}
#endif

[[noreturn]] void NoMpi(const char* what) {
  throw std::logic_error(std::string("MpiContext::") + what +
                         " with a single rank (built without MPI or not under mpirun)");
}

}  // namespace

const MpiContext& MpiContext::World() { return MutableWorld(); }

const MpiContext& MpiContext::Single() {
  static const MpiContext single;
  return single;
}

bool MpiBuilt() {
#ifdef QUADTUNE_WITH_MPI
  return true;
#else
  return false;
#endif
}

void MpiContext::Send(int destination, MpiTag tag, std::string_view bytes) const {
  if (size_ == 1) NoMpi("Send");
#ifdef QUADTUNE_WITH_MPI
  MPI_Request request;
  Check(MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination,
                  static_cast<int>(tag), MPI_COMM_WORLD, &request),
        "MPI_Isend");
  Backoff backoff;
  for (;;) {
    int done = 0;
    Check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    backoff.Wait();
  }
#endif
}

std::string MpiContext::Receive(int source, MpiTag tag, int* from) const {
  if (size_ == 1) NoMpi("Receive");
#ifdef QUADTUNE_WITH_MPI
  MPI_Status status;
  Backoff backoff;
  for (;;) {
    int ready = 0;
    Check(MPI_Iprobe(source == kAnySource ? MPI_ANY_SOURCE : source, static_cast<int>(tag),
                     MPI_COMM_WORLD, &ready, &status),
          "MPI_Iprobe");
    if (ready) break;
    backoff.Wait();
  }
  int count = 0;
  Check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  std::string bytes(static_cast<size_t>(count), '\0');
  // Receive from the probed sender, so that a kAnySource probe and this
  // receive match the same message.
  Check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, static_cast<int>(tag),
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  if (from != nullptr) *from = status.MPI_SOURCE;
  return bytes;
#else
  return {};
#endif
}

std::string MpiContext::Broadcast(const std::string& bytes) const {
  if (size_ == 1) return bytes;
  if (root()) {
    for (int r = 1; r < size_; ++r) Send(r, MpiTag::kBroadcast, bytes);
    return bytes;
  }
  return Receive(0, MpiTag::kBroadcast);
}

void MpiContext::Abort(int exit_code) const {
#ifdef QUADTUNE_WITH_MPI
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  std::exit(exit_code);
}

MpiSession::MpiSession(int* argc, char*** argv) {
#ifdef QUADTUNE_WITH_MPI
  if (!StartedByLauncher()) return;
  // Only the main thread calls MPI; the thread pools inside a rank never do.
  int provided = 0;
  Check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  started_ = true;
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MpiContext& world = MutableWorld();
  Check(MPI_Comm_rank(MPI_COMM_WORLD, &world.rank_), "MPI_Comm_rank");
  Check(MPI_Comm_size(MPI_COMM_WORLD, &world.size_), "MPI_Comm_size");
  // A stub MPI_Comm_rank (MUMPS's sequential library exports one) answers 0
  // on every rank: the ranks must add up to 0 + 1 + ... + (size - 1).
  long rank = world.rank_, sum = 0;
  Check(MPI_Allreduce(&rank, &sum, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
  if (sum != static_cast<long>(world.size_) * (world.size_ - 1) / 2)
    throw std::runtime_error(
        "MPI_Comm_rank gives the same rank on several processes: a library linked before libmpi "
        "(MUMPS's sequential build) shadows MPI's symbols; link MPI first");
#endif
}

MpiSession::~MpiSession() {
#ifdef QUADTUNE_WITH_MPI
  if (started_) MPI_Finalize();
#endif
}

int MpiSession::Exit(int status) const {
  const MpiContext& world = MpiContext::World();
  if (status == 0 || world.size() == 1) return status;
  if (!world.root()) std::this_thread::sleep_for(std::chrono::seconds(1));
  std::cout.flush();
  std::cerr.flush();
  world.Abort(status);
}

}  // namespace quadtune::cli
