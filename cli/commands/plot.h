// quadtune plot DIR (cli/commands/plot.cc documents the figures).
#pragma once

#include <cstdint>
#include <string>

namespace quadtune::cli {

// The largest CSV plot reads (each file; docs/troubleshooting.md): far above
// any run's (a long trajectory is tens of MB), far below what would exhaust
// memory. --max-bytes raises it.
inline constexpr uint64_t kDefaultPlotMaxBytes = uint64_t{256} << 20;

struct PlotArgs {
  std::string dir;
  uint64_t max_bytes = kDefaultPlotMaxBytes;
};
// 0 when every figure rendered; 1 when gnuplot is missing or failed; 2 when
// DIR holds nothing to plot. An input that is not what quadtune writes (not
// a regular file, over max_bytes, a malformed CSV or config.resolved.yaml)
// throws config::ConfigError (exit 2) before anything is written.
int RunPlot(const PlotArgs& args);

}  // namespace quadtune::cli
