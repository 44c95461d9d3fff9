// Controllers for tests of the plant and the simulator: they command a fixed
// wrench, so that the closed loop reduces to a known open-loop motion.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "quadtune/core/baseline_controller.h"
#include "quadtune/core/concepts.h"
#include "quadtune/core/controller.h"
#include "quadtune/core/rotors.h"

namespace quadtune::testing {

class ConstantWrenchController {
 public:
  using Scalar = double;
  static constexpr int kStateSize = 0;
  static constexpr int kNumOutputs = 4;
  static constexpr bool kUsesRotorSpeeds = false;
  struct Evaluation {
    Wrench<double> command{};
  };
  explicit ConstantWrenchController(const Wrench<double>& u) : u_(u) {}
  void SetInitialState(double*) const {}
  Evaluation Evaluate(double, const Measurement<double>&, const ReferenceSample&,
                      const double*) const {
    return {u_};
  }
  void Derivative(double, const Measurement<double>&, const ReferenceSample&, const double*,
                  const Evaluation&, const Actuation<double>&, double*) const {}
  std::array<double, 4> Outputs(const Measurement<double>& y) const {
    return AltitudeAttitudeOutputs(y);
  }
  std::array<double, 4> OutputReferences(const ReferenceSample& r) const {
    return AltitudeAttitudeReferences(r);
  }
  std::vector<std::string> OutputNames() const { return AltitudeAttitudeOutputNames(); }
  std::vector<std::string> ColumnNames() const { return {}; }
  void Columns(const Measurement<double>&, const ReferenceSample&, const double*, const Evaluation&,
               std::vector<double>*) const {}

 private:
  Wrench<double> u_;
};

}  // namespace quadtune::testing

namespace quadtune::testing {

// Hover thrust plus a roll torque A sin(w t); records the roll angle it
// measured, so tests can see what the measurement model delivered.
class SinusoidalTorqueController {
 public:
  using Scalar = double;
  static constexpr int kStateSize = 0;
  static constexpr int kNumOutputs = 4;
  static constexpr bool kUsesRotorSpeeds = false;
  struct Evaluation {
    Wrench<double> command{};
    double measured_phi = 0.0;
  };
  SinusoidalTorqueController(double thrust, double amplitude, double frequency)
      : thrust_(thrust), amplitude_(amplitude), frequency_(frequency) {}
  void SetInitialState(double*) const {}
  Evaluation Evaluate(double t, const Measurement<double>& y, const ReferenceSample&,
                      const double*) const {
    return {{thrust_, amplitude_ * std::sin(frequency_ * t), 0.0, 0.0}, y.euler.x};
  }
  void Derivative(double, const Measurement<double>&, const ReferenceSample&, const double*,
                  const Evaluation&, const Actuation<double>&, double*) const {}
  std::array<double, 4> Outputs(const Measurement<double>& y) const {
    return AltitudeAttitudeOutputs(y);
  }
  std::array<double, 4> OutputReferences(const ReferenceSample& r) const {
    return AltitudeAttitudeReferences(r);
  }
  std::vector<std::string> OutputNames() const { return AltitudeAttitudeOutputNames(); }
  std::vector<std::string> ColumnNames() const { return {"measured_phi"}; }
  void Columns(const Measurement<double>&, const ReferenceSample&, const double*,
               const Evaluation& ev, std::vector<double>* out) const {
    out->push_back(ev.measured_phi);
  }

 private:
  double thrust_, amplitude_, frequency_;
};

}  // namespace quadtune::testing

namespace quadtune::testing {

// The baseline controller's interface, wrapped so that Evaluate throws
// std::runtime_error("<message>") from time `throw_after` on: a controller
// whose failure must reach the caller, not be mistaken for divergence.
template <class Inner>
class ThrowingController : public Inner {
 public:
  ThrowingController(Inner inner, double throw_after, std::string message)
      : Inner(std::move(inner)), throw_after_(throw_after), message_(std::move(message)) {}
  template <typename... Args>
  auto Evaluate(double t, Args&&... args) const
      -> decltype(this->Inner::Evaluate(t, std::forward<Args>(args)...)) {
    if (t >= throw_after_) throw std::runtime_error(message_);
    return Inner::Evaluate(t, std::forward<Args>(args)...);
  }

 private:
  double throw_after_;
  std::string message_;
};

}  // namespace quadtune::testing

namespace quadtune::testing {

// The test controllers keep the contract the simulator states
// (core/concepts.h), so a change to it shows here first.
static_assert(Controller<ConstantWrenchController>);
static_assert(Controller<SinusoidalTorqueController>);
static_assert(Controller<ThrowingController<BaselineController<double>>>);
// The wrapper forwards only the copying Evaluate its inner controller has.
static_assert(!EvaluatesInPlace<ThrowingController<BaselineController<double>>>);

}  // namespace quadtune::testing
