// quadtune check: loads a config strictly and prints its resolved form.
// Returns the exit status; throws ConfigError for bad input (exit 2).
#pragma once

#include <string>
#include <vector>

namespace quadtune::cli {

struct CheckArgs {
  std::string config;
  std::vector<std::string> overrides;
};
int RunCheck(const CheckArgs& args);

}  // namespace quadtune::cli
