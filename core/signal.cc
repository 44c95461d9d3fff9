#include "quadtune/core/signal.h"

#include <cmath>

namespace quadtune {

SignalSample Signal::EvaluateGeneral(double t) const {
  SignalSample s;
  s.value = constant;
  for (const Step& step : steps) {
    if (t >= step.time) s.value += step.amplitude;
  }
  for (const Sinusoid& w : sinusoids) {
    const double arg = w.frequency * t + w.phase;
    const double sn = std::sin(arg), cs = std::cos(arg);
    s.value += w.amplitude * sn;
    s.rate += w.amplitude * w.frequency * cs;
    s.acceleration -= w.amplitude * w.frequency * w.frequency * sn;
  }
  return s;
}

}  // namespace quadtune
