// Progress of long commands on stderr: a bar with an ETA when stderr is a
// terminal, a plain line every few seconds otherwise, nothing when quiet.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "quadtune/jobs/tuning_progress.h"

namespace quadtune::cli {

class Progress {
 public:
  Progress(bool quiet, int64_t total, std::string label);
  // Called from the optimiser's thread after each batch.
  void Update(int64_t done, double best);
  void Finish();

 private:
  bool quiet_, tty_;
  int64_t total_;
  std::string label_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

// A Progress per tuning of a job that runs many (sweep, compare), labelled
// "tune" as tune's own, unless `quiet`: made when a tuning begins (its
// budget is the total), finished when it ends. The callbacks share one
// line, for the one tuning a caller runs at a time.
jobs::TuningProgress TuningProgressLine(bool quiet);

}  // namespace quadtune::cli
