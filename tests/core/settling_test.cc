#include <gtest/gtest.h>

#include <cmath>

#include "quadtune/core/response.h"

namespace quadtune {
namespace {

TEST(SettlingTracker, FirstOrderResponseSettlesAtTauLnFifty) {
  // y = 1 - exp(-t/tau) towards 1: |y - 1| = exp(-t/tau) leaves the 2 % band
  // for the last time at tau ln 50.
  const double tau = 0.7, dt = 1e-3;
  ResponseTracker r(1.0, SettlingBand{0.02, 0.0});
  for (int k = 0; k <= 5000; ++k) r.Add(k * dt, 1.0 - std::exp(-k * dt / tau));
  ASSERT_TRUE(r.settling().settled());
  // Linear interpolation of an exponential: error ~ dt^2 / (8 tau) ~ 2e-7.
  EXPECT_NEAR(r.settling().settling_time(), tau * std::log(50.0), 1e-6);
  // 10-90 % rise time of a first-order lag: tau ln 9.
  EXPECT_NEAR(r.rise_time(5.0), tau * std::log(9.0), 1e-6);
  EXPECT_NEAR(r.overshoot_percent(), 0.0, 1e-12);
}

TEST(SettlingTracker, UnderdampedResponseReportsOvershootAndLastExit) {
  // y = 1 - exp(-z w t) cos(w_d t)-like response with a known overshoot.
  const double zeta = 0.3, wn = 2.0, wd = wn * std::sqrt(1 - zeta * zeta), dt = 1e-4;
  ResponseTracker r(1.0, SettlingBand{});
  for (int k = 0; k <= 200000; ++k) {
    const double t = k * dt;
    r.Add(t, 1.0 - std::exp(-zeta * wn * t) *
                       (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
  }
  // Overshoot of a second-order system: exp(-pi zeta / sqrt(1 - zeta^2)).
  EXPECT_NEAR(r.overshoot_percent(), 100.0 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)),
              1e-4);
  EXPECT_TRUE(r.settling().settled());
  // The classical estimate 4 / (zeta wn) bounds it from above.
  EXPECT_LT(r.settling().settling_time(), 4.0 / (zeta * wn) + 0.5);
  EXPECT_GT(r.settling().settling_time(), 2.0);
}

TEST(SettlingTracker, NeverSettlingOutputIsReported) {
  ResponseTracker r(1.0, SettlingBand{});
  for (int k = 0; k <= 100; ++k) r.Add(k * 0.01, 0.5);
  EXPECT_FALSE(r.settling().settled());
}

TEST(SettlingTracker, AbsoluteFloorGivesABandForZeroSteps) {
  // Regulated to zero from zero: 2 % of a zero step is no band; the floor is.
  ResponseTracker r(0.0, SettlingBand{0.02, 0.01});
  r.Add(0.0, 0.0);
  r.Add(1.0, 0.02);  // outside the 0.01 floor
  r.Add(2.0, 0.0);   // back inside: crossing of +0.01 at t = 1.5
  EXPECT_TRUE(r.settling().settled());
  EXPECT_NEAR(r.settling().settling_time(), 1.5, 1e-12);
}

}  // namespace
}  // namespace quadtune
