// quadtune bench: the performance figures (ns per step, lanes, threads,
// the reference tuning, CVODE against RK4, flops, pagmo2), or with
// --scaling how the cost of a tuning grows, or with --stop-limit what exact
// early stopping could save at most. Returns the exit status.
#pragma once

#include <optional>
#include <string>

namespace quadtune::cli {

struct BenchArgs {
  bool quick = false;        // shortened horizons and tuning: seconds, not minutes
  std::string json;          // write the figures here too
  std::optional<int> lanes;  // SIMD lanes (default: the widest)
  std::string
      config_dir;  // where roac_setpoint.yaml etc. live (default: ./configs or the source tree's)
  std::string pagmo;  // bench/pagmo_bench (default: next to this executable's build tree)
  // --scaling: measure how a tuning's time and memory grow with horizon,
  // swarm size, scenarios and threads (bench/scaling.h) instead of the
  // figures above, and write scaling.json, scaling.csv and one PNG per
  // factor to `out`.
  bool scaling = false;
  std::string out = "results/scaling";
  // --stop-limit: replay the reference tuning under other stop rules (an
  // oracle for each cost term, a clairvoyant one) and print the steps and
  // wall steps each would take, lock-step and with ideal refill
  // (bench/stop_limit.h); with `json` set, write them there too.
  bool stop_limit = false;
};
int RunBench(const BenchArgs& args);

}  // namespace quadtune::cli
