#include "cli/commands/sweep.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

#include "cli/commands/tune.h"
#include "cli/interrupt.h"
#include "cli/io/output.h"
#include "cli/io/sweep_report.h"
#include "cli/io/tune_report.h"
#include "cli/mpi/context.h"
#include "quadtune/config/run_config.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/jobs/work_queue.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;

double StdDev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / (v.size() - 1));  // sample standard deviation
}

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

// The point's best value of `gain`; NaN when it has none.
double GainOf(const SweepPointReport& p, const std::string& gain) {
  for (const auto& g : p.gains)
    if (g.first == gain) return g.second;
  return NAN;
}

}  // namespace

SweepPointReport SweepPointFromResult(const config::SweepSpec& sweep, size_t index,
                                      const nlohmann::ordered_json& result) {
  // A missing value is null in result.json (JsonNumber): NaN here.
  auto number = [](const nlohmann::ordered_json& v) { return v.is_null() ? NAN : v.get<double>(); };
  SweepPointReport p;
  p.point = static_cast<int>(index);
  const std::vector<size_t> idx = sweep.PointIndices(index);
  for (size_t a = 0; a < sweep.axes.size(); ++a)
    p.axes.push_back(config::RenderFlow(sweep.axes[a].values[idx[a]]));
  p.optimizer = result["optimizer"].get<std::string>();
  p.seed = result["seed"].get<uint64_t>();
  const nlohmann::ordered_json& best = result["best"];
  for (const auto& g : best["gains"].items()) p.gains.emplace_back(g.key(), number(g.value()));
  if (best.contains("at_bound")) {
    p.at_bound.emplace();
    for (const auto& g : best["at_bound"].items())
      p.at_bound->emplace_back(g.key(), g.value().is_string() ? g.value().get<std::string>() : "");
  }
  p.J = number(best["J"]);
  p.SIVCL = number(best["SIVCL"]);
  p.SST = number(best["SST"]);
  p.SLRS = number(best["SLRS"]);
  p.evaluations = result["evaluations"].get<int64_t>();
  p.wall_time_s = result["wall_time_s"].get<double>();
  p.status = result["status"].get<std::string>();
  return p;
}

SweepReport MakeSweepReport(const config::SweepSpec& s, std::vector<SweepPointReport> points) {
  SweepReport report;
  report.source = s.source;
  report.base = s.base;
  for (const config::SweepAxis& a : s.axes) report.axis_labels.push_back(a.label);
  report.num_points = s.NumPoints();
  std::vector<std::string>& gains = report.gains;
  for (const SweepPointReport& p : points)
    for (const auto& g : p.gains)
      if (std::find(gains.begin(), gains.end(), g.first) == gains.end()) gains.push_back(g.first);

  // Aggregates over the seed axis: group by every other axis value.
  int seed_axis = -1;
  for (size_t a = 0; a < s.axes.size(); ++a)
    if (s.axes[a].key == "tuning.seed") seed_axis = static_cast<int>(a);
  std::vector<std::string> group_keys;
  std::map<std::string, std::vector<const SweepPointReport*>> groups;
  for (const SweepPointReport& p : points) {
    std::string key;
    for (size_t a = 0; a < s.axes.size(); ++a)
      if (static_cast<int>(a) != seed_axis) key += p.axes[a] + " / ";
    key += p.optimizer;
    if (!groups.count(key)) group_keys.push_back(key);
    groups[key].push_back(&p);
  }
  std::vector<std::string> quantities = {"J"};
  quantities.insert(quantities.end(), gains.begin(), gains.end());
  for (const std::string& key : group_keys) {
    const auto& members = groups[key];
    SweepAggregate g;
    g.group = key;
    g.runs = members.size();
    for (const std::string& q : quantities) {
      std::vector<double> v;
      for (const SweepPointReport* p : members) {
        const double x = q == "J" ? p->J : GainOf(*p, q);
        if (std::isfinite(x)) v.push_back(x);
      }
      if (v.empty()) {  // no run of the group has one
        g.quantities.emplace_back(q, std::nullopt);
        continue;
      }
      SweepStatistics st;
      st.median = jobs::Median(v), st.min = *std::min_element(v.begin(), v.end()),
      st.max = *std::max_element(v.begin(), v.end()), st.std = StdDev(v);
      g.quantities.emplace_back(q, st);
    }
    report.aggregates.push_back(std::move(g));
  }
  report.points = std::move(points);
  return report;
}

