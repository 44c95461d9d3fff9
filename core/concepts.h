// What the closed loop (core/closed_loop.h) and the simulator
// (core/simulator.h) require of a plant and of a controller, as C++20
// concepts, and the optional forms they use where present, each as a named
// concept. A type that breaks a contract fails to compile with the
// concept's name in the message, not deep inside the simulator.
//
// Both are templated on the scalar T: double for one run, a SIMD batch
// (core/simd.h) for several lanes in lock step. Everything a plant or a
// controller computes must be lane-wise, so that every lane of a batch equals
// its one-lane run bit for bit.
//
// The reference implementations: QuadrotorPlant (core/quadrotor_plant.h) and
// BaselineController (core/baseline_controller.h). docs/extending.md shows
// how to add one.
#pragma once

#include <array>
#include <concepts>
#include <string>
#include <vector>

#include "quadtune/core/disturbance.h"
#include "quadtune/core/measurement.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

struct InitialCondition;  // core/quadrotor_plant.h

// ---------------------------------------------------------------------------
// Plant<P, T>: the vehicle's dynamics with state x (P::kStateSize values).
//
//   static constexpr int kStateSize;
//   void SetInitialState(const InitialCondition&, T* x) const;
//   MassProperties MassPropertiesAt(double t) const;   // the schedule applied
//   Actuation<T> Actuate(const Wrench<T>& command) const;  // allocation, saturation
//   // x' with the disturbance's value d at t, disturbance().Evaluate(t),
//   // given (the closed loop evaluates it once for the stages sharing t):
//   void Derivative(double t, const T* x, const Actuation<T>&, const MassProperties&,
//                   const std::array<double, 4>& d, T* xdot) const;
//   void Project(T* x) const;  // back onto the state's manifold after a step
//   // The identity measurement; psi_previous is the unwrapped yaw of the last
//   // step, held the rotor speeds applied over it (ideal motor):
//   Measurement<T> Measure(const T* x, const T& psi_previous,
//                          const std::array<T, 4>& held) const;
//   ActuatorCostConstants ActuatorCost() const;        // for the running cost
//   double TrimThrust(const MassProperties&) const;    // effort measured from it
//   double InitialRotorSpeed() const;
//   bool has_motor_lag() const;
//   const Disturbance& disturbance() const;
//   const VehicleParams& params() const;
template <class P, typename T = double>
concept Plant = requires(const P& p, const InitialCondition& ic, double t, const T* x, T* x_out,
                         const Wrench<T>& command, const Actuation<T>& actuation,
                         const MassProperties& mass, const std::array<double, 4>& d,
                         const T& psi_previous, const std::array<T, 4>& held) {
  { P::kStateSize } -> std::convertible_to<int>;
  p.SetInitialState(ic, x_out);
  { p.MassPropertiesAt(t) } -> std::convertible_to<MassProperties>;
  { p.Actuate(command) } -> std::convertible_to<Actuation<T>>;
  p.Derivative(t, x, actuation, mass, d, x_out);
  p.Project(x_out);
  { p.Measure(x, psi_previous, held) } -> std::convertible_to<Measurement<T>>;
  { p.ActuatorCost() } -> std::convertible_to<ActuatorCostConstants>;
  { p.TrimThrust(mass) } -> std::convertible_to<double>;
  { p.InitialRotorSpeed() } -> std::convertible_to<double>;
  { p.has_motor_lag() } -> std::convertible_to<bool>;
  { p.disturbance() } -> std::convertible_to<const Disturbance&>;
  { p.params() } -> std::convertible_to<const VehicleParams&>;
};

// Optional: Measure written into *out (every field), no temporary to copy.
template <class P, typename T = double>
concept MeasuresInPlace = requires(const P& p, const T* x, const T& psi_previous,
                                   const std::array<T, 4>& held, Measurement<T>* out) {
  p.Measure(x, psi_previous, held, out);
};

// Optional: the in-place Measure with a with_euler flag; false leaves the
// Euler angles and their rates at 0 (their trigonometry is most of a
// measurement), for a run where nothing reads them (ReadsEulerAngles).
template <class P, typename T = double>
concept MeasuresWithoutEuler = requires(const P& p, const T* x, const T& psi_previous,
                                        const std::array<T, 4>& held, Measurement<T>* out) {
  p.Measure(x, psi_previous, held, out, true);
};

// Optional: Measure(x, psi_previous, held).euler.z alone, bit for bit (the yaw
// the simulator holds between steps): one atan2, not a whole measurement.
template <class P, typename T = double>
concept UnwrapsYaw = requires(const P& p, const T* x, const T& psi_previous) {
  { p.UnwrappedYaw(x, psi_previous) } -> std::convertible_to<T>;
};

