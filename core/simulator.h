// The closed-loop simulator: advances plant + controller + running cost
// integrals from an initial condition to the horizon with fixed-step RK4 (the
// default) or CVODE (the reference), tracks the regulated outputs' response
// indices online, records a decimated trajectory on request and stops early
// on divergence (a non-finite state, or leaving the envelope).
//
// Parameter schedules are sampled once per step, at its midpoint, so a
// change at a step boundary takes effect exactly there and never falls
// between the stages of one RK4 step.
#pragma once

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/core/closed_loop.h"
#include "quadtune/core/cost.h"
#include "quadtune/core/cvode_integrator.h"
#include "quadtune/core/measurement_model.h"
#include "quadtune/core/rk4.h"
#include "quadtune/core/simulation_options.h"
#include "quadtune/core/so3.h"

namespace quadtune {

// Sees every sample the simulator takes, whatever record_every is: the
// trajectory row (TrajectoryColumns: the columns of a recorded trajectory)
// at the start t_k = k dt of every step k taken, a diverging one included
// (its row is of the last good state, at t_k), and at the final time n dt
// when the run reaches the horizon. Metrics that are properties of the run,
// not of how it was recorded, accumulate here. Scalar runs only.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // Once, before the first row.
  virtual void Begin(const std::vector<std::string>& columns, double time_step) = 0;
  // The row of sample k (k = number of steps for the final sample).
  virtual void Row(long k, const std::vector<double>& row) = 0;
};

// Exact early stopping (problems/cost_evaluator.cc): a rule the simulator
// asks, every check_every steps, whether a lane's run may stop because its
// cost is already proven too high to matter. A stopped lane is frozen like a
// diverged one (so it neither affects nor is affected by the others), its
// result holds the state and integrals at the stop (steps, final_time), and
// the rule alone knows that it stopped: the result is not a finished run's.
// Checks happen at fixed steps of each lane's own run, so whether and when a
// lane stops does not depend on the lane width or the thread.
//
// The simulator evaluates the bound itself, on the batch's lanes in place
// (CostLowerBoundLanes of cost(): the same bits as CostLowerBound of each
// lane's values), and asks the rule only about the lanes whose bound reached
// their cutoff: a check of lanes that all stay is a few dozen vector flops
// and one compare, with no lane taken apart and no call.
class EarlyStopRule {
 public:
  virtual ~EarlyStopRule() = default;
  // Steps between checks, > 0: a check costs a few dozen flops per batch
  // against thousands per step.
  virtual long check_every() const { return 32; }
  // The cost whose lower bound (core/cost.h) the checks evaluate; it must
  // outlive the runs.
  virtual const CostOptions& cost() const = 0;
  // Lane `lane` may stop only where its bound is >= cutoff(lane): read once
  // per run, so it must not change during one. -infinity (the default)
  // asks at every check; +infinity never.
  virtual double cutoff(int /*lane*/) const { return -std::numeric_limits<double>::infinity(); }
  // Lane `lane` of the batch after the step that ends at t, its bound so far
  // `bound` (>= cutoff(lane)). True stops the lane.
  virtual bool ShouldStop(int lane, double t, double bound) = 0;
};

namespace internal {
// The rule of the runs on this thread (null: none). Set by ScopedEarlyStop
// only: the rule belongs to the cost evaluator's work item, and passing it
// through every controller's simulate entry point would widen them all for
// the one caller that uses it.
inline EarlyStopRule*& ThreadEarlyStopRule() {
  thread_local EarlyStopRule* rule = nullptr;
  return rule;
}
}  // namespace internal

// While alive, the simulations this thread runs consult `rule`.
class ScopedEarlyStop {
 public:
  explicit ScopedEarlyStop(EarlyStopRule* rule) : previous_(internal::ThreadEarlyStopRule()) {
    internal::ThreadEarlyStopRule() = rule;
  }
  ~ScopedEarlyStop() { internal::ThreadEarlyStopRule() = previous_; }
  ScopedEarlyStop(const ScopedEarlyStop&) = delete;
  ScopedEarlyStop& operator=(const ScopedEarlyStop&) = delete;

