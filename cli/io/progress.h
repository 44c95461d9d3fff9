// Progress of long commands on stderr: a bar with an ETA when stderr is a
// terminal, a plain line every few seconds otherwise, nothing when quiet.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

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

}  // namespace quadtune::cli
