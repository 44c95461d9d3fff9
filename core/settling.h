// Online settling-time tracking from samples, so that SST needs no stored
// trajectory.
//
// The settling time of an output is the last time it lies outside a band
// around its final reference value r_f. The band's half-width is
// max(relative * |r_f - y(0)|, absolute_floor): 2 % of the step by default,
// with an absolute floor for outputs regulated to zero (where 2 % of a zero
// step would be no band at all). The exit from the band is located by linear
// interpolation between the two samples around it.
//
// BasicSettlingTracker<T> runs one tracker per lane of T (branch-free, with
// a lane mask that freezes lanes whose run has stopped); SettlingTracker is
// the double instance, and Lane(i) reads lane i of a batch as one.
#pragma once

#include <cmath>

#include "quadtune/core/scalar.h"

namespace quadtune {

struct SettlingBand {
  double relative = 0.02;       // fraction of |r_f - y(0)|
  double absolute_floor = 0.0;  // in the output's unit
};

template <typename T>
class BasicSettlingTracker {
 public:
  BasicSettlingTracker() = default;
  BasicSettlingTracker(double final_reference, const SettlingBand& band)
      : final_reference_(final_reference), band_(band) {}

  // Feed samples in time order (every lane at once; the first sample must
  // reach every lane).
  void Add(double t, const T& y) { Add(t, y, Mask<T>(true)); }
  // Lanes where `active` is false keep their state.
  void Add(double t, const T& y, const Mask<T>& active) {
    const T e = y - final_reference_;
    const T abs_e = Abs(e);
    if (!started_) {
      started_ = true;
      initial_ = y;
      half_width_ = FMax(band_.relative * abs_e, T(band_.absolute_floor));
      settled_time_ = T(t);
      inside_ = abs_e <= half_width_;
    } else {
      const auto inside = abs_e <= half_width_;
      // Entered the band between (t_prev, e_prev) and (t, e): interpolate
      // the crossing of the edge the previous sample was beyond (only in a
      // step where some lane enters: elsewhere the value is not selected).
      T entered = settled_time_;
      if (AnyTrue(inside && !inside_)) {
        const T edge = Select(e_prev_ > T(0), half_width_, -half_width_);
        const T s = (e_prev_ - edge) / (e_prev_ - e);
        entered = t_prev_ + s * (T(t) - t_prev_);
      }
      const T settled = Select(!inside, T(t), Select(!inside_, entered, settled_time_));
      settled_time_ = Select(active, settled, settled_time_);
      inside_ = (active && inside) || (!active && inside_);
    }
    t_prev_ = Select(active, T(t), t_prev_);
    e_prev_ = Select(active, e, e_prev_);
  }

  // True when the last sample is inside the band.
  bool settled() const { return started_ && inside_; }
  // The last exit time; meaningful when settled().
  const T& settling_time() const { return settled_time_; }
  const T& half_width() const { return half_width_; }
  const T& initial_value() const { return initial_; }
  double final_reference() const { return final_reference_; }

  // Lane i as a one-lane tracker.
  BasicSettlingTracker<double> Lane(int i) const {
    BasicSettlingTracker<double> s(final_reference_, band_);
    s.started_ = started_;
    s.inside_ = LaneMask<T>(inside_, i);
    s.initial_ = LaneValue(initial_, i);
    s.half_width_ = LaneValue(half_width_, i);
    s.settled_time_ = LaneValue(settled_time_, i);
    s.t_prev_ = LaneValue(t_prev_, i);
    s.e_prev_ = LaneValue(e_prev_, i);
    return s;
  }

 private:
  template <typename>
  friend class BasicSettlingTracker;

  double final_reference_ = 0.0;
  SettlingBand band_;
  bool started_ = false;
  Mask<T> inside_ = Mask<T>(false);
  T initial_ = T(0), half_width_ = T(0), settled_time_ = T(0), t_prev_ = T(0), e_prev_ = T(0);
};

using SettlingTracker = BasicSettlingTracker<double>;

}  // namespace quadtune
