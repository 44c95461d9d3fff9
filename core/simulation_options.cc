#include "quadtune/core/simulation_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {
std::string ToString(IntegratorKind kind) { return kind == IntegratorKind::kRk4 ? "rk4" : "cvode"; }
std::string ToString(ControlMode mode) {
  return mode == ControlMode::kContinuous ? "continuous" : "sampled";
}

void Envelope::Validate() const {
  CheckIn("Envelope", "max_tilt_deg", max_tilt_deg, 0.0, 180.0, Ends::kOpenClosed);
  CheckGt("Envelope", "max_body_rate", max_body_rate, 0.0);
  CheckGt("Envelope", "max_altitude", max_altitude, min_altitude, "min_altitude");
  CheckGt("Envelope", "max_horizontal", max_horizontal, 0.0);
}

long SimulationOptions::NumSteps() const { return std::lround(horizon / time_step); }

long SimulationOptions::StepsPerControlSample() const {
  return std::lround(1.0 / (control_rate_hz * time_step));
}

void SimulationOptions::Validate() const {
  constexpr const char* kStruct = "SimulationOptions";
  CheckPositive(kStruct, "time_step", time_step);
  CheckPositive(kStruct, "horizon", horizon);
  if (time_step > horizon)
    CheckFail(kStruct, "time_step", CheckValueText(time_step),
              "must not exceed horizon (" + CheckValueText(horizon) + ")", "horizon");
  if (std::fabs(NumSteps() * time_step - horizon) > 1e-9 * horizon)
    CheckFail(
        kStruct, "horizon", CheckValueText(horizon),
        "must be a whole number of time steps (time_step = " + CheckValueText(time_step) + ")");
  CheckGe(kStruct, "record_every", record_every, 0);
  if (control_mode == ControlMode::kSampled) {
    CheckGt(kStruct, "control_rate_hz", control_rate_hz, 0.0);
    const double ratio = 1.0 / (control_rate_hz * time_step);
    // The simulator samples at the steps k < NumSteps() with
    // k % StepsPerControlSample() == 0 and holds each sample until the next:
    // a period of one step at least (rate <= 1 / time_step), and shorter
    // than the run (rate > 1 / horizon), else the sample taken at t = 0 is
    // held for the whole run, an open loop; far slower, the step count had
    // no long and the run silently fell back to the continuous controller.
    if (ratio > static_cast<double>(NumSteps()) - 0.5)
      CheckFail(kStruct, "control_rate_hz", CheckValueText(control_rate_hz),
                "must be in (1 / horizon, 1 / time_step] = (" + CheckValueText(1.0 / horizon) +
                    ", " + CheckValueText(1.0 / time_step) +
                    "] Hz: at a period of the horizon or longer the controller samples only at "
                    "t = 0 and holds that output for the whole run");
    if (ratio < 1.0 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-6)
      CheckFail(
          kStruct, "control_rate_hz", CheckValueText(control_rate_hz),
          "its period must be a whole multiple of time_step (" + CheckValueText(time_step) + ")");
    if (integrator == IntegratorKind::kCvode)
      CheckFail(kStruct, "control_mode", "sampled",
                "the CVODE reference integrator runs the continuous closed loop only (use the "
                "rk4 integrator)");
  }
  if (integrator == IntegratorKind::kCvode) cvode.Validate();
  envelope.Validate();
}

int Trajectory::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

double SimulationResult::Integral(const std::string& name) const {
  for (size_t i = 0; i < integral_names.size(); ++i)
    if (integral_names[i] == name) return integrals[i];
  throw std::out_of_range("SimulationResult::Integral: no integral named '" + name + "'");
}

}  // namespace quadtune
