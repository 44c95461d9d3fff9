#include "cli/io/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace quadtune::cli {

Progress::Progress(bool quiet, int64_t total, std::string label)
    : quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) == 1),
      total_(total > 0 ? total : 1),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::Update(int64_t done, double best) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  // A terminal redraws at most 10 times a second; a log gets a line every 5 s.
  if (since_last < (tty_ ? 0.1 : 5.0) && done < total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = std::fmin(1.0, static_cast<double>(done) / total_);
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%%  %lld evals  best J %.6g  ETA %.0f s ",
                 label_.c_str(), filled, "##############################", width - filled, "",
                 100.0 * fraction, static_cast<long long>(done), best, eta);
  } else {
    std::fprintf(stderr, "%s: %lld/%lld evaluations, best J %.6g, elapsed %.1f s, ETA %.0f s\n",
                 label_.c_str(), static_cast<long long>(done), static_cast<long long>(total_), best,
                 elapsed, eta);
  }
  std::fflush(stderr);
  printed_ = true;
}

void Progress::Finish() {
  if (!quiet_ && tty_ && printed_) std::fprintf(stderr, "\n");
}

jobs::TuningProgress TuningProgressLine(bool quiet) {
  auto line = std::make_shared<std::optional<Progress>>();
  jobs::TuningProgress p;
  p.begin = [line, quiet](const jobs::TuningSetup& setup) {
    line->emplace(quiet, setup.options().max_evaluations, "tune");
  };
  p.update = [line](int64_t evaluations, double best) { (*line)->Update(evaluations, best); };
  p.end = [line] { (*line)->Finish(); };
  return p;
}

}  // namespace quadtune::cli
