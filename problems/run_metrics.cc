#include "quadtune/problems/run_metrics.h"

#include <charconv>
#include <cmath>
#include <utility>

#include "quadtune/core/check.h"

namespace quadtune {

RunMetrics RunMetrics::OfBool(bool value) {
  RunMetrics m;
  m.kind_ = Kind::kBool;
  m.bool_ = value;
  return m;
}

RunMetrics RunMetrics::OfInteger(std::int64_t value) {
  RunMetrics m;
  m.kind_ = Kind::kInteger;
  m.integer_ = value;
  return m;
}

RunMetrics RunMetrics::OfNumber(double value) {
  RunMetrics m;
  m.kind_ = Kind::kNumber;
  m.number_ = value;
  return m;
}

RunMetrics RunMetrics::OfText(std::string value) {
  RunMetrics m;
  m.kind_ = Kind::kText;
  m.text_ = std::move(value);
  return m;
}

RunMetrics RunMetrics::OfNumbers(const std::vector<double>& values) {
  RunMetrics m = List();
  for (double v : values) m.Append(OfNumber(v));
  return m;
}

RunMetrics RunMetrics::OfTexts(const std::vector<std::string>& values) {
  RunMetrics m = List();
  for (const std::string& v : values) m.Append(OfText(v));
  return m;
}

RunMetrics RunMetrics::List() {
  RunMetrics m;
  m.kind_ = Kind::kList;
  return m;
}

RunMetrics RunMetrics::Record() {
  RunMetrics m;
  m.kind_ = Kind::kRecord;
  return m;
}

RunMetrics& RunMetrics::Set(std::string_view key, RunMetrics value) {
  QUADTUNE_DEMAND(kind_ == Kind::kRecord, "RunMetrics::Set on a value that is not a record");
  for (size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) {
      values_[i] = std::move(value);
      return *this;
    }
  }
  keys_.emplace_back(key);
  values_.push_back(std::move(value));
  return *this;
}

void RunMetrics::Update(const RunMetrics& other) {
  QUADTUNE_DEMAND(other.kind_ == Kind::kRecord,
                  "RunMetrics::Update from a value that is not a record");
  for (size_t i = 0; i < other.keys_.size(); ++i) Set(other.keys_[i], other.values_[i]);
}

RunMetrics& RunMetrics::Append(RunMetrics value) {
  QUADTUNE_DEMAND(kind_ == Kind::kList, "RunMetrics::Append on a value that is not a list");
  values_.push_back(std::move(value));
  return *this;
}

bool RunMetrics::bool_value() const {
  QUADTUNE_DEMAND(kind_ == Kind::kBool, "RunMetrics::bool_value of another kind");
  return bool_;
}

std::int64_t RunMetrics::integer_value() const {
  QUADTUNE_DEMAND(kind_ == Kind::kInteger, "RunMetrics::integer_value of another kind");
  return integer_;
}

double RunMetrics::number_value() const {
  QUADTUNE_DEMAND(kind_ == Kind::kNumber, "RunMetrics::number_value of another kind");
  return number_;
}

const std::string& RunMetrics::text_value() const {
  QUADTUNE_DEMAND(kind_ == Kind::kText, "RunMetrics::text_value of another kind");
  return text_;
}

const RunMetrics* RunMetrics::Child(std::string_view name) const {
  if (kind_ == Kind::kRecord) {
    for (size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] == name) return &values_[i];
    return nullptr;
  }
  if (kind_ == Kind::kList) {
    size_t index = 0;
    const char* end = name.data() + name.size();
    const auto [ptr, error] = std::from_chars(name.data(), end, index);
    if (name.empty() || error != std::errc() || ptr != end || index >= values_.size())
      return nullptr;
    return &values_[index];
  }
  return nullptr;  // a leaf has no children
}

const RunMetrics* RunMetrics::Find(std::string_view dotted_key) const {
  const RunMetrics* at = this;
  while (at != nullptr && !dotted_key.empty()) {
    const size_t dot = dotted_key.find('.');
    at = at->Child(dotted_key.substr(0, dot));
    dotted_key = dot == std::string_view::npos ? std::string_view() : dotted_key.substr(dot + 1);
    // "a." names nothing: a trailing dot asks for an empty key.
    if (dot != std::string_view::npos && dotted_key.empty()) return nullptr;
  }
  return at;
}

std::optional<double> RunMetrics::Number(std::string_view dotted_key) const {
  const RunMetrics* m = Find(dotted_key);
  if (m == nullptr) return std::nullopt;
  if (m->kind_ == Kind::kInteger) return static_cast<double>(m->integer_);
  if (m->kind_ == Kind::kNumber && std::isfinite(m->number_)) return m->number_;
  return std::nullopt;
}

