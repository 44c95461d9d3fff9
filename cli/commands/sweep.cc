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
#include "cli/io/numbers.h"
#include "cli/io/output.h"
#include "cli/io/table.h"
#include "cli/io/tune_report.h"
#include "cli/mpi/context.h"
#include "cli/mpi/work_queue.h"
#include "config/run_config.h"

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

}  // namespace

SweepTables MakeSweepTables(const config::SweepSpec& s,
                            const std::vector<nlohmann::ordered_json>& rows) {
  SweepTables t;
  std::vector<std::string> gains;
  for (const auto& r : rows)
    for (const auto& [name, v] : r["gains"].items())
      if (std::find(gains.begin(), gains.end(), name) == gains.end()) gains.push_back(name);
  std::vector<std::string> columns = {"point"};
  for (const config::SweepAxis& a : s.axes) columns.push_back(a.label);
  for (const char* c : {"optimizer", "seed"})
    if (std::none_of(s.axes.begin(), s.axes.end(),
                     [&](const config::SweepAxis& a) { return a.label == c; }))
      columns.push_back(c);
  for (const auto& g : gains) columns.push_back(g);
  columns.push_back("at_bound");  // the CSV's; the Markdown marks the gains instead
  for (const char* c : {"J", "SIVCL", "SST", "SLRS", "evaluations", "wall_time_s", "status"})
    columns.push_back(c);
  // A gain the box chose (result.json's best.at_bound): "*" after it in the
  // Markdown, named in the CSV's at_bound column ("Gamma1=lower;K_D=upper"),
  // which follows the gains (the last columns stay wall_time_s, status).
  auto at_bound = [](const nlohmann::ordered_json& r, const std::string& gain) -> std::string {
    if (!r.contains("at_bound") || !r["at_bound"].is_object() || !r["at_bound"].contains(gain))
      return "";
    const auto& v = r["at_bound"][gain];
    return v.is_string() ? v.get<std::string>() : "";
  };
  auto bound_cell = [&](const nlohmann::ordered_json& r) {
    std::string out;
    for (const auto& g : gains)
      if (const std::string side = at_bound(r, g); !side.empty())
        out += (out.empty() ? "" : ";") + g + "=" + side;
    return out;
  };
  // A row's cell in the CSV (every digit) or the Markdown (6 significant
  // digits, a flagged gain marked). No value (no feasible point, a diverged
  // run): empty in the CSV, n/a in Markdown, null in the JSON, as compare
  // writes them.
  bool any_at_bound = false;
  auto cell = [&](const nlohmann::ordered_json& r, const std::string& col,
                  bool markdown) -> Table::Cell {
    if (col == "at_bound") return bound_cell(r);
    if (col == "point") return Table::Count(r["point"].get<int>());
    for (size_t a = 0; a < s.axes.size(); ++a)
      if (col == s.axes[a].label) return r["axes"][a].get<std::string>();
    if (col == "optimizer" || col == "status") return r[col].get<std::string>();
    if (col == "seed" || col == "evaluations") return Table::Count(r[col].get<long>());
    const nlohmann::ordered_json& v = r["gains"].contains(col) ? r["gains"][col] : r[col];
    if (v.is_null()) return Table::Missing{};
    const double x = v.get<double>();
    if (!std::isfinite(x)) return Table::Missing{};
    const bool flagged = markdown && r["gains"].contains(col) && !at_bound(r, col).empty();
    any_at_bound = any_at_bound || flagged;
    if (flagged) return Significant(x) + "\\*";
    return x;
  };
  Table csv(columns);
  std::vector<std::string> md_columns;
  for (const auto& c : columns)
    if (c != "at_bound") md_columns.push_back(c);
  Table md_rows(md_columns);
  for (const auto& r : rows) {
    std::vector<Table::Cell> csv_row, md_row;
    for (const auto& c : columns) csv_row.push_back(cell(r, c, false));
    for (const auto& c : md_columns) md_row.push_back(cell(r, c, true));
    csv.AddRow(std::move(csv_row));
    md_rows.AddRow(std::move(md_row));
  }
  std::ostringstream md;
  md << md_rows.Markdown();
  if (any_at_bound)
    md << "\n\\* at a bound of its box (within 1 % of the box on its search scale): the box, not "
          "the cost, chose "
          "it; widen the box.\n";

  // Aggregates over the seed axis: group by every other axis value.
  int seed_axis = -1;
  for (size_t a = 0; a < s.axes.size(); ++a)
    if (s.axes[a].key == "tuning.seed") seed_axis = static_cast<int>(a);
  std::vector<std::string> group_keys;
  std::map<std::string, std::vector<const nlohmann::ordered_json*>> groups;
  for (const auto& r : rows) {
    std::string key;
    for (size_t a = 0; a < s.axes.size(); ++a)
      if (static_cast<int>(a) != seed_axis) key += r["axes"][a].get<std::string>() + " / ";
    key += r["optimizer"].get<std::string>();
    if (!groups.count(key)) group_keys.push_back(key);
    groups[key].push_back(&r);
  }
  nlohmann::ordered_json aggregates = nlohmann::ordered_json::array();
  std::vector<std::string> quantities = {"J"};
  quantities.insert(quantities.end(), gains.begin(), gains.end());
  std::vector<std::string> aggregate_columns = {"group", "runs"};
  aggregate_columns.insert(aggregate_columns.end(), quantities.begin(), quantities.end());
  Table aggregate_table(aggregate_columns);
  for (const std::string& key : group_keys) {
    const auto& members = groups[key];
    nlohmann::ordered_json g;
    g["group"] = key;
    g["runs"] = members.size();
    std::vector<Table::Cell> row = {key, Table::Count(static_cast<int64_t>(members.size()))};
    for (const std::string& q : quantities) {
      std::vector<double> v;
      for (const auto* r : members) {
        const auto& x = q == "J" ? (*r)["J"] : (*r)["gains"][q];
        if (x.is_number() && std::isfinite(x.get<double>())) v.push_back(x.get<double>());
      }
      if (v.empty()) {  // no run of the group has one: n/a keeps the columns aligned
        row.push_back(Table::Missing{});
        continue;
      }
      const double med = Median(v), lo = *std::min_element(v.begin(), v.end()),
                   hi = *std::max_element(v.begin(), v.end()), sd = StdDev(v);
      g[q] = {{"median", med}, {"min", lo}, {"max", hi}, {"std", sd}};
      row.push_back(Significant(med) + " [" + Significant(lo) + ", " + Significant(hi) + "] +- " +
                    Significant(sd));
    }
    aggregate_table.AddRow(std::move(row));
    aggregates.push_back(g);
  }
  md << "\nAggregates over seeds (median [min, max] +- standard deviation):\n\n"
     << aggregate_table.Markdown();
  t.csv = csv.Csv();
  t.md = "# Sweep " + s.source + "\n\n" + md.str();
  t.json["sweep"] = s.source;
  t.json["base"] = s.base;
  t.json["rows"] = rows;
  t.json["aggregates"] = aggregates;
  return t;
}

