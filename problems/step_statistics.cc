#include "quadtune/problems/step_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quadtune {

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

}  // namespace quadtune
