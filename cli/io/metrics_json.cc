#include "cli/io/metrics_json.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cli/io/numbers.h"

namespace quadtune::cli {

void StepStatistics::SetWindow(double start, double end) {
  start_ = start;
  end_ = end;
}

int StepStatistics::AddWindowed(std::vector<std::string> columns, Quantity q) {
  windowed_.push_back({std::move(columns), std::move(q), {}, 0.0, 0.0});
  return static_cast<int>(windowed_.size()) - 1;
}

void StepStatistics::Begin(const std::vector<std::string>& columns, double time_step) {
  columns_ = columns;
  time_step_ = time_step;
  summaries_.assign(columns.size(), Summary{});
  samples_ = window_samples_ = 0;
  const auto it = std::find(columns.begin(), columns.end(), "t");
  t_column_ = it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  // Step k starts at k dt: the window's steps, with a millionth of a step
  // for rounding in start / dt.
  first_step_ = static_cast<long>(std::ceil(start_ / time_step - 1e-6));
  end_step_ = static_cast<long>(std::ceil(end_ / time_step - 1e-6));
  for (Windowed& w : windowed_) {
    w.index.clear();
    w.sum_squares = w.max_abs = 0.0;
    for (const std::string& c : w.columns) {
      const auto at = std::find(columns.begin(), columns.end(), c);
      if (at == columns.end()) {
        w.index.clear();
        break;
      }
      w.index.push_back(static_cast<int>(at - columns.begin()));
    }
  }
}

void StepStatistics::Row(long k, const std::vector<double>& row) {
  for (size_t i = 0; i < row.size() && i < summaries_.size(); ++i) {
    Summary& s = summaries_[i];
    if (samples_ == 0) {
      s = {row[i], row[i], row[i], row[i]};
    } else {
      s.last = row[i];
      s.min = std::fmin(s.min, row[i]);
      s.max = std::fmax(s.max, row[i]);
    }
  }
  ++samples_;
  if (k < first_step_ || k >= end_step_) return;
  ++window_samples_;
  const double t = t_column_ >= 0 ? row[t_column_] : k * time_step_;
  for (Windowed& w : windowed_) {
    if (w.index.empty()) continue;
    values_.resize(w.index.size());
    for (size_t i = 0; i < w.index.size(); ++i) values_[i] = row[w.index[i]];
    const double q = w.q(t, values_);
    w.sum_squares += q * q;
    w.max_abs = std::fmax(w.max_abs, std::fabs(q));
  }
}

bool StepStatistics::Find(const std::string& column, Summary* out) const {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  if (it == columns_.end() || samples_ == 0) return false;
  *out = summaries_[it - columns_.begin()];
  return true;
}

double StepStatistics::Rms(int id) const {
  const Windowed& w = windowed_.at(id);
  if (w.index.empty() || window_samples_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // sum q_k^2 dt / (N dt): the dt cancel.
  return std::sqrt(w.sum_squares / static_cast<double>(window_samples_));
}

double StepStatistics::MaxAbs(int id) const {
  const Windowed& w = windowed_.at(id);
  if (w.index.empty() || window_samples_ == 0) return std::numeric_limits<double>::quiet_NaN();
  return w.max_abs;
}

nlohmann::ordered_json SimulationMetrics(const SimulationResult& r) {
  nlohmann::ordered_json j;
  j["diverged"] = r.diverged;
  j["divergence_time_s"] =
      r.diverged ? JsonNumber(r.divergence_time) : nlohmann::ordered_json(nullptr);
  j["divergence_reason"] =
      r.diverged ? nlohmann::ordered_json(r.divergence_reason) : nlohmann::ordered_json(nullptr);
  j["steps"] = r.steps;
  j["final_time_s"] = JsonNumber(r.final_time);
  j["horizon_s"] = JsonNumber(r.horizon);
  j["rhs_evaluations"] = r.rhs_evaluations;
  j["wall_time_s"] = JsonNumber(r.wall_time_s);
  j["peak_rotor_speed"] = JsonNumber(r.peak_rotor_speed);
  nlohmann::ordered_json integrals = nlohmann::ordered_json::object();
  for (size_t i = 0; i < r.integral_names.size(); ++i)
    integrals[r.integral_names[i]] = JsonNumber(r.integrals[i]);
  j["integrals"] = integrals;
  nlohmann::ordered_json settling = nlohmann::ordered_json::object(), settled = settling,
                         overshoot = settling, rise = settling;
  for (size_t k = 0; k < r.output_names.size(); ++k) {
    const ResponseTracker& t = r.responses[k];
    const std::string& n = r.output_names[k];
    settled[n] = t.settling().settled();
    settling[n] = t.settling().settled() ? JsonNumber(t.settling().settling_time())
                                         : nlohmann::ordered_json(nullptr);
    overshoot[n] = JsonNumber(t.overshoot_percent());
    rise[n] = JsonNumber(t.rise_time(r.final_time));
  }
  j["settled"] = settled;
  j["settling_time_s"] = settling;
  j["overshoot_pct"] = overshoot;
  j["rise_time_s"] = rise;
  return j;
}

nlohmann::ordered_json CostMetrics(const CostBreakdown& c) {
  nlohmann::ordered_json j;
  j["cost_kind"] = ToString(c.kind);
  j["J"] = JsonNumber(c.J);
  j["SIVCL"] = JsonNumber(c.SIVCL);
  j["SST"] = JsonNumber(c.SST);
  j["SLRS"] = JsonNumber(c.SLRS);
  auto by_output = [&](const std::vector<double>& v) {
    nlohmann::ordered_json m = nlohmann::ordered_json::object();
    for (size_t k = 0; k < c.output_names.size(); ++k) m[c.output_names[k]] = JsonNumber(v[k]);
    return m;
  };
  nlohmann::ordered_json settled = nlohmann::ordered_json::object();
  for (size_t k = 0; k < c.output_names.size(); ++k)
    settled[c.output_names[k]] = static_cast<bool>(c.settled[k]);
  j["settled"] = settled;
  j["settling_time_s"] = by_output(c.settling_time_s);
  j["overshoot_pct"] = by_output(c.overshoot_pct);
  j["rise_time_s"] = by_output(c.rise_time_s);
  j["iae"] = by_output(c.iae);
  j["ise"] = by_output(c.ise);
  j["itae"] = by_output(c.itae);
  j["sivcl_per_rotor"] = c.sivcl_per_rotor;
  j["slrs_per_input"] = c.slrs_per_input;
  j["peak_rotor_speed"] = JsonNumber(c.peak_rotor_speed);
  j["saturation_fraction"] = JsonNumber(c.saturation_fraction);
  return j;
}

}  // namespace quadtune::cli
