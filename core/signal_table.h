// A scenario's time-only signals, tabulated once and shared by every run of
// the scenario: the references and the disturbance at each time a
// fixed-step RK4 run asks for them.
//
// A tuning simulates one scenario thousands of times, and every run (every
// lane of every batch) samples the same signals at the same times: the
// stages of step k fall at t_k = k dt, t_k + dt/2 (twice) and (k + 1) dt
// (core/rk4.h; the simulator passes the last as the next step's t). The
// per-run memo (core/time_memo.h) already avoids evaluating a time twice in
// one run; the table avoids evaluating it again in the next run, which for
// a sinusoidal disturbance is four glibc sin/cos pairs per half step.
//
// Entry i holds the values at the grid time GridTime(i): k dt for i = 2k and
// k dt + dt/2 for i = 2k + 1, formed with the very operations the simulator
// and Rk4Step use, and computed by the very functions a run calls
// (Signal::Evaluate, Disturbance::Evaluate). A lookup finds an entry only
// when its time is the same double, so it returns bit for bit what a direct
// evaluation would return: results never depend on whether a table is used.
// A time off the grid (CVODE's own times, another time step) or beyond the
// table is not found, and the caller evaluates directly.
//
// Immutable once built: one table may be read by any number of threads.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "quadtune/core/disturbance.h"
#include "quadtune/core/measurement.h"
#include "quadtune/core/signal.h"

namespace quadtune {

// The four references at time t, as every closed loop samples them.
inline ReferenceSample SampleReferences(const std::array<Signal, 4>& references, double t) {
  ReferenceSample r;
  for (int i = 0; i < 4; ++i) r.channel[i] = references[i].Evaluate(t);
  return r;
}

// Bit for bit equality (-0 and +0 differ, a NaN equals itself): a table
// stands in only for the very same doubles.
bool SameSignalBits(double a, double b);
bool SameSignals(const std::array<Signal, 4>& references_a, const Disturbance& disturbance_a,
                 const std::array<Signal, 4>& references_b, const Disturbance& disturbance_b);

struct SignalTableOptions {
  // The most memory one table may hold, in bytes (default 8 MiB). Entries
  // are kept from t = 0 on while they fit; later times are evaluated
  // directly. A reference entry is 96 bytes, a disturbance entry 32: 10 s at
  // 1 ms are 20001 times, 1.9 MB with sinusoidal references, 0.64 MB for a
  // disturbance alone.
  size_t max_bytes = size_t{8} << 20;
};

class SignalTable {
 public:
  // What the table holds at one time; a null member is not tabulated there.
  struct Entry {
    const ReferenceSample* reference = nullptr;
    const std::array<double, 4>* disturbance = nullptr;
  };

  // The signals at every stage time of `num_steps` RK4 steps of
  // `time_step`, the final time n dt included. Signals that are cheap to
  // evaluate are not tabulated: references that are all constant, a
  // disturbance that is all constant, and the disturbance outside its
  // [start_time, end_time) window (zero there). Returns null when nothing is
  // worth tabulating.
  static std::shared_ptr<const SignalTable> Build(const std::array<Signal, 4>& references,
                                                  const Disturbance& disturbance, double time_step,
                                                  long num_steps,
                                                  const SignalTableOptions& options = {});

  // True when the table was built from exactly these signals (bit for bit:
  // -0 and +0 differ) at this time step: the only case in which it may
  // stand in for them.
  bool Matches(const std::array<Signal, 4>& references, const Disturbance& disturbance,
               double time_step) const;

  // The entry at time t; empty when t is not a tabulated grid time.
  Entry At(double t) const {
    const long i = Find(t);
    Entry e;
    if (i < 0) return e;
    if (i < static_cast<long>(references_.size())) e.reference = &references_[i];
    const long j = i - disturbance_begin_;
    if (j >= 0 && j < static_cast<long>(disturbance_.size())) e.disturbance = &disturbance_[j];
    return e;
  }

  // The grid time of entry i, as the simulator forms it: t = k dt (k a
  // long), t + 0.5 dt for the middle stages.
  double GridTime(long i) const {
    const long k = i / 2;
    const double t = k * time_step_;
    return i % 2 == 0 ? t : t + 0.5 * time_step_;
  }

  // Entry index of t, or -1 when t is no grid time the table covers.
  long Find(double t) const {
    const double u = t * inverse_half_step_;
    if (!(u >= 0.0 && u < end_index_)) return -1;  // NaN fails too
    const long i = static_cast<long>(u + 0.5);     // the nearest index; only an exact hit counts
    return std::bit_cast<uint64_t>(GridTime(i)) == std::bit_cast<uint64_t>(t) ? i : -1;  // -0 too
  }

  double time_step() const { return time_step_; }
  // Tabulated times: references from entry 0, the disturbance from entry
  // disturbance_begin().
  long reference_entries() const { return static_cast<long>(references_.size()); }
  long disturbance_begin() const { return disturbance_begin_; }
  long disturbance_entries() const { return static_cast<long>(disturbance_.size()); }
  // Memory held by the tabulated values.
  size_t bytes() const {
    return references_.size() * sizeof(ReferenceSample) +
           disturbance_.size() * sizeof(std::array<double, 4>);
  }

 private:
  SignalTable() = default;

  // What the table was built from, for Matches.
  std::array<Signal, 4> source_references_;
  Disturbance source_disturbance_;
  double time_step_ = 0.0;
  double inverse_half_step_ = 0.0;  // 2 / dt: the index of a grid time, to rounding
  double end_index_ = 0.0;          // one past the last index Find may return, less 1/2

  std::vector<ReferenceSample> references_;         // entries [0, size)
  long disturbance_begin_ = 0;                      // entry of disturbance_[0]
  std::vector<std::array<double, 4>> disturbance_;  // entries [begin, begin + size)
};

}  // namespace quadtune
