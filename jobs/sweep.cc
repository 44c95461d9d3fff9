#include "quadtune/jobs/sweep.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "quadtune/config/run_config.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/jobs/tune_result.h"
#include "quadtune/jobs/work_queue.h"

namespace quadtune::jobs {
namespace {

double StdDev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / (v.size() - 1));  // sample standard deviation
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
      st.median = Median(v), st.min = *std::min_element(v.begin(), v.end()),
      st.max = *std::max_element(v.begin(), v.end()), st.std = StdDev(v);
      g.quantities.emplace_back(q, st);
    }
    report.aggregates.push_back(std::move(g));
  }
  report.points = std::move(points);
  return report;
}

void CheckSweep(const config::SweepSpec& sweep, const SweepOptions& options) {
  const TuneOptions tune = options.EachTuning();
  for (size_t i = 0; i < sweep.NumPoints(); ++i) {
    try {
      ValidateTuning(TuningSetup(config::LoadSweepPoint(sweep, i, options.threads), tune.setup),
                     tune);
    } catch (const config::ConfigError& e) {
      throw config::ConfigError("sweep point " + std::to_string(i) + ": " + e.what());
    }
  }
}

SweepReport RunSweepPoints(const config::SweepSpec& sweep, const SweepOptions& options,
                           const Ranks& ranks) {
  const size_t n = sweep.NumPoints();
  // A finished point (its result.json says so) is not run again.
  std::vector<nlohmann::ordered_json> results(n);
  std::vector<size_t> unfinished;
  for (size_t i = 0; i < n && ranks.root(); ++i) {
    if (i < options.finished.size() && !options.finished[i].is_null()) {
      results[i] = options.finished[i];
      if (results[i].value("status", "") == "interrupted") results[i] = nullptr;
    }
    if (results[i].is_null()) unfinished.push_back(i);
  }
  bool interrupted = false;
  const TuneOptions tune = options.EachTuning();
  WorkQueueCallbacks queue;
  // A point's result travels as bytes: its result.json (the report's
  // record), the caller's files and whether the tuning was interrupted.
  queue.work = [&](size_t i) {
    const TuneReport report = RunTuningWithProgress(
        config::LoadSweepPoint(sweep, i, options.threads), tune, options.progress);
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    if (options.render_point)
      for (const auto& [name, contents] : options.render_point(i, report))
        files.push_back({name, contents});
    return nlohmann::ordered_json{
        {"result", TuneResultJson(report)}, {"files", files}, {"interrupted", report.interrupted}}
        .dump();
  };
  queue.dispatched = [&](size_t i, int rank) {
    if (options.on_point_started) options.on_point_started(i, rank);
  };
  queue.done = [&](size_t i, const std::string& bytes) {
    const nlohmann::ordered_json out = nlohmann::ordered_json::parse(bytes);
    if (options.write_point) {
      SweepPointFiles files;
      for (const auto& f : out["files"])
        files.emplace_back(f[0].get<std::string>(), f[1].get<std::string>());
      options.write_point(i, files);
    }
    results[i] = out["result"];
    interrupted =
        interrupted || out["interrupted"].get<bool>() || (options.interrupt && options.interrupt());
    return !interrupted;
  };
  RunWorkQueue(ranks, unfinished, queue);
  if (!ranks.root()) return {};

  std::vector<SweepPointReport> points;
  for (size_t i = 0; i < n; ++i) {
    if (results[i].is_null()) continue;  // not run: the sweep was interrupted
    points.push_back(SweepPointFromResult(sweep, i, results[i]));
  }
  SweepReport report = MakeSweepReport(sweep, std::move(points));
  report.interrupted = interrupted;
  return report;
}

}  // namespace quadtune::jobs
