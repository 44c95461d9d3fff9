// A two-entry memo of a function of time, for the signals a run samples at
// every RK4 stage (references, disturbances). The stages of one step fall at
// t, t + h/2 (twice) and t + h, and t + h is exactly the next step's t (the
// simulator passes it as (k + 1) dt), so two entries turn four evaluations a
// step into two. A hit requires the very same double, so the memo returns
// exactly what a fresh evaluation would: results do not change with it.
//
// Not thread-safe: one memo belongs to one run (a ClosedLoop).
#pragma once

namespace quadtune {

template <class Value>
class TimeMemo {
 public:
  // evaluate(t) -> Value, called only on a miss.
  template <class Evaluate>
  const Value& Get(double t, Evaluate&& evaluate) {
    for (int i = 0; i < 2; ++i)
      if (valid_[i] && time_[i] == t) return value_[i];
    const int i = next_;
    next_ ^= 1;  // replace the older entry next time
    value_[i] = evaluate(t);
    time_[i] = t;
    valid_[i] = true;
    return value_[i];
  }

 private:
  Value value_[2]{};
  double time_[2] = {0.0, 0.0};
  bool valid_[2] = {false, false};
  int next_ = 0;
};

}  // namespace quadtune
