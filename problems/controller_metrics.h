// The controller-specific sections of a run's metrics, computed from the run
// and the StepStatistics observed during it: ROAC's tracking and estimate
// errors, GAC's attitude error, constraint angles and Lyapunov bound. The
// sections every run has are problems/run_metrics.h.
#pragma once

#include "quadtune/core/scenario.h"
#include "quadtune/core/simulation_options.h"
#include "quadtune/problems/controller_spec.h"
#include "quadtune/problems/run_metrics.h"
#include "quadtune/problems/step_statistics.h"

namespace quadtune {

// What the controller's section reads of a run, sampled at every step: pass
// it to SimulateScenario as its observer, then to ControllerMetrics. ROAC's
// windowed errors are over [metrics_start, metrics_end), metrics_end <=
// metrics_start meaning the scenario's horizon; GAC and the baseline read
// whole-run summaries only. It keeps a reference to `scenario` (the true
// disturbance and mass schedule), which must outlive it.
StepStatistics MetricsStatistics(const Scenario& scenario, const ControllerSpec& controller);

// The controller's section (a record, merged at the top level of
// metrics.json): MeasureRoac, MeasureGac, or an empty record for a
// controller without one. `stats` is MetricsStatistics(scenario,
// controller), observed during the run that gave `result`: every value is a
// property of the run, whatever simulation.record_every is.
RunMetrics ControllerMetrics(const Scenario& scenario, const ControllerSpec& controller,
                             const SimulationResult& result, const StepStatistics& stats);

// ROAC: metrics_window_s, rms_tracking_error and max_abs_tracking_error (by
// output), rms_disturbance_estimate_error (d1..d4, with the observer),
// final_parameter_estimates and final_true_parameters (m, Ixx, Iyy, Izz).
RunMetrics MeasureRoac(const Scenario& scenario, const RoacSpec& spec,
                       const SimulationResult& result, const StepStatistics& stats);

// GAC: final_Psi, min_constraint_angle_deg (per cone),
// min_constraint_margin_deg, final_disturbance_estimate, and lyapunov: the
// bound with the controller's nominal inertia (core/gac_lyapunov_bound.h),
// the trajectory's Psi0 and max_Psi, and whether it stays in the domain D
// (in_domain) and is certified (certificate).
RunMetrics MeasureGac(const Scenario& scenario, const GacSpec& spec, const SimulationResult& result,
                      const StepStatistics& stats);

}  // namespace quadtune
