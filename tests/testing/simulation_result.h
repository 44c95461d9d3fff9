// Bitwise comparison of two simulation results, for the suites that check
// that lanes, thread counts or code paths give the scalar path's numbers.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "quadtune/core/simulation_options.h"

namespace quadtune::testing {

// Bitwise equality of everything a simulation reports (the wall time aside).
inline void ExpectSameSimulation(const quadtune::SimulationResult& lane,
                                 const quadtune::SimulationResult& scalar,
                                 const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(lane.diverged, scalar.diverged);
  EXPECT_EQ(lane.divergence_time, scalar.divergence_time);
  EXPECT_EQ(lane.divergence_reason, scalar.divergence_reason);
  EXPECT_EQ(lane.steps, scalar.steps);
  EXPECT_EQ(lane.final_time, scalar.final_time);
  EXPECT_EQ(lane.rhs_evaluations, scalar.rhs_evaluations);
  EXPECT_EQ(lane.integral_names, scalar.integral_names);
  EXPECT_EQ(lane.integrals, scalar.integrals);  // std::vector<double> ==: bitwise for non-NaN
  EXPECT_EQ(lane.final_state, scalar.final_state);
  EXPECT_EQ(lane.peak_rotor_speed, scalar.peak_rotor_speed);
  ASSERT_EQ(lane.responses.size(), scalar.responses.size());
  for (size_t k = 0; k < lane.responses.size(); ++k) {
    const quadtune::ResponseTracker &a = lane.responses[k], &b = scalar.responses[k];
    EXPECT_EQ(a.settling().settled(), b.settling().settled());
    EXPECT_EQ(a.settling().settling_time(), b.settling().settling_time());
    EXPECT_EQ(a.overshoot_percent(), b.overshoot_percent());
    EXPECT_EQ(a.rise_time(lane.horizon), b.rise_time(scalar.horizon));
    EXPECT_EQ(a.peak_abs_error(), b.peak_abs_error());
  }
}

}  // namespace quadtune::testing
