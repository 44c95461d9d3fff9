#include "cli/commands/compare.h"

#include <filesystem>
#include <iostream>
#include <optional>
#include <variant>

#include "cli/interrupt.h"
#include "cli/io/compare_report.h"
#include "cli/io/output.h"
#include "cli/io/progress.h"
#include "cli/io/tune_report.h"
#include "quadtune/config/compare_spec.h"
#include "quadtune/jobs/compare.h"

namespace quadtune::cli {

namespace fs = std::filesystem;

int RunCompare(const CompareArgs& args) {
  // --out first: a compare config loads every controller's config (and
  // reads its gains_from files), and an unusable folder is known without them.
  CheckOutputDir(ResolveOutputDir(args.out, "compare"), args.force, jobs::CompareFileNames({}));
  config::CompareSpec spec = config::LoadCompareSpec(args.config, args.overrides);
  OutputDir out;  // the folder, what this run made of it, and its claim
  const bool controllers = std::holds_alternative<config::ControllerComparison>(spec.comparison);
  jobs::CompareOptions options;
  options.threads = args.threads;
  options.lanes = args.lanes;
  options.lanes_label = "--lanes";
  options.early_stop = args.early_stop;
  options.interrupt = [] { return InterruptRequested(); };
  options.progress = TuningProgressLine(args.quiet);
  options.on_run_started = [&](const std::string& name, double seed) {
    if (args.quiet) return;
    if (controllers)
      std::cerr << "compare: tuning " << name << " seed " << static_cast<long>(seed) << "\n";
    else
      std::cerr << "compare: " << name << " seed " << seed << "\n";
  };
  options.prepare = [&](const std::vector<fs::path>& files) {
    out = PrepareOutputDir(args.out, args.force, "compare", files);
    return out.path;
  };
  options.write_run = [controllers](const fs::path& folder, const jobs::TuneReport& report) {
    const TuneFiles files = RenderTuneReport(report);
    fs::create_directories(folder);
    WriteFileAtomic(folder / "history.csv", files.history_csv);
    if (controllers) WriteFileAtomic(folder / "gains.csv", files.gains_csv);
    WriteFileAtomic(folder / "result.json", files.json.dump(2) + "\n");  // last: run complete
  };
  InstallInterruptHandlers();
  jobs::CompareReport report;
  try {
    report = jobs::RunComparison(std::move(spec), options);
  } catch (const config::ConfigError&) {  // a refusal only a run could find: exit 2 leaves nothing
    DiscardOutputDir(out);
    throw;
  } catch (const std::invalid_argument&) {
    DiscardOutputDir(out);
    throw;
  }
  const fs::path& dir = out.path;
  WriteCompareFiles(dir, RenderCompareReport(report));
  PrintCompareSummary(report, std::cout);
  std::cout << "\nresults in " << dir.string() << "/\n";
  return InterruptRequested() ? InterruptExitCode() : 0;
}

}  // namespace quadtune::cli
