// Options and results of one closed-loop simulation (core/simulator.h).
#pragma once

#include <string>
#include <vector>

#include "quadtune/core/cvode_integrator.h"
#include "quadtune/core/response.h"

namespace quadtune {

// Leaving this envelope counts as divergence and stops the run.
struct Envelope {
  double max_tilt_deg = 85.0;     // angle between body z and inertial z
  double max_body_rate = 40.0;    // rad/s, any axis (about 2300 deg/s)
  double min_altitude = -50.0;    // m
  double max_altitude = 50.0;     // m
  double max_horizontal = 100.0;  // m, |x| and |y|
  void Validate() const;
};

enum class IntegratorKind { kRk4, kCvode };
enum class ControlMode { kContinuous, kSampled };
std::string ToString(IntegratorKind kind);
std::string ToString(ControlMode mode);

struct SimulationOptions {
  double time_step = 1e-3;  // s: the RK4 step, and CVODE's output interval
  double horizon = 10.0;    // s
  // Record every N-th step into the trajectory (plus the final state);
  // 0 records nothing (tuning runs need no trajectory).
  int record_every = 0;
  IntegratorKind integrator = IntegratorKind::kRk4;
  CvodeOptions cvode;
  // kContinuous: the controller is evaluated at every RK4 stage (the
  // thesis's continuous closed loop). kSampled: at control_rate_hz with a
  // zero-order hold, as on a flight computer.
  ControlMode control_mode = ControlMode::kContinuous;
  double control_rate_hz = 500.0;
  Envelope envelope;
  // Settling bands per regulated output (the controller's OutputNames order);
  // empty: SettlingBand defaults for each.
  std::vector<SettlingBand> settling_bands;
  // Whether the run integrates the regulated outputs' errors (IAE, ISE and
  // ITAE, RunningCostLayout). false leaves those integrals at 0 and
  // evaluates the outputs once per step, at its start, where the response
  // trackers read them, instead of at every stage: for runs whose cost
  // reads none of them (a thesis-cost tuning: GAC's output is an atan2 of
  // the attitude error, a fifth of its lanes' time at four stages a step).
  // Everything else in the result is the same bits either way.
  bool error_integrals = true;

  // Number of RK4 steps to the horizon (horizon / time_step, rounded).
  long NumSteps() const;
  // Steps per control sample in sampled mode.
  long StepsPerControlSample() const;
  void Validate() const;
};

struct Trajectory {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Index of a column, or -1.
  int Column(const std::string& name) const;
};

struct SimulationResult {
  bool diverged = false;
  double divergence_time = 0.0;   // valid when diverged
  std::string divergence_reason;  // "non-finite state", "tilt beyond 85 deg", ...
  long steps = 0;                 // integration steps taken
  double final_time = 0.0;
  double horizon = 0.0;
  long rhs_evaluations = 0;
  std::vector<std::string> integral_names;  // RunningCostLayout::Names
  std::vector<double> integrals;            // their values at final_time
  std::vector<std::string> output_names;
  std::vector<ResponseTracker> responses;  // one per regulated output
  double peak_rotor_speed = 0.0;           // largest commanded |w|, rad/s
  Trajectory trajectory;
  std::vector<double> final_state;
  double wall_time_s = 0.0;

  double Integral(const std::string& name) const;
};

}  // namespace quadtune