// Optional: Actuate written into *out.
template <class P, typename T = double>
concept ActuatesInPlace = requires(const P& p, const Wrench<T>& command, Actuation<T>* out) {
  p.Actuate(command, out);
};

// ---------------------------------------------------------------------------
// Controller<C>: an immutable object templated on its scalar (its gains may
// differ lane by lane). Everything that changes during a run (adaptive
// estimates, observer states) is a flat block xc of kStateSize values that
// the simulator owns and integrates with the plant.
//
//   using Scalar = T;
//   static constexpr int kStateSize;         // continuous controller states
//   static constexpr int kNumOutputs;        // regulated outputs, in the cost
//   static constexpr bool kUsesRotorSpeeds;  // reads Measurement::rotor_speeds
//   struct Evaluation { Wrench<T> command; ... };  // cached for Derivative
//   void SetInitialState(T* xc) const;
//   Evaluation Evaluate(double t, const Measurement<T>&, const ReferenceSample&,
//                       const T* xc) const;
//   // xc' seeing the applied (clipped) inputs:
//   void Derivative(double t, const Measurement<T>&, const ReferenceSample&, const T* xc,
//                   const Evaluation&, const Actuation<T>&, T* xc_dot) const;
//   std::array<T, kNumOutputs> Outputs(const Measurement<T>&) const;
//   std::array<double, kNumOutputs> OutputReferences(const ReferenceSample&) const;
//   std::vector<std::string> OutputNames() const;
//   // Extra trajectory columns (read in double runs only):
//   std::vector<std::string> ColumnNames() const;
//   void Columns(const Measurement<T>&, const ReferenceSample&, const T* xc,
//                const Evaluation&, std::vector<double>* out) const;
template <class C>
concept Controller = requires {
  typename C::Scalar;
}
&&requires(const C& c, double t, const Measurement<typename C::Scalar>& y, const ReferenceSample& r,
           const typename C::Scalar* xc, typename C::Scalar* xc_out,
           const typename C::Evaluation& ev, const Actuation<typename C::Scalar>& actuation,
           std::vector<double>* columns) {
  { C::kStateSize } -> std::convertible_to<int>;
  { C::kNumOutputs } -> std::convertible_to<int>;
  { C::kUsesRotorSpeeds } -> std::convertible_to<bool>;
  { ev.command } -> std::convertible_to<Wrench<typename C::Scalar>>;
  c.SetInitialState(xc_out);
  { c.Evaluate(t, y, r, xc) } -> std::convertible_to<typename C::Evaluation>;
  c.Derivative(t, y, r, xc, ev, actuation, xc_out);
  { c.Outputs(y) } -> std::convertible_to<std::array<typename C::Scalar, C::kNumOutputs>>;
  { c.OutputReferences(r) } -> std::convertible_to<std::array<double, C::kNumOutputs>>;
  { c.OutputNames() } -> std::convertible_to<std::vector<std::string>>;
  { c.ColumnNames() } -> std::convertible_to<std::vector<std::string>>;
  c.Columns(y, r, xc, ev, columns);
};

// Optional: Evaluate written into *out (the closed loop prefers it: a batch's
// Evaluation can be kilobytes, and this form copies none).
template <class C>
concept EvaluatesInPlace = requires(const C& c, double t, const Measurement<typename C::Scalar>& y,
                                    const ReferenceSample& r, const typename C::Scalar* xc,
                                    typename C::Evaluation* out) {
  c.Evaluate(t, y, r, xc, out);
};

// Optional: states with a bounded domain put back into it after each step
// (ROAC's estimates onto their projection bounds), as the plant's Project.
template <class C>
concept ProjectsState = requires(const C& c, typename C::Scalar* xc) {
  c.Project(xc);
};

// Whether the controller reads Measurement::euler and euler_rates. A
// controller says it does not with `static constexpr bool kReadsEulerAngles
// = false` (GAC, which works on R itself); one that says nothing reads them.
// Where nothing else reads them either, the plant skips their trigonometry
// (MeasuresWithoutEuler).
template <class C>
concept DeclaresEulerAngleUse = requires {
  { C::kReadsEulerAngles } -> std::convertible_to<bool>;
};
template <class C>
concept ReadsEulerAngles = !DeclaresEulerAngleUse<C> || (C::kReadsEulerAngles == true);

// x' of `plant` with its own disturbance evaluated at t: the form of
// Plant::Derivative for a caller outside the closed loop (which evaluates the
// disturbance once for the stages that share t).
template <class P, typename T>
void PlantDerivative(const P& plant, double t, const T* x, const Actuation<T>& actuation,
                     const MassProperties& mass, T* xdot) {
  plant.Derivative(t, x, actuation, mass, plant.disturbance().Evaluate(t), xdot);
}

}  // namespace quadtune
