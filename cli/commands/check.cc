// quadtune check: a config, validated and resolved.
#include "cli/commands/check.h"

#include <iostream>

#include "quadtune/config/run_config.h"

namespace quadtune::cli {

int RunCheck(const CheckArgs& args) {
  const config::RunConfig rc = config::LoadRunConfig(args.config, args.overrides);
  std::cout << "# " << args.config << ": valid\n" << config::EmitYaml(rc.resolved);
  return 0;
}

}  // namespace quadtune::cli
