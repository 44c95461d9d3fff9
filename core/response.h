// Online response indices of one output, from samples in time order: the
// settling time (SettlingTracker), overshoot, 10-90 % rise time and the peak
// error. No trajectory needs to be stored.
//
// BasicResponseTracker<T> tracks one output per lane of T, branch-free,
// with a lane mask that freezes stopped lanes; ResponseTracker is the
// double instance (what results hold), and Lane(i) reads one lane out.
#pragma once

#include <cmath>

#include "quadtune/core/settling.h"

namespace quadtune {

template <typename T>
class BasicResponseTracker {
 public:
  BasicResponseTracker() = default;
  BasicResponseTracker(double final_reference, const SettlingBand& band)
      : settling_(final_reference, band), final_reference_(final_reference) {}

  void Add(double t, const T& y) { Add(t, y, Mask<T>(true)); }
  // Lanes where `active` is false keep their state.
  void Add(double t, const T& y, const Mask<T>& active) {
    settling_.Add(t, y, active);
    if (!started_) {
      started_ = true;
      initial_ = y;
      step_ = final_reference_ - y;
      direction_ = Select(step_ >= T(0), T(1), T(-1));
      f_prev_ = (y - initial_) / step_;
    } else {
      // Fraction of the step covered; interpolate the 10 % and 90 % crossings.
      // Once every running lane has risen (or has no step) nothing here can
      // change again, so the divisions stop; an interpolation is formed only
      // in a step where some lane crosses. Either way the values are those
      // of the full computation, bit for bit.
      const auto go = active && HasStepMask();
      if (AnyTrue(go && !rise_end_found_)) {
        const T f = (y - initial_) / step_;
        const auto start_now = go && !rise_start_found_ && (f >= T(0.1));
        if (AnyTrue(start_now))
          rise_start_ = Select(start_now, Interpolate(t_prev_, f_prev_, T(t), f, 0.1), rise_start_);
        rise_start_found_ = rise_start_found_ || start_now;
        const auto end_now = go && !rise_end_found_ && (f >= T(0.9));
        if (AnyTrue(end_now))
          rise_end_ = Select(end_now, Interpolate(t_prev_, f_prev_, T(t), f, 0.9), rise_end_);
        rise_end_found_ = rise_end_found_ || end_now;
        f_prev_ = Select(active, f, f_prev_);  // = (y_prev_ - initial_) / step_ next time
      }
    }
    max_overshoot_ =
        Select(active, FMax(max_overshoot_, direction_ * (y - final_reference_)), max_overshoot_);
    peak_abs_error_ =
        Select(active, FMax(peak_abs_error_, Abs(y - final_reference_)), peak_abs_error_);
    t_prev_ = Select(active, T(t), t_prev_);
    y_prev_ = Select(active, y, y_prev_);
  }

  const BasicSettlingTracker<T>& settling() const { return settling_; }
  // A step smaller than this is "no step": overshoot and rise time are 0.
  Mask<T> HasStepMask() const { return Abs(step_) > T(1e-9); }
  bool HasStep() const { return HasStepMask(); }
  double step() const { return step_; }
  double overshoot_percent() const {
    return HasStep() ? 100.0 * max_overshoot_ / std::fabs(step_) : 0.0;
  }
  bool rose() const { return !HasStep() || rise_end_found_; }
  // 10-90 % rise time; the elapsed horizon if the output never reached 90 %.
  double rise_time(double horizon) const {
    if (!HasStep()) return 0.0;
    if (!rise_end_found_) return horizon - (rise_start_found_ ? rise_start_ : 0.0);
    return rise_end_ - rise_start_;
  }
  double peak_abs_error() const { return peak_abs_error_; }

  // Lane i as a one-lane tracker.
  BasicResponseTracker<double> Lane(int i) const {
    BasicResponseTracker<double> r;
    r.settling_ = settling_.Lane(i);
    r.final_reference_ = final_reference_;
    r.started_ = started_;
    r.initial_ = LaneValue(initial_, i);
    r.step_ = LaneValue(step_, i);
    r.direction_ = LaneValue(direction_, i);
    r.rise_start_found_ = LaneMask<T>(rise_start_found_, i);
    r.rise_end_found_ = LaneMask<T>(rise_end_found_, i);
    r.rise_start_ = LaneValue(rise_start_, i);
    r.rise_end_ = LaneValue(rise_end_, i);
    r.max_overshoot_ = LaneValue(max_overshoot_, i);
    r.peak_abs_error_ = LaneValue(peak_abs_error_, i);
    r.t_prev_ = LaneValue(t_prev_, i);
    r.y_prev_ = LaneValue(y_prev_, i);
    r.f_prev_ = LaneValue(f_prev_, i);
    return r;
  }

 private:
  template <typename>
  friend class BasicResponseTracker;

  static T Interpolate(const T& t0, const T& f0, const T& t1, const T& f1, double level) {
    return Select(f1 == f0, t1, t0 + (level - f0) / (f1 - f0) * (t1 - t0));
  }

  BasicSettlingTracker<T> settling_;
  double final_reference_ = 0.0;
  bool started_ = false;
  T initial_ = T(0), step_ = T(0), direction_ = T(1);
  Mask<T> rise_start_found_ = Mask<T>(false), rise_end_found_ = Mask<T>(false);
  T rise_start_ = T(0), rise_end_ = T(0);
  T max_overshoot_ = T(0), peak_abs_error_ = T(0);
  T t_prev_ = T(0), y_prev_ = T(0);
  T f_prev_ = T(0);  // (y_prev_ - initial_) / step_, kept while a lane may still rise
};

using ResponseTracker = BasicResponseTracker<double>;

}  // namespace quadtune
