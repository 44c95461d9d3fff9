#include "quadtune/core/signal_table.h"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace quadtune {

bool SameSignalBits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

namespace {

bool Same(double a, double b) { return SameSignalBits(a, b); }

bool Same(const Signal& a, const Signal& b) {
  if (!Same(a.constant, b.constant) || a.steps.size() != b.steps.size() ||
      a.sinusoids.size() != b.sinusoids.size())
    return false;
  for (size_t i = 0; i < a.steps.size(); ++i)
    if (!Same(a.steps[i].time, b.steps[i].time) ||
        !Same(a.steps[i].amplitude, b.steps[i].amplitude))
      return false;
  for (size_t i = 0; i < a.sinusoids.size(); ++i) {
    const Sinusoid &x = a.sinusoids[i], &y = b.sinusoids[i];
    if (!Same(x.amplitude, y.amplitude) || !Same(x.frequency, y.frequency) ||
        !Same(x.phase, y.phase))
      return false;
  }
  return true;
}

bool Same(const std::array<Signal, 4>& a, const std::array<Signal, 4>& b) {
  for (int i = 0; i < 4; ++i)
    if (!Same(a[i], b[i])) return false;
  return true;
}

bool Same(const Disturbance& a, const Disturbance& b) {
  return a.kind == b.kind && Same(a.channels, b.channels) && Same(a.start_time, b.start_time) &&
         Same(a.end_time, b.end_time);
}

// Constant signals cost a copy to evaluate: not worth a table.
bool AllConstant(const std::array<Signal, 4>& signals) {
  for (const Signal& s : signals)
    if (!s.steps.empty() || !s.sinusoids.empty()) return false;
  return true;
}

}  // namespace

bool SameSignals(const std::array<Signal, 4>& references_a, const Disturbance& disturbance_a,
                 const std::array<Signal, 4>& references_b, const Disturbance& disturbance_b) {
  return Same(references_a, references_b) && Same(disturbance_a, disturbance_b);
}

std::shared_ptr<const SignalTable> SignalTable::Build(const std::array<Signal, 4>& references,
                                                      const Disturbance& disturbance,
                                                      double time_step, long num_steps,
                                                      const SignalTableOptions& options) {
  if (!(time_step > 0.0) || num_steps < 1) return nullptr;
  const bool tabulate_references = !AllConstant(references);
  const bool tabulate_disturbance = !AllConstant(disturbance.channels);
  if (!tabulate_references && !tabulate_disturbance) return nullptr;

  std::shared_ptr<SignalTable> table(new SignalTable());
  SignalTable& s = *table;
  s.source_references_ = references;
  s.source_disturbance_ = disturbance;
  s.time_step_ = time_step;
  s.inverse_half_step_ = 2.0 / time_step;
  const long entries = 2 * num_steps + 1;  // the stage times of every step, and n dt
  s.end_index_ = static_cast<double>(entries) - 0.5;
  size_t budget = options.max_bytes;

  if (tabulate_disturbance) {
    // The window's entries: Evaluate is zero outside [start_time, end_time),
    // and the grid times increase with the index.
    long begin = 0;
    while (begin < entries && s.GridTime(begin) < disturbance.start_time) ++begin;
    long end = begin;
    while (end < entries && s.GridTime(end) < disturbance.end_time) ++end;
    const long fit = static_cast<long>(budget / sizeof(std::array<double, 4>));
    end = std::min(end, begin + fit);
    s.disturbance_begin_ = begin;
    s.disturbance_.reserve(static_cast<size_t>(std::max(0L, end - begin)));
    for (long i = begin; i < end; ++i)
      s.disturbance_.push_back(disturbance.Evaluate(s.GridTime(i)));
    budget -= s.disturbance_.size() * sizeof(std::array<double, 4>);
  }
  if (tabulate_references) {
    const long fit = static_cast<long>(budget / sizeof(ReferenceSample));
    const long end = std::min(entries, fit);
    s.references_.reserve(static_cast<size_t>(end));
    for (long i = 0; i < end; ++i)
      s.references_.push_back(SampleReferences(references, s.GridTime(i)));
  }
  if (s.references_.empty() && s.disturbance_.empty()) return nullptr;
  return table;
}

bool SignalTable::Matches(const std::array<Signal, 4>& references, const Disturbance& disturbance,
                          double time_step) const {
  return Same(time_step, time_step_) &&
         SameSignals(references, disturbance, source_references_, source_disturbance_);
}

}  // namespace quadtune