std::optional<bool> RunMetrics::Bool(std::string_view dotted_key) const {
  const RunMetrics* m = Find(dotted_key);
  if (m == nullptr || m->kind_ != Kind::kBool) return std::nullopt;
  return m->bool_;
}

RunMetrics MeasureSimulation(const SimulationResult& r) {
  using M = RunMetrics;
  M m = M::Record();
  m.Set("diverged", M::OfBool(r.diverged));
  m.Set("divergence_time_s", r.diverged ? M::OfNumber(r.divergence_time) : M());
  m.Set("divergence_reason", r.diverged ? M::OfText(r.divergence_reason) : M());
  m.Set("steps", M::OfInteger(r.steps));
  m.Set("final_time_s", M::OfNumber(r.final_time));
  m.Set("horizon_s", M::OfNumber(r.horizon));
  m.Set("rhs_evaluations", M::OfInteger(r.rhs_evaluations));
  m.Set("wall_time_s", M::OfNumber(r.wall_time_s));
  m.Set("peak_rotor_speed", M::OfNumber(r.peak_rotor_speed));
  M integrals = M::Record();
  for (size_t i = 0; i < r.integral_names.size(); ++i)
    integrals.Set(r.integral_names[i], M::OfNumber(r.integrals[i]));
  m.Set("integrals", std::move(integrals));
  M settling = M::Record(), settled = settling, overshoot = settling, rise = settling;
  for (size_t k = 0; k < r.output_names.size(); ++k) {
    const ResponseTracker& t = r.responses[k];
    const std::string& n = r.output_names[k];
    settled.Set(n, M::OfBool(t.settling().settled()));
    settling.Set(n, t.settling().settled() ? M::OfNumber(t.settling().settling_time()) : M());
    overshoot.Set(n, M::OfNumber(t.overshoot_percent()));
    rise.Set(n, M::OfNumber(t.rise_time(r.final_time)));
  }
  m.Set("settled", std::move(settled));
  m.Set("settling_time_s", std::move(settling));
  m.Set("overshoot_pct", std::move(overshoot));
  m.Set("rise_time_s", std::move(rise));
  return m;
}

ResponseTracker MeasureTrajectoryResponse(const Trajectory& tr, int column, int reference_column,
                                          const SettlingBand& band) {
  const int t = tr.Column("t");
  const auto fits = [&](int c) { return c >= 0 && static_cast<size_t>(c) < tr.columns.size(); };
  if (tr.rows.empty() || !fits(t) || !fits(column) || !fits(reference_column))
    return ResponseTracker();
  ResponseTracker r(tr.rows.back()[reference_column], band);
  for (const std::vector<double>& row : tr.rows) r.Add(row[t], row[column]);
  return r;
}

RunMetrics MeasureCost(const CostBreakdown& c) {
  using M = RunMetrics;
  M m = M::Record();
  m.Set("cost_kind", M::OfText(ToString(c.kind)));
  m.Set("J", M::OfNumber(c.J));
  m.Set("SIVCL", M::OfNumber(c.SIVCL));
  m.Set("SST", M::OfNumber(c.SST));
  m.Set("SLRS", M::OfNumber(c.SLRS));
  auto by_output = [&](const std::vector<double>& v) {
    M r = M::Record();
    for (size_t k = 0; k < c.output_names.size(); ++k) r.Set(c.output_names[k], M::OfNumber(v[k]));
    return r;
  };
  M settled = M::Record();
  for (size_t k = 0; k < c.output_names.size(); ++k)
    settled.Set(c.output_names[k], M::OfBool(static_cast<bool>(c.settled[k])));
  m.Set("settled", std::move(settled));
  m.Set("settling_time_s", by_output(c.settling_time_s));
  m.Set("overshoot_pct", by_output(c.overshoot_pct));
  m.Set("rise_time_s", by_output(c.rise_time_s));
  m.Set("iae", by_output(c.iae));
  m.Set("ise", by_output(c.ise));
  m.Set("itae", by_output(c.itae));
  m.Set("sivcl_per_rotor", M::OfNumbers(c.sivcl_per_rotor));
  m.Set("slrs_per_input", M::OfNumbers(c.slrs_per_input));
  m.Set("peak_rotor_speed", M::OfNumber(c.peak_rotor_speed));
  m.Set("saturation_fraction", M::OfNumber(c.saturation_fraction));
  return m;
}

}  // namespace quadtune
