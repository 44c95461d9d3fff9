// quadtune evaluate CONFIG --gains result.json: the evaluation job
// (jobs/evaluate.h) with its flags, output folder and summary.
#include "cli/commands/evaluate.h"

#include <filesystem>
#include <iostream>

#include "cli/io/evaluate_report.h"
#include "cli/io/output.h"
#include "quadtune/config/run_config.h"

namespace quadtune::cli {

namespace fs = std::filesystem;

jobs::EvaluateOptions EvaluateOptionsFor(const EvaluateArgs& args) {
  jobs::EvaluateOptions o;
  o.gains = args.gains;
  o.samples = args.samples;
  o.seed = args.seed;
  o.cvar_level = args.cvar_level;
  o.gain_tolerance = args.gain_tolerance;
  o.threads = args.threads;
  o.names = {"--samples", "--cvar-level", "--threads", "--gains", "--gain-tolerance"};
  return o;
}

int RunEvaluate(const EvaluateArgs& args) {
  const jobs::EvaluateOptions options = EvaluateOptionsFor(args);
  jobs::ValidateEvaluateOptions(options);
  const config::RunConfig rc = config::LoadRunConfig(args.config, args.overrides);
  // Every refusal before the folder exists: the arguments and the gains
  // file (read again by EvaluateGains, cheaply), and --out itself before
  // the work.
  jobs::ValidateEvaluate(rc, options);
  const std::vector<fs::path> files = {"evaluate.csv", "evaluate.json"};
  CheckOutputDir(ResolveOutputDir(args.out, "evaluate"), args.force, files);
  const jobs::EvaluateReport report = jobs::EvaluateGains(rc, options);
  const OutputDir out = PrepareOutputDir(args.out, args.force, "evaluate", files);
  const fs::path& dir = out.path;
  // A used folder (--force) keeps no earlier evaluate.json: written last, it
  // marks this run's complete folder.
  fs::remove(dir / "evaluate.json");
  WriteEvaluateFiles(dir, report);
  PrintEvaluateSummary(report, std::cout);
  std::cout << "results in " << dir.string() << "/\n";
  return 0;
}

}  // namespace quadtune::cli