int RunSweep(const SweepArgs& args) {
  // Under mpirun, rank 0 owns DIR (it alone reads and writes there) and hands
  // out the unfinished points; the other ranks run them (cli/mpi/work_queue.h).
  const MpiContext& mpi = MpiContext::World();
  fs::path dir;
  // What every rank loads: the same path string (so that results name the
  // same files) and overrides.
  nlohmann::ordered_json load;
  if (mpi.root()) {
    if (!args.resume.empty()) {
      dir = args.resume;
      if (!fs::exists(dir / "sweep.json"))
        throw config::ConfigError("--resume '" + args.resume +
                                  "': not a sweep folder (no sweep.json)");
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
        ValidateTuning(config::LoadSweepPoint(sweep, i, args.threads), checks);
      } catch (const config::ConfigError& e) {
        throw config::ConfigError("sweep point " + std::to_string(i) + ": " + e.what());
      }
    }
  }
  if (mpi.root() && args.resume.empty()) {
    dir = PrepareOutputDir(args.out, args.force, "sweep");
    // A new sweep (not --resume) into a used folder (--force) starts over:
    // points left there by another sweep were made with another config and
    // must not be taken as this one's.
    fs::remove_all(dir / "points");
    WriteFileAtomic(dir / "sweep.json",
                    nlohmann::ordered_json{{"config", fs::absolute(args.config).string()},
                                           {"overrides", args.overrides}}
                            .dump(2) +
                        "\n");
  }
  InstallInterruptHandlers();
  const size_t n = sweep.NumPoints();
  auto point_dir = [&](size_t i) {
    char name[16];
    std::snprintf(name, sizeof name, "%03zu", i);
    return dir / "points" / name;
  };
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
  WorkQueueCallbacks queue;
  TuneArgs targs;
  targs.quiet = args.quiet || mpi.size() > 1;  // one progress line per rank would interleave
  targs.lanes = args.lanes;
  queue.work = [&](size_t i) {
    const TuneReport report = RunTuning(config::LoadSweepPoint(sweep, i, args.threads), targs);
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
  RunWorkQueue(mpi, unfinished, queue);
  if (!mpi.root()) return 0;

  std::vector<nlohmann::ordered_json> rows;
  for (size_t i = 0; i < n; ++i) {
    const nlohmann::ordered_json& result = results[i];
    if (result.is_null()) continue;  // not run: the sweep was interrupted
    const std::vector<size_t> idx = sweep.PointIndices(i);
    nlohmann::ordered_json row;
    row["point"] = static_cast<int>(i);
    nlohmann::ordered_json axes = nlohmann::ordered_json::array();
    for (size_t a = 0; a < sweep.axes.size(); ++a)
      axes.push_back(config::RenderFlow(sweep.axes[a].values[idx[a]]));
    row["axes"] = axes;
    row["optimizer"] = result["optimizer"];
    row["seed"] = result["seed"];
    row["gains"] = result["best"]["gains"];
    if (result["best"].contains("at_bound")) row["at_bound"] = result["best"]["at_bound"];
    for (const char* k : {"J", "SIVCL", "SST", "SLRS"}) row[k] = result["best"][k];
    row["evaluations"] = result["evaluations"];
    row["wall_time_s"] = result["wall_time_s"];
    row["status"] = result["status"];
    rows.push_back(row);
  }
  const SweepTables t = MakeSweepTables(sweep, rows);
  WriteFileAtomic(dir / "table.csv", t.csv);
  WriteFileAtomic(dir / "table.md", t.md);
  WriteFileAtomic(dir / "table.json", t.json.dump(2) + "\n");
  std::cout << t.md << "\nresults in " << dir.string() << "/\n";
  if (interrupted) {
    std::cout << "interrupted after " << rows.size() << " of " << n
              << " points; finish with: quadtune sweep --resume " << dir.string() << "\n";
    return InterruptExitCode();
  }
  return 0;
}

}  // namespace quadtune::cli
