#include "cli/commands/sweep.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/interrupt.h"
#include "cli/io/output.h"
#include "cli/io/progress.h"
#include "cli/io/sweep_report.h"
#include "cli/io/tune_report.h"
#include "cli/mpi/context.h"
#include "quadtune/config/run_config.h"
#include "quadtune/config/sweep_spec.h"
#include "quadtune/jobs/sweep.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

nlohmann::ordered_json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::ordered_json::parse(in);
}

// Point i's folder, relative to the sweep's: points/NNN.
fs::path PointFolder(size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "%03zu", i);
  return fs::path("points") / name;
}

// Every file a sweep of `points` points writes under its folder, for the
// checks before the work (CheckOutputDir): its own and its last point's,
// whose folder name is the longest.
std::vector<fs::path> SweepFileNames(size_t points) {
  std::vector<fs::path> names = {"sweep.json", "table.csv", "table.md", "table.json"};
  const fs::path last = PointFolder(points == 0 ? 0 : points - 1);
  for (const char* f : {"history.csv", "gains.csv", "config.resolved.yaml", "result.json"})
    names.push_back(last / f);
  return names;
}

// The flags' share of the sweep's options: threads, lanes (named "--lanes"
// in messages), early stopping, and the process's signals as interrupts.
jobs::SweepOptions SweepOptionsFor(const SweepArgs& args) {
  jobs::SweepOptions o;
  o.threads = args.threads;
  o.lanes = args.lanes;
  o.lanes_label = "--lanes";
  o.early_stop = args.early_stop;
  o.interrupt = [] { return InterruptRequested(); };
  return o;
}

}  // namespace

int RunSweep(const SweepArgs& args) {
  // Under mpirun, rank 0 owns DIR (it alone reads and writes there) and hands
  // out the unfinished points; the other ranks run them (jobs/work_queue.h).
  const MpiContext& mpi = MpiContext::World();
  fs::path dir;
  // Rank 0's claim on DIR (one writer per folder), held to the end.
  OutputDir out;
  // What every rank loads: the same path string (so that results name the
  // same files) and overrides.
  nlohmann::ordered_json load;
  if (mpi.root()) {
    if (!args.resume.empty()) {
      dir = args.resume;
      if (!fs::exists(dir / "sweep.json"))
        throw config::ConfigError("--resume '" + args.resume +
                                  "': not a sweep folder (no sweep.json)");
      out.lock = ClaimOutputDir(dir, "sweep", "--resume");
      try {
        load = ReadJson(dir / "sweep.json");
        if (!load.is_object() || !load.contains("config") || !load["config"].is_string() ||
            !load.contains("overrides") || !load["overrides"].is_array())
          throw std::runtime_error("expected {config: PATH, overrides: [...]}");
        for (const auto& o : load["overrides"])
          if (!o.is_string()) throw std::runtime_error("overrides: expected strings");
      } catch (const std::exception& e) {
        throw config::ConfigError("--resume '" + args.resume +
                                  "': " + (dir / "sweep.json").string() + ": " + e.what());
      }
    } else {
      load = {{"config", args.config}, {"overrides", args.overrides}};
    }
  }
  load = nlohmann::ordered_json::parse(mpi.Broadcast(load.dump()));
  const config::SweepSpec sweep = config::LoadSweepSpec(
      load["config"].get<std::string>(), load["overrides"].get<std::vector<std::string>>());
  jobs::SweepOptions options = SweepOptionsFor(args);
  // Every point's tuning checks (budget, lanes, ...) before the folder
  // exists: a refusal of point 7 must not leave six points behind.
  jobs::CheckSweep(sweep, options);
  if (mpi.root() && !args.resume.empty())
    CheckOutputNames(dir, SweepFileNames(sweep.NumPoints()), "--resume");
  if (mpi.root() && args.resume.empty()) {
    out = PrepareOutputDir(args.out, args.force, "sweep", SweepFileNames(sweep.NumPoints()));
    dir = out.path;
    // A new sweep (not --resume) into a used folder (--force) starts over:
    // points left there by another sweep were made with another config and
    // must not be taken as this one's.
    fs::remove_all(dir / "points");
    fs::remove(dir / "table.json");  // written last: it marks this sweep's complete folder
    WriteFileAtomic(dir / "sweep.json",
                    nlohmann::ordered_json{{"config", fs::absolute(args.config).string()},
                                           {"overrides", args.overrides}}
                            .dump(2) +
                        "\n");
  }
  InstallInterruptHandlers();
  const size_t n = sweep.NumPoints();
  auto point_dir = [&](size_t i) { return dir / PointFolder(i); };
  // The points an earlier run left here (--resume; a new sweep removed them).
  options.finished.resize(n);
  for (size_t i = 0; i < n && mpi.root(); ++i)
    if (fs::exists(point_dir(i) / "result.json"))
      options.finished[i] = ReadJson(point_dir(i) / "result.json");
  // One progress line per rank would interleave.
  options.progress = TuningProgressLine(args.quiet || mpi.size() > 1);
  options.on_point_started = [&](size_t i, int rank) {
    if (args.quiet) return;
    std::cerr << "sweep: point " << i + 1 << "/" << n;
    if (mpi.size() > 1) std::cerr << " on rank " << rank;
    std::cerr << "\n";
  };
  // Rendered where the point ran, written by rank 0; result.json last: a
  // point folder that has one is complete.
  options.render_point = [](size_t, const jobs::TuneReport& report) {
    const TuneFiles f = RenderTuneReport(report);
    return jobs::SweepPointFiles{{"history.csv", f.history_csv},
                                 {"gains.csv", f.gains_csv},
                                 {"config.resolved.yaml", f.resolved_yaml},
                                 {"result.json", f.json.dump(2) + "\n"}};
  };
  options.write_point = [&](size_t i, const jobs::SweepPointFiles& files) {
    const fs::path pd = point_dir(i);
    fs::create_directories(pd);
    for (const auto& [name, contents] : files) WriteFileAtomic(pd / name, contents);
  };
  const jobs::SweepReport report = jobs::RunSweepPoints(sweep, options, mpi);
  if (!mpi.root()) return 0;  // it ran rank 0's points; rank 0 reports
  WriteSweepFiles(dir, RenderSweepReport(report));
  PrintSweepSummary(report, std::cout);
  std::cout << "\nresults in " << dir.string() << "/\n";
  if (report.interrupted) {
    std::cout << "interrupted after " << report.points.size() << " of " << report.num_points
              << " points; finish with: quadtune sweep --resume " << dir.string() << "\n";
    return InterruptExitCode();
  }
  return 0;
}

}  // namespace quadtune::cli
