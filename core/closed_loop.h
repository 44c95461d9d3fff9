// The continuous-time closed loop: plant + controller + running cost
// integrals as one state vector, with the controller evaluated at every
// derivative evaluation (every RK4 stage). This is the system the thesis
// analyses and simulates.
//
// What ClosedLoop and Simulate require of the plant and the controller is
// stated as the concepts Plant and Controller (core/concepts.h), with the
// optional in-place and yaw forms as named concepts used where present.
//
// Joint state X = [plant (P::kStateSize) | controller (kStateSize) |
// running cost integrals (RunningCostLayout)]. A few quantities change only
// between steps and are held during one (DiscreteState): the unwrapped yaw of
// the last step (so that psi stays continuous) and, with an ideal motor, the
// rotor speeds applied over the last step (see Measurement::rotor_speeds).
#pragma once

#include <array>
#include <optional>

#include "quadtune/core/concepts.h"
#include "quadtune/core/controller.h"
#include "quadtune/core/measurement_model.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/signal.h"
#include "quadtune/core/signal_table.h"
#include "quadtune/core/time_memo.h"

namespace quadtune {

template <class P, class C>
requires Controller<C> && Plant<P, typename C::Scalar>
class ClosedLoop {
 public:
  using T = typename C::Scalar;
  using Evaluation = typename C::Evaluation;
  using CostLayout = RunningCostLayout<C::kNumOutputs>;
  static constexpr int kPlantSize = P::kStateSize;
  static constexpr int kControllerSize = C::kStateSize;
  static constexpr int kControllerOffset = kPlantSize;
  static constexpr int kCostOffset = kPlantSize + kControllerSize;
  static constexpr int kSize = kCostOffset + CostLayout::kSize;
  using State = std::array<T, kSize>;

  struct DiscreteState {
    T psi_previous{};
    std::array<T, 4> held_rotor_speeds{};
    MeasurementOffset<T> measurement_offset;  // sensor noise and delay, held over a step
  };

  // Everything computed on the way to X' at one evaluation, for recording.
  struct Stage {
    Measurement<T> truth;               // the plant's true state, as a measurement
    Measurement<T> offset_measurement;  // with sensor noise/delay, when `offset`
    bool offset = false;
    // What the controller saw (no copy of the truth when there is no offset).
    const Measurement<T>& measurement() const { return offset ? offset_measurement : truth; }
    ReferenceSample reference;
    Evaluation evaluation;
    Actuation<T> actuation;
    std::array<T, C::kNumOutputs> outputs{};  // the regulated outputs of `truth`
  };

  // In sampled-data mode the controller's command and state derivative are
  // held between samples (zero-order hold): the plant sees a constant command
  // and the controller's states advance by forward Euler at the control rate.
  struct Hold {
    Evaluation evaluation;
    std::array<T, (kControllerSize > 0 ? kControllerSize : 1)> controller_rate{};
  };

  ClosedLoop(const P& plant, const C& controller, const std::array<Signal, 4>& references)
      : plant_(plant), controller_(controller), references_(references) {}

  // Whether the controller reads Measurement::euler and euler_rates
  // (ReadsEulerAngles: true where a controller does not say; GAC, which
  // works on R itself, says false).
  static constexpr bool kControllerReadsEuler = ReadsEulerAngles<C>;
  // With false, the stages' measurements carry no Euler angles (left at 0):
  // for a run where neither the controller nor a recorder reads them.
  void set_measure_euler(bool on) { measure_euler_ = on; }
  bool measure_euler() const { return measure_euler_; }
  // With false, the stages integrate no output errors (IAE, ISE, ITAE stay
  // 0) and the regulated outputs are evaluated only at a step's start
  // (SimulationOptions::error_integrals).
  void set_error_integrals(bool on) { error_integrals_ = on; }

  const P& plant() const { return plant_; }
  const C& controller() const { return controller_; }

  ReferenceSample SampleReference(double t) const { return SampleReferences(references_, t); }

  // Where the stages' signals come from: `table` (shared by every run of a
  // scenario, core/signal_table.h) at the times it holds, if it was built
  // from exactly this loop's references and disturbance at `time_step`;
  // direct evaluation (through the memo) otherwise. Either way the values
  // are the same bits. Returns whether the table is used.
  bool UseSignalTable(const SignalTable* table, double time_step) {
    signals_ = table != nullptr && table->Matches(references_, plant_.disturbance(), time_step)
                   ? table
                   : nullptr;
    return signals_ != nullptr;
  }

  template <typename InitialCondition>
  void SetInitialState(const InitialCondition& ic, State* x, DiscreteState* d) const {
    x->fill(T(0));
    plant_.SetInitialState(ic, x->data());
    controller_.SetInitialState(x->data() + kControllerOffset);
    d->held_rotor_speeds.fill(T(plant_.InitialRotorSpeed()));
    d->psi_previous = T(ic.euler.z);
  }

