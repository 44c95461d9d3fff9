// A run's metrics as a typed value (RunMetrics), and the metrics every run
// has: the simulation's (MeasureSimulation) and the cost's (MeasureCost).
// The controllers' own sections are problems/controller_metrics.h.
// metrics.json is this value written as JSON (cli/io/metrics_json.h); a
// tuning problem reads one number of it by its dotted key, with no JSON.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadtune/core/cost.h"
#include "quadtune/core/simulation_options.h"

namespace quadtune {

// An ordered tree of named values: a record (its keys in the order they were
// first set), a list, or a leaf: null, a bool, an integer (a count), a
// number or a text.
//
// A number that is NaN or infinite is a quantity that does not exist (the
// settling time of an output that never settled, the minimum over no
// sample): JSON writes it null, and Number() answers nullopt for it, never a
// value that would read as a measurement.
//
// A value is addressed by its dotted key, the record keys and list indices
// from the root: "overshoot_pct.z", "lyapunov.margin",
// "min_constraint_angle_deg.0". A key that holds a '.' cannot be addressed;
// no key of metrics.json holds one.
class RunMetrics {
 public:
  enum class Kind { kNull, kBool, kInteger, kNumber, kText, kList, kRecord };

  // Null: a value that does not exist.
  RunMetrics() = default;
  // Named constructors, not overloads, so that a literal cannot pick the
  // wrong kind (a const char* would convert to bool).
  static RunMetrics OfBool(bool value);
  static RunMetrics OfInteger(std::int64_t value);
  static RunMetrics OfNumber(double value);
  static RunMetrics OfText(std::string value);
  static RunMetrics OfNumbers(const std::vector<double>& values);  // a list of numbers
  static RunMetrics OfTexts(const std::vector<std::string>& values);
  static RunMetrics List();    // empty
  static RunMetrics Record();  // empty

  // Records: sets `key` to `value` and returns *this. A key already present
  // keeps its place and takes the new value (as a JSON object's keys do).
  // Throws std::logic_error (QUADTUNE_DEMAND) unless this is a record.
  RunMetrics& Set(std::string_view key, RunMetrics value);
  // Sets each of `other`'s keys in turn (both records): how metrics.json
  // merges its sections, so a later section's key replaces an earlier one's
  // value in place.
  void Update(const RunMetrics& other);
  // Lists: appends `value`. Throws std::logic_error unless this is a list.
  RunMetrics& Append(RunMetrics value);

  Kind kind() const { return kind_; }
  // The leaf's value; throw std::logic_error for another kind.
  bool bool_value() const;
  std::int64_t integer_value() const;
  double number_value() const;
  const std::string& text_value() const;
  // A list's or a record's entries, in order (0 for a leaf), their values
  // and, for a record, their keys.
  size_t size() const { return values_.size(); }
  const RunMetrics& value(size_t i) const { return values_.at(i); }
  const std::string& key(size_t i) const { return keys_.at(i); }

  // The value at `dotted_key` ("" is this value), or nullptr when there is
  // none: a missing key, an index past a list's end or not a number, or a
  // path through a leaf.
  const RunMetrics* Find(std::string_view dotted_key) const;
  // The number at `dotted_key`: a number, or an integer as a double.
  // nullopt when the key is absent, its value is null, a bool, a text, a
  // list or a record, or a number that does not exist (NaN or infinite).
  std::optional<double> Number(std::string_view dotted_key) const;
  // The bool at `dotted_key`; nullopt when there is none or it is not a bool.
  std::optional<bool> Bool(std::string_view dotted_key) const;

 private:
  const RunMetrics* Child(std::string_view name) const;

  Kind kind_ = Kind::kNull;
  bool bool_ = false;
  std::int64_t integer_ = 0;
  double number_ = 0.0;
  std::string text_;
  std::vector<std::string> keys_;  // a record's, one per value
  std::vector<RunMetrics> values_;
};

// diverged, divergence_time_s, divergence_reason (null unless diverged),
// steps, final_time_s, horizon_s, rhs_evaluations, wall_time_s,
// peak_rotor_speed, integrals (by integral name); and by output name:
// settled, settling_time_s (null when unsettled), overshoot_pct,
// rise_time_s.
RunMetrics MeasureSimulation(const SimulationResult& result);

// The response of one column of a recorded trajectory by metrics.json's
// definitions: the simulator's own tracker (core/response.h), fed the
// column's rows in order against the last row's value of
// `reference_column` (the reference at the horizon, unless the run stopped
// before it), so the band is max(band.relative * |step|,
// band.absolute_floor), the band entry is interpolated between samples and
// the overshoot is the largest sample past the reference. A trajectory
// recorded at every step (record_every 1) holds exactly the samples the
// simulator's trackers take, so for one of the controller's outputs, with
// its band, this is MeasureSimulation's settling_time_s and overshoot_pct
// bit for bit; it also measures a column that is not an output (compare
// measures z, phi, theta and psi of every controller). No rows, no "t"
// column, or an index outside the columns: a tracker that saw nothing (not
// settled, overshoot 0).
ResponseTracker MeasureTrajectoryResponse(const Trajectory& trajectory, int column,
                                          int reference_column, const SettlingBand& band);

// cost_kind, J, SIVCL, SST, SLRS, and by output name: settled,
// settling_time_s (as charged: T + penalty when unsettled), overshoot_pct,
// rise_time_s, iae, ise, itae; then sivcl_per_rotor, slrs_per_input (lists),
// peak_rotor_speed, saturation_fraction.
RunMetrics MeasureCost(const CostBreakdown& cost);

}  // namespace quadtune
