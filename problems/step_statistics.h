// StepStatistics: what the controller metrics read of a run
// (problems/controller_metrics.h), accumulated step by step as the
// simulator takes them.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "quadtune/core/simulator.h"

namespace quadtune {

// What the controller sections of a run's metrics (MeasureRoac, MeasureGac)
// read of a run, accumulated from every simulation step's row as the
// simulator takes it (StepObserver), so that every metric is a property of
// the run and identical whatever simulation.record_every is (0 included).
//
// Samples are the rows at each step start t_k = k dt and, when the run
// reaches the horizon, at the final time (StepObserver). Two kinds of
// statistic:
//  - per column, over every sample: first, last, min and max;
//  - windowed quantities q(t, row), over the samples whose step starts in
//    the half-open window [start, end) (t_k >= start and t_k < end, to 1e-6
//    of a step): Rms = sqrt(sum_k q(t_k)^2 dt / (N dt)), the root of the
//    time average of q^2 with each step's start value held over the step
//    (the left-endpoint rule, the convention of the disturbance and the
//    parameter schedules, where a change at t belongs to what follows t),
//    and MaxAbs = max_k |q(t_k)|. The final sample at the horizon is not a
//    step and never in a window; a run that diverges inside the window
//    averages over the steps it took there.
class StepStatistics : public StepObserver {
 public:
  using Quantity = std::function<double(double t, std::span<const double> values)>;

  void SetWindow(double start, double end);
  // A windowed quantity of the named columns (values in that order); its id
  // for Rms and MaxAbs. A quantity whose columns the run lacks stays empty.
  int AddWindowed(std::vector<std::string> columns, Quantity q);

  void Begin(const std::vector<std::string>& columns, double time_step) override;
  void Row(long k, const std::vector<double>& row) override;

  struct Summary {
    double first = 0.0, last = 0.0, min = 0.0, max = 0.0;
  };
  // Over every sample; false when the column does not exist or nothing was
  // sampled.
  bool Find(const std::string& column, Summary* out) const;
  long samples() const { return samples_; }
  // Samples in the window, and the windowed statistics (NaN when none).
  long window_samples() const { return window_samples_; }
  double Rms(int id) const;
  double MaxAbs(int id) const;

 private:
  struct Windowed {
    std::vector<std::string> columns;
    Quantity q;
    std::vector<int> index;  // resolved at Begin; empty when a column is missing
    double sum_squares = 0.0, max_abs = 0.0;
  };
  double start_ = 0.0, end_ = 0.0, time_step_ = 0.0;
  long first_step_ = 0, end_step_ = 0;  // window as step indices [first_step_, end_step_)
  std::vector<std::string> columns_;
  std::vector<Summary> summaries_;
  std::vector<Windowed> windowed_;
  std::vector<double> values_;
  long samples_ = 0, window_samples_ = 0;
  int t_column_ = -1;
};

}  // namespace quadtune
