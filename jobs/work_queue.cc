#include "quadtune/jobs/work_queue.h"

#include <cstdint>
#include <cstring>
#include <deque>
#include <stdexcept>

namespace quadtune::jobs {
namespace {

// Worker -> rank 0 reports: a kind byte, then (except kReady) the index as 8
// bytes and the result or error message.
constexpr char kReady = 'R', kDone = 'D', kFailed = 'E';

std::string EncodeIndex(size_t index) {
  const uint64_t v = index;
  return std::string(reinterpret_cast<const char*>(&v), sizeof v);
}

size_t DecodeIndex(const std::string& bytes, size_t offset) {
  uint64_t v = 0;
  if (bytes.size() < offset + sizeof v) throw std::runtime_error("work queue: truncated message");
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return static_cast<size_t>(v);
}

void ServeQueue(const Ranks& mpi, const std::vector<size_t>& indices,
                const WorkQueueCallbacks& cb) {
  std::deque<size_t> pending(indices.begin(), indices.end());
  bool handing_out = true;
  int retired = 0;
  while (retired < mpi.size() - 1) {
    int from = 0;
    const std::string report = mpi.Receive(Ranks::kAnySource, RankTag::kQueueReport, &from);
    if (report.empty())
      throw std::runtime_error("work queue: empty report from rank " + std::to_string(from));
    if (report[0] == kFailed) {
      // Rethrown here; main() then ends every rank (MpiSession::Exit).
      throw std::runtime_error("job " + std::to_string(DecodeIndex(report, 1)) +
                               " failed on rank " + std::to_string(from) + ": " + report.substr(9));
    }
    if (report[0] == kDone && !cb.done(DecodeIndex(report, 1), report.substr(9)))
      handing_out = false;
    if (handing_out && !pending.empty()) {
      const size_t index = pending.front();
      pending.pop_front();
      if (cb.dispatched) cb.dispatched(index, from);
      mpi.Send(from, RankTag::kQueueWork, EncodeIndex(index));
    } else {
      mpi.Send(from, RankTag::kQueueWork, "");  // stop
      ++retired;
    }
  }
}

void WorkFromQueue(const Ranks& mpi, const WorkQueueCallbacks& cb) {
  mpi.Send(0, RankTag::kQueueReport, std::string(1, kReady));
  for (;;) {
    const std::string message = mpi.Receive(0, RankTag::kQueueWork);
    if (message.empty()) return;
    const size_t index = DecodeIndex(message, 0);
    std::string report;
    try {
      report = kDone + EncodeIndex(index) + cb.work(index);
    } catch (const std::exception& e) {
      report = kFailed + EncodeIndex(index) + e.what();
    }
    mpi.Send(0, RankTag::kQueueReport, report);
  }
}

}  // namespace

void RunWorkQueue(const Ranks& mpi, const std::vector<size_t>& indices,
                  const WorkQueueCallbacks& cb) {
  if (mpi.size() == 1) {
    for (size_t index : indices) {
      if (cb.dispatched) cb.dispatched(index, 0);
      if (!cb.done(index, cb.work(index))) return;
    }
    return;
  }
  if (mpi.root()) {
    ServeQueue(mpi, indices, cb);
  } else {
    WorkFromQueue(mpi, cb);
  }
}

}  // namespace quadtune::jobs