 private:
  EarlyStopRule* previous_;
};

namespace internal {

template <class Loop>
std::vector<std::string> TrajectoryColumns(const Loop& loop) {
  std::vector<std::string> c = {"t",     "x",       "y",         "z",      "vx", "vy", "vz",
                                "phi",   "theta",   "psi",       "p",      "q",  "r",  "u1",
                                "u2",    "u3",      "u4",        "w1",     "w2", "w3", "w4",
                                "z_ref", "phi_ref", "theta_ref", "psi_ref"};
  if (!loop.plant().disturbance().IsZero())
    for (const char* d : {"d1", "d2", "d3", "d4"}) c.push_back(d);
  for (const std::string& name : loop.controller().ColumnNames()) c.push_back(name);
  return c;
}

template <class Loop>
std::vector<double> TrajectoryRow(const Loop& loop, double t, const typename Loop::State& x,
                                  const typename Loop::Stage& s) {
  const auto& plant = loop.plant();
  const auto& y = s.truth;
  std::vector<double> row = {t,
                             y.position.x,
                             y.position.y,
                             y.position.z,
                             y.velocity.x,
                             y.velocity.y,
                             y.velocity.z,
                             y.euler.x,
                             y.euler.y,
                             y.euler.z,
                             y.body_rates.x,
                             y.body_rates.y,
                             y.body_rates.z};
  for (int i = 0; i < 4; ++i) row.push_back(s.actuation.commanded[i]);
  for (int i = 0; i < 4; ++i) {
    row.push_back(plant.has_motor_lag() ? y.rotor_speeds[i] : std::sqrt(s.actuation.w2_applied[i]));
  }
  for (int i = 0; i < 4; ++i) row.push_back(s.reference.channel[i].value);
  if (!plant.disturbance().IsZero()) {
    for (double d : plant.disturbance().Evaluate(t)) row.push_back(d);
  }
  loop.controller().Columns(s.measurement(), s.reference, x.data() + Loop::kControllerOffset,
                            s.evaluation, &row);
  return row;
}

// Lane-wise divergence tests of one evaluation against the envelope, in
// the order they are reported.
template <typename T>
struct EnvelopeViolation {
  Mask<T> tilt, body_rate, altitude, horizontal;
  Mask<T> Any() const { return tilt || body_rate || altitude || horizontal; }
};

template <typename T>
EnvelopeViolation<T> CheckEnvelope(const Measurement<T>& y, const Envelope& env,
                                   double cos_max_tilt) {
  EnvelopeViolation<T> v;
  // Tilt beyond max_tilt_deg is R22 = cos(tilt) below cos(max_tilt_deg).
  v.tilt = y.rotation(2, 2) < T(cos_max_tilt);
  const T rate = T(env.max_body_rate);
  v.body_rate =
      (Abs(y.body_rates.x) > rate) || (Abs(y.body_rates.y) > rate) || (Abs(y.body_rates.z) > rate);
  v.altitude = (y.position.z < T(env.min_altitude)) || (y.position.z > T(env.max_altitude));
  const T h = T(env.max_horizontal);
  v.horizontal = (Abs(y.position.x) > h) || (Abs(y.position.y) > h);
  return v;
}

template <typename T>
const char* EnvelopeReason(const EnvelopeViolation<T>& v, int lane) {
  if (LaneMask<T>(v.tilt, lane)) return "tilt beyond the envelope's max_tilt_deg";
  if (LaneMask<T>(v.body_rate, lane)) return "body rate beyond max_body_rate";
  if (LaneMask<T>(v.altitude, lane)) return "altitude outside [min_altitude, max_altitude]";
  if (LaneMask<T>(v.horizontal, lane)) return "horizontal position beyond max_horizontal";
  return "";
}

// True in the lanes where every entry of x is finite: x - x is 0 for a
// finite x and NaN otherwise, and NaN survives the sum.
template <class State>
auto AllFinite(const State& x) {
  using T = typename State::value_type;
  T acc = T(0);
  for (const T& v : x) acc = acc + (v - v);
  return acc == T(0);
}

template <typename T>
Vec3<T> Broadcast(const Vec3<double>& v) {
  return {T(v.x), T(v.y), T(v.z)};
}
template <typename T>
Mat3<T> Broadcast(const Mat3<double>& m) {
  Mat3<T> r;
  for (int k = 0; k < 9; ++k) r.m[k] = T(m.m[k]);
  return r;
}

// The engine behind Simulate and SimulateLanes: one closed loop per lane of
// C::Scalar (one for double), in lock step. A lane that diverges
// is reported with its state at the last good step and then frozen: its
// state is held there, so it neither affects nor is affected by the others,
// and every lane's result equals the one-lane run bit for bit. The loop ends
// when every lane has diverged or at the horizon. `results` has one entry
// per lane. `signals`, when given, is the scenario's signal table
// (core/signal_table.h), used where it matches `references` and the plant's
// disturbance: the same values, computed once for every run.
template <class P, class C, class Initial>
requires Controller<C> && Plant<P, typename C::Scalar>
void SimulateLoop(const P& plant, const C& controller, const std::array<Signal, 4>& references,
                  const Initial& initial, const SimulationOptions& options,
                  const MeasurementNoise& noise, SimulationResult* results,
                  StepObserver* observer = nullptr, const SignalTable* signals = nullptr) {
  using T = typename C::Scalar;
  constexpr bool kScalar = std::is_same_v<T, double>;
  constexpr int kLanes = kLaneWidth<T>;
  options.Validate();
  if constexpr (!kScalar) {
    if (observer != nullptr)
      throw std::invalid_argument("SimulateLanes: SIMD lanes take no StepObserver");
    if (options.integrator != IntegratorKind::kRk4)
      throw std::invalid_argument(
          "SimulateLanes: SIMD lanes integrate with RK4 only (CVODE runs one lane)");
    if (options.record_every > 0)
      throw std::invalid_argument(
          "SimulateLanes: SIMD lanes record no trajectory (record_every must be 0)");
  }
  using Loop = ClosedLoop<P, C>;
  using State = typename Loop::State;
  using M = Mask<T>;
  constexpr int kOut = C::kNumOutputs;
  const auto wall_start = std::chrono::steady_clock::now();

  Loop loop(plant, controller, references);
  // Euler angles only where something reads them: the controller, or the
  // recorded trajectory (GAC's tuning runs skip their trigonometry).
  const bool record = options.record_every > 0;
  const bool euler = Loop::kControllerReadsEuler || record || observer != nullptr;
  loop.set_measure_euler(euler);
  loop.set_error_integrals(options.error_integrals);
  loop.UseSignalTable(signals, options.time_step);
  State x;
  typename Loop::DiscreteState disc;
  loop.SetInitialState(initial, &x, &disc);
  // Without the output-error integrals their integrands are 0 at every
  // stage: RK4 holds IAE, ISE and ITAE (at +0, where SetInitialState put
  // them) instead of adding zeros to them, the same bits for 3 n fewer
  // updates per stage.
  using CostLayout = typename Loop::CostLayout;
  const HeldStates held =
      options.error_integrals
          ? HeldStates{}
          : HeldStates{static_cast<size_t>(Loop::kCostOffset + CostLayout::kIae),
                       static_cast<size_t>(Loop::kCostOffset + CostLayout::kSaturated)};

  const std::array<double, kOut> final_refs =
      controller.OutputReferences(loop.SampleReference(options.horizon));
  std::array<BasicResponseTracker<T>, kOut> responses;
  for (int k = 0; k < kOut; ++k) {
    const SettlingBand band =
        options.settling_bands.empty() ? SettlingBand{} : options.settling_bands.at(k);
    responses[k] = BasicResponseTracker<T>(final_refs[k], band);
  }
  T peak_rotor_speed = T(0);
  for (int l = 0; l < kLanes; ++l) {
    SimulationResult& r = results[l];
    r = SimulationResult{};
    r.horizon = options.horizon;
    r.output_names = controller.OutputNames();
    r.integral_names = Loop::CostLayout::Names(r.output_names);
  }
  if constexpr (kScalar) {
    if (record) results[0].trajectory.columns = TrajectoryColumns(loop);
    if (observer != nullptr) observer->Begin(TrajectoryColumns(loop), options.time_step);
  }
  const double cos_max_tilt = std::cos(options.envelope.max_tilt_deg * M_PI / 180.0);

  const double dt = options.time_step;
  const long n_steps = options.NumSteps();
  const long per_sample =
      options.control_mode == ControlMode::kSampled ? options.StepsPerControlSample() : 0;
  std::optional<typename Loop::Hold> hold;
  typename Loop::Stage stage0, scratch;
  State last_good = x;
  M active = M(true);
  long cvode_rhs = 0;
  bool cvode_failed = false;     // CVODE gave up on this step (CvodeConvergenceError)
  bool cvode_projected = false;  // the controller's Project moved the state: restart CVODE

  // Called after the first evaluation of each step (at the step's start).
  // The peak rotor speed is the largest sqrt|w2_commanded| seen, kept as
  // the square root of the largest |w2_commanded| (peak_w2): sqrt is
  // correctly rounded and monotone, so max_i sqrt(a_i) = sqrt(max_i a_i)
  // exactly, and FMax drops a NaN either way. One square root where some
  // lane's peak grows, none otherwise (the rigid body's rotors never turn),
  // instead of four at every step.
  auto observe = [&, peak_w2 = T(0)](long k, double t, const State& state,
                                     const typename Loop::Stage& s, const M& on) mutable {
    for (int j = 0; j < kOut; ++j)
      responses[j].Add(t, s.outputs[j], on);  // Outputs(s.truth), computed once
    T w2 = Abs(s.actuation.w2_commanded[0]);
    for (int i = 1; i < 4; ++i) w2 = FMax(w2, Abs(s.actuation.w2_commanded[i]));
    const M grows = on && (w2 > peak_w2);  // false for NaN
    if (AnyTrue(grows)) {
      peak_w2 = Select(grows, w2, peak_w2);
      peak_rotor_speed = Sqrt(peak_w2);  // unchanged in the other lanes
    }
    if constexpr (kScalar) {
      const bool recorded = record && (k % options.record_every == 0 || k == n_steps);
      if (recorded || observer != nullptr) {
        std::vector<double> row = TrajectoryRow(loop, t, state, s);
        if (observer != nullptr) observer->Row(k, row);
        if (recorded) results[0].trajectory.rows.push_back(std::move(row));
      }
    }
  };
  // Held quantities for the next step: the unwrapped yaw and the rotor
  // speeds applied over this step (ideal motor). A rotor speed's square root
  // is taken again only where w2_applied changed: an equal nonzero double
  // has the same bits (and so the same root), and sqrt(+-0) = +-0, so zeros
  // are their own roots (the rigid body's rotors; a held control sample's
  // w2 repeats for its steps). NaN equals nothing, so it is recomputed.
  auto after_step = [&, last_w2 = std::array<T, 4>{T(NAN), T(NAN), T(NAN), T(NAN)},
                     last_root = std::array<T, 4>{}](const State& state,
                                                     const typename Loop::Stage& s0) mutable {
    if (euler) {
      if constexpr (UnwrapsYaw<P, T>)
        disc.psi_previous = plant.UnwrappedYaw(state.data(), disc.psi_previous);
      else
        disc.psi_previous =
            plant.Measure(state.data(), disc.psi_previous, disc.held_rotor_speeds).euler.z;
    }
    for (int i = 0; i < 4; ++i) {
      const T& w2 = s0.actuation.w2_applied[i];
      const M zero = w2 == T(0);
      if (!AllTrue(zero || w2 == last_w2[i])) {
        last_w2[i] = w2;
        last_root[i] = Sqrt(w2);
      }
      disc.held_rotor_speeds[i] = Select(zero, w2, last_root[i]);
    }
  };

  std::unique_ptr<CvodeIntegrator> cvode;
  MassProperties cvode_mass;
  if constexpr (kScalar) {
    if (options.integrator == IntegratorKind::kCvode) {
      cvode = std::make_unique<CvodeIntegrator>(
          Loop::kSize,
          [&](double t, const double* xv, double* xdot) {
            State xs, xd;
            std::copy(xv, xv + Loop::kSize, xs.begin());
            loop.Derivative(t, xs, disc, cvode_mass, &xd, &scratch);
            std::copy(xd.begin(), xd.end(), xdot);
            ++cvode_rhs;
          },
          options.cvode);
    }
  }

  // Sensor noise and delay: the true measurements of the last delay_steps + 1
  // step starts, and one random engine for this run's noise sequence (the
  // same draws for every lane: common random numbers).
  noise.Validate();
  const bool noisy = !noise.IsIdentity();
  std::vector<Measurement<T>> history(noisy ? noise.delay_steps + 1 : 0);
  std::mt19937_64 noise_rng(noise.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto draw = [&](double std) {
    return Vec3<double>{std * gauss(noise_rng), std * gauss(noise_rng), std * gauss(noise_rng)};
  };
  auto update_offset = [&](long k) {
    const Measurement<T> now = plant.Measure(x.data(), disc.psi_previous, disc.held_rotor_speeds);
    if (k == 0) std::fill(history.begin(), history.end(), now);
    history[k % history.size()] = now;
    const Measurement<T>& then = history[(k + 1) % history.size()];  // d steps ago
    MeasurementOffset<T>& o = disc.measurement_offset;
    o.active = true;
    o.position = then.position - now.position + Broadcast<T>(draw(noise.position_std));
    o.velocity = then.velocity - now.velocity + Broadcast<T>(draw(noise.velocity_std));
    o.body_rates = then.body_rates - now.body_rates + Broadcast<T>(draw(noise.body_rate_std));
    o.rotation =
        now.rotation.Transpose() * then.rotation * Broadcast<T>(Exp(draw(noise.attitude_std)));
  };

  // A lane that diverged at step k: its result, from the last good state.
  auto finish_diverged = [&](int l, long k, double when, const char* reason) {
    SimulationResult& r = results[l];
    r.diverged = true;
    r.divergence_time = when;
    r.divergence_reason = reason;
    r.steps = k + 1;
    r.final_time = when;
    for (int i = 0; i < Loop::kSize; ++i) r.final_state.push_back(LaneValue(last_good[i], l));
    r.integrals.assign(r.final_state.begin() + Loop::kCostOffset, r.final_state.end());
  };

  // Early stopping: the thread's rule, for runs that record nothing (a
  // recorded or observed run is wanted whole).
  EarlyStopRule* const stop_rule = record || observer != nullptr ? nullptr : ThreadEarlyStopRule();
  const long check_every = stop_rule != nullptr ? stop_rule->check_every() : 0;
  T stop_cutoff(0.0);
  if (stop_rule != nullptr) {
    std::array<double, kLanes> c;
    for (int l = 0; l < kLanes; ++l) c[l] = stop_rule->cutoff(l);
    stop_cutoff = PackLanes<T>(c.data());
  }
  // A lane stopped after step k: its result at t_{k+1}, not finished.
  auto finish_stopped = [&](int l, long k, double when) {
    SimulationResult& r = results[l];
    r.steps = k + 1;
    r.final_time = when;
    for (int i = 0; i < Loop::kSize; ++i) r.final_state.push_back(LaneValue(x[i], l));
    r.integrals.assign(r.final_state.begin() + Loop::kCostOffset, r.final_state.end());
  };

  long k = 0;
  for (; k < n_steps; ++k) {
    const double t = k * dt;
    if (noisy) update_offset(k);
    const MassProperties mass = plant.MassPropertiesAt(t + 0.5 * dt);
    if (per_sample > 0 && k % per_sample == 0) hold = loop.Sample(t, x, disc);
    const typename Loop::Hold* hold_ptr = hold ? &*hold : nullptr;

    if (!cvode) {
      Rk4Step(
          t, dt, &x,
          [&](double ts, const State& xs, State* xd, int stage) {
            loop.Derivative(ts, xs, disc, mass, xd, stage == 0 ? &stage0 : &scratch, hold_ptr,
                            stage == 0);
          },
          (k + 1) * dt,  // the next step's t exactly: its signals are then memoised
          held);
      plant.Project(x.data());
      // The controller's states with a bounded domain, the same way (ROAC's
      // estimates back on their projection bounds).
      if constexpr (ProjectsState<C>) controller.Project(x.data() + Loop::kControllerOffset);
    } else if constexpr (kScalar) {
      State xd;
      loop.Derivative(t, x, disc, mass, &xd, &stage0);
      const bool restart = k == 0 || mass.mass != cvode_mass.mass ||
                           mass.inertia != cvode_mass.inertia ||
                           (C::kUsesRotorSpeeds && !plant.has_motor_lag()) || cvode_projected;
      cvode_projected = false;
      cvode_mass = mass;
      if (restart) cvode->Reset(t, x.data());
      try {
        cvode->AdvanceTo(t + dt, x.data());
      } catch (const CvodeConvergenceError&) {
        // Only CVODE's own failure to integrate is divergence; what the plant
        // or the controller threw inside the right-hand side propagates.
        cvode_failed = true;
        x.fill(std::numeric_limits<double>::quiet_NaN());  // reported as divergence below
      }
      if constexpr (ProjectsState<C>) {
        // A state put back on a bound is a new initial value for CVODE.
        const State before = x;
        controller.Project(x.data() + Loop::kControllerOffset);
        for (int i = 0; i < Loop::kSize; ++i)
          cvode_projected = cvode_projected || !(x[i] == before[i]);
      }
    }
    observe(k, t, last_good, stage0, active);
    // The envelope is checked on the state at t (its measurement is at hand),
    // finiteness on the state at t + dt; either way the run keeps the state
    // at t, the last one known good.
    const EnvelopeViolation<T> envelope =
        CheckEnvelope(stage0.truth, options.envelope, cos_max_tilt);
    const M outside = envelope.Any();
    const M not_finite = !AllFinite(x);
    const M stopped = active && (outside || not_finite);
    if (AnyTrue(stopped)) {
      for (int l = 0; l < kLanes; ++l) {
        if (!LaneMask<T>(stopped, l)) continue;
        if (LaneMask<T>(outside, l)) {
          finish_diverged(l, k, t, EnvelopeReason(envelope, l));
        } else {
          finish_diverged(l, k, t + dt,
                          cvode_failed ? "CVODE could not integrate the step (convergence failure)"
                                       : "non-finite state");
        }
      }
      active = active && !stopped;
      if (!AnyTrue(active)) {
        ++k;
        break;
      }
    }
    if (check_every > 0 && (k + 1) % check_every == 0) {
      // x is finite in every active lane here (checked above).
      std::array<T, kOut> settling;
      for (int j = 0; j < kOut; ++j) settling[j] = responses[j].settling().settling_time();
      const T bound =
          CostLowerBoundLanes<T>(stop_rule->cost(), &x[Loop::kCostOffset], settling.data(), kOut);
      const M ask = active && bound >= stop_cutoff;
      if (AnyTrue(ask)) {
        std::array<double, kLanes> stop_now{};  // 1 where the lane stops
        bool any_stop = false;
        for (int l = 0; l < kLanes; ++l) {
          if (!LaneMask<T>(ask, l)) continue;
          if (stop_rule->ShouldStop(l, t + dt, LaneValue(bound, l))) {
            finish_stopped(l, k, t + dt);
            stop_now[l] = 1.0;
            any_stop = true;
          }
        }
        if (any_stop) {
          const M early = PackLanes<T>(stop_now.data()) > T(0.5);
          active = active && !early;
          if (!AnyTrue(active)) {
            ++k;
            break;
          }
        }
      }
    }
    if constexpr (!kScalar) {
      // Frozen lanes hold their last good state.
      if (!AllTrue(active))
        for (int i = 0; i < Loop::kSize; ++i) x[i] = Select(active, x[i], last_good[i]);
    }
    const auto psi_before = disc.psi_previous;
    const auto held_before = disc.held_rotor_speeds;
    after_step(x, stage0);
    if constexpr (!kScalar) {
      disc.psi_previous = Select(active, disc.psi_previous, psi_before);
      for (int i = 0; i < 4; ++i)
        disc.held_rotor_speeds[i] = Select(active, disc.held_rotor_speeds[i], held_before[i]);
    }
    last_good = x;
  }

  // The lanes that reached the horizon: the state at the final time,
  // evaluated once more for the last sample.
  if (AnyTrue(active)) {
    const double final_time = n_steps * dt;
    State xd;
    loop.Derivative(final_time, x, disc, plant.MassPropertiesAt(final_time), &xd, &stage0);
    observe(n_steps, final_time, x, stage0, active);
    for (int l = 0; l < kLanes; ++l) {
      if (!LaneMask<T>(active, l)) continue;
      SimulationResult& r = results[l];
      r.steps = n_steps;
      r.final_time = final_time;
      for (int i = 0; i < Loop::kSize; ++i) r.final_state.push_back(LaneValue(x[i], l));
      r.integrals.assign(r.final_state.begin() + Loop::kCostOffset, r.final_state.end());
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (int l = 0; l < kLanes; ++l) {
    SimulationResult& r = results[l];
    for (int j = 0; j < kOut; ++j) r.responses.push_back(responses[j].Lane(l));
    r.peak_rotor_speed = LaneValue(peak_rotor_speed, l);
    r.rhs_evaluations = cvode ? cvode_rhs : 4 * r.steps;
    r.wall_time_s = wall / kLanes;
  }
}

}  // namespace internal

// Simulates the closed loop of `plant` and `controller` tracking `references`
// (z, phi, theta, psi) from `initial`. Throws std::invalid_argument for bad
// options; never returns NaN in its indices (a run that goes non-finite is
// reported as diverged, with the integrals as they were before).
// `observer`, when given, sees every step's row (StepObserver); `signals`,
// the scenario's signal table (core/signal_table.h), saves evaluating the
// signals again in every run. Neither changes anything in the result.
template <class P, class C, class Initial>
requires Controller<C> && Plant<P, typename C::Scalar> SimulationResult Simulate(
    const P& plant, const C& controller, const std::array<Signal, 4>& references,
    const Initial& initial, const SimulationOptions& options, const MeasurementNoise& noise = {},
    StepObserver* observer = nullptr, const SignalTable* signals = nullptr) {
  static_assert(std::is_same_v<typename C::Scalar, double>,
                "Simulate runs one simulation; SIMD lanes go through SimulateLanes");
  SimulationResult result;
  internal::SimulateLoop(plant, controller, references, initial, options, noise, &result, observer,
                         signals);
  return result;
}

// The batched engine: one closed loop per lane of C::Scalar (a
// SIMD batch, core/simd.h), the lanes differing in the controller's gains.
// Result i equals Simulate with lane i's gains bit for bit, divergence
// included. RK4 only, and no trajectory (record_every = 0): throws
// std::invalid_argument otherwise. `signals` as for Simulate.
template <class P, class C, class Initial>
requires Controller<C> && Plant<P, typename C::Scalar>
    std::array<SimulationResult, kLaneWidth<typename C::Scalar>> SimulateLanes(
        const P& plant, const C& controller, const std::array<Signal, 4>& references,
        const Initial& initial, const SimulationOptions& options,
        const MeasurementNoise& noise = {}, const SignalTable* signals = nullptr) {
  std::array<SimulationResult, kLaneWidth<typename C::Scalar>> results;
  internal::SimulateLoop(plant, controller, references, initial, options, noise, results.data(),
                         nullptr, signals);
  return results;
}

}  // namespace quadtune
