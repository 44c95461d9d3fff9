// What the simulator expects of a controller.
//
// A controller is an immutable object templated on the scalar type T (its
// gains may differ lane by lane). Everything that changes during a run (its
// adaptive estimates, observer states) is a flat block of kStateSize values
// that the simulator owns and integrates with the plant. The interface, as
// used by ClosedLoop (core/closed_loop.h):
//
//   using Scalar = T;
//   static constexpr int kStateSize;         // continuous controller states
//   static constexpr int kNumOutputs;        // outputs that enter the cost
//   static constexpr bool kUsesRotorSpeeds;  // reads Measurement::rotor_speeds
//   static constexpr bool kReadsEulerAngles; // optional (true if absent): reads
//                                            // Measurement::euler, euler_rates
//   struct Evaluation { Wrench<T> command; ... };   // cached for Derivative
//
//   void SetInitialState(T* xc) const;
//   Evaluation Evaluate(double t, const Measurement<T>&, const ReferenceSample&,
//                       const T* xc) const;
//   // optional: the same written into *out (ClosedLoop prefers it: no copy)
//   void Evaluate(double t, const Measurement<T>&, const ReferenceSample&,
//                 const T* xc, Evaluation* out) const;
//   void Derivative(double t, const Measurement<T>&, const ReferenceSample&,
//                   const T* xc, const Evaluation&, const Actuation<T>&,
//                   T* xc_dot) const;       // sees the applied (clipped) inputs
//   // optional: states with a bounded domain put back into it after each step
//   void Project(T* xc) const;
//   std::array<T, kNumOutputs> Outputs(const Measurement<T>&) const;
//   std::array<double, kNumOutputs> OutputReferences(const ReferenceSample&) const;
//   std::vector<std::string> OutputNames() const;
//   // Extra trajectory columns (double only):
//   std::vector<std::string> ColumnNames() const;
//   void Columns(const Measurement<T>&, const ReferenceSample&, const T* xc,
//                const Evaluation&, std::vector<double>* out) const;
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/measurement.h"

namespace quadtune {

// The regulated outputs shared by the Euler-angle controllers: z and the
// three ZYX angles, against the z, phi, theta, psi references.
inline std::vector<std::string> AltitudeAttitudeOutputNames() {
  return {"z", "phi", "theta", "psi"};
}

template <typename T>
std::array<T, 4> AltitudeAttitudeOutputs(const Measurement<T>& y) {
  return {y.position.z, y.euler.x, y.euler.y, y.euler.z};
}

inline std::array<double, 4> AltitudeAttitudeReferences(const ReferenceSample& r) {
  return {r.channel[0].value, r.channel[1].value, r.channel[2].value, r.channel[3].value};
}

}  // namespace quadtune