  // X' = f(t, X). `hold` is set in sampled-data mode. The stage is written
  // in place (a batch's Stage is kilobytes: no temporaries copied into it),
  // and the reference and disturbance come from the signal table or are
  // evaluated once per distinct t. `step_start`: this is a step's first
  // evaluation, whose stage the simulator reads (its outputs are then
  // always set; the other stages' only with error integrals on).
  void Derivative(double t, const State& x, const DiscreteState& d, const MassProperties& mp,
                  State* xdot, Stage* stage, const Hold* hold = nullptr,
                  bool step_start = true) const {
    Stage& s = *stage;
    MeasureInto(x.data(), d, &s.truth);
    s.offset = d.measurement_offset.active;
    if (s.offset) s.offset_measurement = ApplyOffset(s.truth, d.measurement_offset);
    const Measurement<T>& y = s.measurement();
    const SignalTable::Entry tabulated =
        signals_ != nullptr ? signals_->At(t) : SignalTable::Entry{};
    if (tabulated.reference != nullptr)
      s.reference = *tabulated.reference;
    else
      s.reference = reference_memo_.Get(t, [this](double ts) { return SampleReference(ts); });
    const T* xc = x.data() + kControllerOffset;
    T* xc_dot = xdot->data() + kControllerOffset;
    if (hold == nullptr) {
      EvaluateInto(t, y, s.reference, xc, &s.evaluation);
      ActuateInto(s.evaluation.command, &s.actuation);
      controller_.Derivative(t, y, s.reference, xc, s.evaluation, s.actuation, xc_dot);
    } else {
      s.evaluation = hold->evaluation;
      ActuateInto(s.evaluation.command, &s.actuation);
      for (int i = 0; i < kControllerSize; ++i) xc_dot[i] = hold->controller_rate[i];
    }
    const std::array<double, 4>& disturbance = tabulated.disturbance != nullptr
                                                   ? *tabulated.disturbance
                                                   : disturbance_memo_.Get(t, [this](double ts) {
                                                       return plant_.disturbance().Evaluate(ts);
                                                     });
    plant_.Derivative(t, x.data(), s.actuation, mp, disturbance, xdot->data());
    // The cost measures the true response, not what the sensors reported.
    if (error_integrals_ || step_start) s.outputs = controller_.Outputs(s.truth);
    const auto refs = controller_.OutputReferences(s.reference);
    RunningCostIntegrands<C::kNumOutputs>(t, s.actuation, plant_.ActuatorCost(),
                                          plant_.TrimThrust(mp), s.outputs, refs,
                                          xdot->data() + kCostOffset, error_integrals_);
  }

  // Evaluates the controller once for a sampled-data hold.
  Hold Sample(double t, const State& x, const DiscreteState& d) const {
    Hold h;
    const Measurement<T> truth = plant_.Measure(x.data(), d.psi_previous, d.held_rotor_speeds);
    const Measurement<T> y =
        d.measurement_offset.active ? ApplyOffset(truth, d.measurement_offset) : truth;
    const ReferenceSample r = SampleReference(t);
    const T* xc = x.data() + kControllerOffset;
    h.evaluation = controller_.Evaluate(t, y, r, xc);
    const Actuation<T> act = plant_.Actuate(h.evaluation.command);
    controller_.Derivative(t, y, r, xc, h.evaluation, act, h.controller_rate.data());
    return h;
  }

 private:
  // The in-place forms where the plant or controller has them, else a copy.
  void MeasureInto(const T* x, const DiscreteState& d, Measurement<T>* out) const {
    if constexpr (MeasuresWithoutEuler<P, T>)
      plant_.Measure(x, d.psi_previous, d.held_rotor_speeds, out, measure_euler_);
    else if constexpr (MeasuresInPlace<P, T>)
      plant_.Measure(x, d.psi_previous, d.held_rotor_speeds, out);
    else
      *out = plant_.Measure(x, d.psi_previous, d.held_rotor_speeds);
  }
  void ActuateInto(const Wrench<T>& command, Actuation<T>* out) const {
    if constexpr (ActuatesInPlace<P, T>)
      plant_.Actuate(command, out);
    else
      *out = plant_.Actuate(command);
  }
  void EvaluateInto(double t, const Measurement<T>& y, const ReferenceSample& r, const T* xc,
                    Evaluation* out) const {
    if constexpr (EvaluatesInPlace<C>)
      controller_.Evaluate(t, y, r, xc, out);
    else
      *out = controller_.Evaluate(t, y, r, xc);
  }

  const P& plant_;
  const C& controller_;
  std::array<Signal, 4> references_;
  bool measure_euler_ = true;
  bool error_integrals_ = true;
  const SignalTable* signals_ = nullptr;  // shared, immutable; null: evaluate directly
  // Per run (a ClosedLoop is not shared between threads): the signals at
  // the last two distinct stage times.
  mutable TimeMemo<ReferenceSample> reference_memo_;
  mutable TimeMemo<std::array<double, 4>> disturbance_memo_;
};

}  // namespace quadtune
