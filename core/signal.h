// Time signals with analytic first and second derivatives: a constant plus
// steps plus a sum of sinusoids. Used for reference trajectories and for
// disturbance profiles. Time is shared by every lane of a batch, so signals
// are evaluated in double.
#pragma once

#include <vector>

namespace quadtune {

struct SignalSample {
  double value = 0.0;
  double rate = 0.0;          // first time derivative
  double acceleration = 0.0;  // second time derivative
};

struct Step {
  double time = 0.0;       // s; the step is applied for t >= time
  double amplitude = 0.0;  // added to the value from then on
};

struct Sinusoid {
  double amplitude = 0.0;
  double frequency = 0.0;  // rad/s
  double phase = 0.0;      // rad: amplitude * sin(frequency * t + phase)
};

// value(t) = constant + sum_{steps with t >= time} amplitude + sum A sin(w t + phi).
// Steps are jumps: their derivatives are zero away from the jump and the jump
// itself is not differentiated (a set-point change, as in the thesis).
struct Signal {
  double constant = 0.0;
  std::vector<Step> steps;
  std::vector<Sinusoid> sinusoids;

  SignalSample Evaluate(double t) const {
    if (steps.empty() && sinusoids.empty()) return {constant, 0.0, 0.0};  // the common set point
    return EvaluateGeneral(t);
  }
  double Value(double t) const { return Evaluate(t).value; }
  bool IsZero() const { return constant == 0.0 && steps.empty() && sinusoids.empty(); }
  static Signal Constant(double c) { return Signal{c, {}, {}}; }

  SignalSample EvaluateGeneral(double t) const;  // what Evaluate does, for any signal
};

}  // namespace quadtune
