// quadtune tune: minimise a config's cost over its tuning gains.
#include "cli/commands/tune.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli/interrupt.h"
#include "cli/io/output.h"
#include "cli/io/progress.h"
#include "cli/io/tune_report.h"
#include "cli/mpi/context.h"
#include "quadtune/config/run_config.h"
#include "quadtune/jobs/checkpoint.h"
#include "quadtune/jobs/tuning_progress.h"
#include "quadtune/jobs/tuning_setup.h"

namespace quadtune::cli {

jobs::TuneOptions TuneOptionsFor(const TuneArgs& args) {
  jobs::TuneOptions o;
  o.setup.lanes = args.lanes;
  o.setup.lanes_label = "--lanes";
  o.early_stop = args.early_stop;
  o.stop = args.stop;
  o.interrupt = [extra = args.interrupt] { return InterruptRequested() || (extra && extra()); };
  return o;
}

jobs::TuneReport RunTuningCommand(const config::RunConfig& rc, const TuneArgs& args) {
  return jobs::RunTuningWithProgress(rc, TuneOptionsFor(args), TuningProgressLine(args.quiet));
}

std::vector<std::string> TuneOverrides(const TuneArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (!args.optimizer.empty()) overrides.push_back("tuning.optimizer=" + args.optimizer);
  if (args.seed) overrides.push_back("tuning.seed=" + std::to_string(*args.seed));
  if (args.threads) overrides.push_back("tuning.threads=" + std::to_string(*args.threads));
  if (args.max_evals)
    overrides.push_back("tuning.max_evaluations=" + std::to_string(*args.max_evals));
  return overrides;
}

int RunTune(const TuneArgs& args) {
  // Under mpirun every rank loads the same config; rank 0 runs the optimiser
  // and writes, the others evaluate slices of its batches (docs/scaling.md).
  const MpiContext& mpi = MpiContext::World();
  const std::vector<std::string> overrides = TuneOverrides(args);
  std::filesystem::path dir;
  // The folder's claim (one writer per folder) and what this run made of it;
  // under mpirun only rank 0 writes, so only rank 0 claims.
  OutputDir out;
  jobs::TuneOptions options = TuneOptionsFor(args);
  config::RunConfig rc;
  if (!args.resume.empty()) {
    // The run's own resolved config and checkpoint, so it carries on exactly.
    dir = args.resume;
    const std::filesystem::path checkpoint = dir / "checkpoint.json";
    const std::filesystem::path resolved = dir / "config.resolved.yaml";
    if (!std::filesystem::exists(checkpoint))
      throw config::ConfigError("--resume '" + args.resume +
                                "': no checkpoint.json there (run tune with --checkpoint-every)");
    // Claimed before anything is read: the checkpoint then cannot change
    // under this run, and a folder it cannot write is refused before the work.
    if (mpi.root()) {
      out.lock = ClaimOutputDir(dir, "tune", "--resume");
      CheckOutputNames(dir, TuneFileNames(), "--resume");
    }
    rc = config::LoadRunConfig(resolved.string(), overrides);
    std::ifstream in(checkpoint);
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      options.resume_from = jobs::PsoStateFromJson(j);
      // The config the checkpoint was written for, before its shape is
      // checked: a changed config is named as such, not as a bad swarm.
      jobs::CheckCheckpointConfig(jobs::CheckpointConfigFromJson(j), config::EmitYaml(rc.resolved),
                                  checkpoint.string(), resolved.string());
    } catch (const config::ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw config::ConfigError(checkpoint.string() + ": " + e.what());
    }
    options.checkpoint_source = checkpoint.string();
  } else {
    rc = config::LoadRunConfig(args.config, overrides);
  }
  // Built once: every refusal before the folder exists, then the run.
  options.checkpoint_every = args.checkpoint_every;
  const jobs::TuningSetup setup(rc, options.setup);
  jobs::ValidateTuning(setup, options);
  if (args.resume.empty() && mpi.root()) {
    out = PrepareOutputDir(args.out, args.force, "tune", TuneFileNames());
    dir = out.path;
    try {
      // A used folder (--force) keeps no result.json or checkpoint.json of
      // an earlier run: result.json marks this run's complete folder, and a
      // resume must find this run's checkpoint or none.
      for (const char* stale : {"result.json", "checkpoint.json"})
        std::filesystem::remove(dir / stale);
      // Written first, so that an interrupted run can be resumed from it.
      WriteFileAtomic(dir / "config.resolved.yaml", config::EmitYaml(rc.resolved));
    } catch (...) {
      DiscardOutputDir(out);  // a folder with nothing to resume from
      throw;
    }
  }
  InstallInterruptHandlers();
  if (args.checkpoint_every > 0)
    options.write_checkpoint = [path = dir / "checkpoint.json"](const std::string& text) {
      WriteFileAtomic(path, text);
    };
  Progress progress(args.quiet || !mpi.root(), setup.options().max_evaluations, "tune");
  options.on_progress = [&progress](int64_t evaluations, double best) {
    progress.Update(evaluations, best);
  };
  jobs::TuneReport report;
  try {
    report = jobs::RunTuning(setup, options, mpi);
  } catch (const config::ConfigError&) {
    // A refusal (exit 2) that only the run could find: leave nothing behind.
    DiscardOutputDir(out);
    throw;
  } catch (const std::invalid_argument&) {
    DiscardOutputDir(out);
    throw;
  }
  progress.Finish();
  if (!mpi.root()) return 0;  // it evaluated rank 0's batches; rank 0 reports
  WriteTuneFiles(dir, RenderTuneReport(report));
  PrintTuneSummary(report, std::cout);
  std::cout << "\nresults in " << dir.string() << "/\n";
  if (report.interrupted) {
    std::cout << "interrupted: the best so far is in result.json"
              << (args.checkpoint_every > 0
                      ? "; continue with: quadtune tune --resume " + dir.string()
                      : "")
              << "\n";
    return InterruptExitCode();
  }
  return 0;
}

}  // namespace quadtune::cli
