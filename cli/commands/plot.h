// quadtune plot DIR (cli/commands/plot.cc documents the figures).
#pragma once

#include <string>

namespace quadtune::cli {

struct PlotArgs {
  std::string dir;
};
// 0 when every figure rendered; 1 when gnuplot is missing or failed; 2 when
// DIR holds nothing to plot.
int RunPlot(const PlotArgs& args);

}  // namespace quadtune::cli
