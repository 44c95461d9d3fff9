// quadtune bench: the performance figures (ns per step, lanes, threads,
// the reference tuning, CVODE against RK4, flops, pagmo2). Returns the exit
// status.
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
};
int RunBench(const BenchArgs& args);

}  // namespace quadtune::cli