SweepReport RunSweepPoints(const config::SweepSpec& sweep, const SweepArgs& args,
                           const fs::path& dir, const MpiContext& mpi) {
  const size_t n = sweep.NumPoints();
  auto point_dir = [&](size_t i) { return dir / PointFolder(i); };
  // A finished point (its result.json says so) is not run again.
  std::vector<nlohmann::ordered_json> results(n);
  std::vector<size_t> unfinished;
  for (size_t i = 0; i < n && mpi.root(); ++i) {
    if (fs::exists(point_dir(i) / "result.json")) {
      results[i] = ReadJson(point_dir(i) / "result.json");
      if (results[i].value("status", "") == "interrupted") results[i] = nullptr;
    }
    if (results[i].is_null()) unfinished.push_back(i);
  }
  bool interrupted = false;
  jobs::WorkQueueCallbacks queue;
  TuneArgs targs;
  targs.quiet = args.quiet || mpi.size() > 1;  // one progress line per rank would interleave
  targs.lanes = args.lanes;
  targs.early_stop = args.early_stop;
  queue.work = [&](size_t i) {
    const jobs::TuneReport report =
        RunTuningCommand(config::LoadSweepPoint(sweep, i, args.threads), targs);
    const TuneFiles out = RenderTuneReport(report);
    return nlohmann::ordered_json{{"result", out.json},
                                  {"history_csv", out.history_csv},
                                  {"gains_csv", out.gains_csv},
                                  {"resolved_yaml", out.resolved_yaml},
                                  {"interrupted", report.interrupted}}
        .dump();
  };
  queue.dispatched = [&](size_t i, int rank) {
    if (args.quiet) return;
    std::cerr << "sweep: point " << i + 1 << "/" << n;
    if (mpi.size() > 1) std::cerr << " on rank " << rank;
    std::cerr << "\n";
  };
  queue.done = [&](size_t i, const std::string& bytes) {
    const nlohmann::ordered_json out = nlohmann::ordered_json::parse(bytes);
    const fs::path pd = point_dir(i);
    fs::create_directories(pd);
    WriteFileAtomic(pd / "history.csv", out["history_csv"].get<std::string>());
    WriteFileAtomic(pd / "gains.csv", out["gains_csv"].get<std::string>());
    WriteFileAtomic(pd / "config.resolved.yaml", out["resolved_yaml"].get<std::string>());
    WriteFileAtomic(pd / "result.json", out["result"].dump(2) + "\n");
    results[i] = out["result"];
    interrupted = interrupted || out["interrupted"].get<bool>() || InterruptRequested();
    return !interrupted;
  };
  jobs::RunWorkQueue(mpi, unfinished, queue);
  if (!mpi.root()) return {};

  std::vector<SweepPointReport> points;
  for (size_t i = 0; i < n; ++i) {
    if (results[i].is_null()) continue;  // not run: the sweep was interrupted
    points.push_back(SweepPointFromResult(sweep, i, results[i]));
  }
  SweepReport report = MakeSweepReport(sweep, std::move(points));
  report.interrupted = interrupted;
  return report;
}

int RunSweep(const SweepArgs& args) {
  // Under mpirun, rank 0 owns DIR (it alone reads and writes there) and hands
  // out the unfinished points; the other ranks run them (cli/mpi/work_queue.h).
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
  {
    // Every point's tuning checks (budget, lanes, ...) before the folder
    // exists: a refusal of point 7 must not leave six points behind.
    TuneArgs checks;
    checks.lanes = args.lanes;
    for (size_t i = 0; i < sweep.NumPoints(); ++i) {
      try {
        CheckTuning(config::LoadSweepPoint(sweep, i, args.threads), checks);
      } catch (const config::ConfigError& e) {
        throw config::ConfigError("sweep point " + std::to_string(i) + ": " + e.what());
      }
    }
  }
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
  const SweepReport report = RunSweepPoints(sweep, args, dir, mpi);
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
