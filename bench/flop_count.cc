// Floating-point operations per closed-loop RK4 step, counted, not
// estimated: the physics is generic over its scalar type, so this program
// runs it on `Counted`, a double that adds one to a counter for every
// +, -, *, / and sqrt it performs, and two for every fused multiply-add
// (MulAdd, core/scalar.h), which it also counts on their own (comparisons,
// selects and sign flips are not counted: they are not arithmetic). The
// loop runs on the batched path with one lane, so it does exactly the
// arithmetic a SIMD lane does.
//
//   flop_count [CONFIG_DIR]
//
// prints {"roac": F, "gac": F, "roac_fmas": N, "gac_fmas": N} (flops and
// FMAs per step per lane) for
// roac_setpoint.yaml (full plant) and gac_tune.yaml (rigid body), 1 s at
// their configured step. `quadtune bench` runs it as a child and reports
// the fraction of the machine's peak its measured ns per step reach.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>

namespace quadtune::counting {

inline uint64_t g_flops = 0;  // single-threaded program; an fma counts 2
inline uint64_t g_fmas = 0;   // fused multiply-adds (each also 2 in g_flops)

struct Counted;

// The comparison result of Counted: a bool with the mask operators.
struct CountedMask {
  using batch_type = Counted;
  bool b = false;
  CountedMask() = default;
  explicit CountedMask(bool v) : b(v) {}
  friend CountedMask operator&&(CountedMask x, CountedMask y) { return CountedMask(x.b && y.b); }
  friend CountedMask operator||(CountedMask x, CountedMask y) { return CountedMask(x.b || y.b); }
  friend CountedMask operator!(CountedMask x) { return CountedMask(!x.b); }
  friend CountedMask operator==(CountedMask x, CountedMask y) { return CountedMask(x.b == y.b); }
};

struct Counted {
  double v = 0.0;
  Counted() = default;
  Counted(double x) : v(x) {}  // NOLINT: a constant becomes a scalar, as with a SIMD batch

  static Counted load_unaligned(const double* p) { return Counted(*p); }

  friend Counted operator+(Counted a, Counted b) { return ++g_flops, Counted(a.v + b.v); }
  friend Counted operator-(Counted a, Counted b) { return ++g_flops, Counted(a.v - b.v); }
  friend Counted operator*(Counted a, Counted b) { return ++g_flops, Counted(a.v * b.v); }
  friend Counted operator/(Counted a, Counted b) { return ++g_flops, Counted(a.v / b.v); }
  friend Counted operator-(Counted a) { return Counted(-a.v); }
  Counted& operator+=(Counted b) { return *this = *this + b; }
  Counted& operator-=(Counted b) { return *this = *this - b; }
  Counted& operator*=(Counted b) { return *this = *this * b; }
  Counted& operator/=(Counted b) { return *this = *this / b; }
  friend CountedMask operator<(Counted a, Counted b) { return CountedMask(a.v < b.v); }
  friend CountedMask operator<=(Counted a, Counted b) { return CountedMask(a.v <= b.v); }
  friend CountedMask operator>(Counted a, Counted b) { return CountedMask(a.v > b.v); }
  friend CountedMask operator>=(Counted a, Counted b) { return CountedMask(a.v >= b.v); }
  friend CountedMask operator==(Counted a, Counted b) { return CountedMask(a.v == b.v); }
  friend CountedMask operator!=(Counted a, Counted b) { return CountedMask(a.v != b.v); }
};

}  // namespace quadtune::counting

#include "quadtune/core/scalar.h"

namespace quadtune {

template <>
struct LaneOps<counting::Counted> {
  using T = counting::Counted;
  using M = counting::CountedMask;
  static constexpr int kWidth = 1;
  static T Select(const M& m, const T& a, const T& b) { return m.b ? a : b; }
  static T Abs(const T& x) { return T(std::fabs(x.v)); }
  static M SignBit(const T& x) { return M(std::signbit(x.v)); }
  static T Sqrt(const T& x) { return ++counting::g_flops, T(std::sqrt(x.v)); }
  static T Fma(const T& a, const T& b, const T& c) {
    counting::g_flops += 2;
    ++counting::g_fmas;
    return T(std::fma(a.v, b.v, c.v));
  }
  static T Round(const T& x) { return T(std::nearbyint(x.v)); }
  static M IsFinite(const T& x) { return M(std::isfinite(x.v)); }
  static bool Any(const M& m) { return m.b; }
  static bool All(const M& m) { return m.b; }
  static T Frexp(const T& x, T* exponent) {
    int e = 0;
    const double m = std::frexp(x.v, &e);
    *exponent = T(e);
    return T(m);
  }
  static T Pow2(const T& k) { return T(std::ldexp(1.0, static_cast<int>(k.v))); }
  static double Get(const T& x, int) { return x.v; }
  static bool GetMask(const M& m, int) { return m.b; }
};

}  // namespace quadtune

#include "quadtune/config/run_config.h"
#include "quadtune/core/gac_controller.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/roac_controller.h"
#include "quadtune/core/simulator.h"
#include "quadtune/core/so3.h"
#include "quadtune/problems/simulate_controllers.h"

namespace quadtune {
namespace {

using counting::Counted;

// Flops per step of `plant` + `controller` over the scenario's horizon.
struct Counts {
  double flops = 0.0;  // per step, an FMA counted as 2
  double fmas = 0.0;   // per step
};

// Flops and FMAs per step of `plant` + `controller` over rc's scenario's horizon.
template <class Plant, class Controller>
Counts FlopsPerStep(const config::RunConfig& rc, const Plant& plant, const Controller& controller) {
  const Scenario& scenario = rc.scenario;
  SimulationOptions options = scenario.simulation;
  options.record_every = 0;
  // As a tuning's batch runs (bench/harness.h TimeSteps): no output-error
  // integrals unless the cost reads them.
  options.error_integrals = ReadsErrorIntegrals(rc.cost);
  counting::g_flops = 0;
  counting::g_fmas = 0;
  const auto results = SimulateLanes(plant, controller, scenario.references, scenario.initial,
                                     options, scenario.measurement);
  if (results[0].diverged)
    throw std::runtime_error("flop_count: the run diverged; the count would be short");
  const double steps = static_cast<double>(results[0].steps);
  return {static_cast<double>(counting::g_flops) / steps,
          static_cast<double>(counting::g_fmas) / steps};
}

Counts RoacFlops(const config::RunConfig& rc) {
  const Scenario& s = rc.scenario;
  const RoacSpec& spec = std::get<RoacSpec>(rc.controller);
  RoacOptions o;  // as problems/simulate_roac.cc builds them
  o.bounds = spec.Bounds(s.model);
  o.observer = spec.observer;
  o.anti_windup = spec.anti_windup;
  o.min_tilt_cosine = spec.min_tilt_cosine;
  const Vec3<double> rates = EulerRatesFromBodyRates(s.initial.euler, s.initial.body_rates);
  o.initial_rates = {s.initial.velocity.z, rates.x, rates.y, rates.z};
  RoacGains<Counted> g;
  for (int i = 0; i < 4; ++i) {
    g.lambda[i] = spec.gains.lambda[i];
    g.gamma1[i] = spec.gains.gamma1[i];
    g.k_d[i] = spec.gains.k_d[i];
    g.gamma2[i] = spec.gains.gamma2[i];
  }
  const RoacController<Counted> controller(s.model, g, o);
  return FlopsPerStep(rc, QuadrotorPlant(s.plant, s.schedule, s.disturbance), controller);
}

Counts GacFlops(const config::RunConfig& rc) {
  const Scenario& s = rc.scenario;
  const GacSpec& spec = std::get<GacSpec>(rc.controller);
  GacSettings settings = spec.settings;
  settings.thrust_from_altitude_loop = false;
  const GacGains<double> resolved = spec.ResolvedGains(DiagonalInertia(s.model));
  GacGains<Counted> g;
  g.k_R = resolved.k_R;
  g.k_Omega = resolved.k_Omega;
  g.c = resolved.c;
  g.k_Delta = resolved.k_Delta;
  const GacController<Counted> controller(s.model, g, settings);
  return FlopsPerStep(rc, RigidBodyPlant(s.plant, s.schedule, s.disturbance, spec.rigid_body),
                      controller);
}

}  // namespace
}  // namespace quadtune

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(QUADTUNE_SOURCE_DIR) + "/configs";
  try {
    const std::vector<std::string> horizon = {"simulation.horizon=1.0"};
    const quadtune::Counts roac =
        quadtune::RoacFlops(quadtune::config::LoadRunConfig(dir + "/roac_setpoint.yaml", horizon));
    const quadtune::Counts gac =
        quadtune::GacFlops(quadtune::config::LoadRunConfig(dir + "/gac_tune.yaml", horizon));
    std::cout << "{\"roac\": " << roac.flops << ", \"gac\": " << gac.flops
              << ", \"roac_fmas\": " << roac.fmas << ", \"gac_fmas\": " << gac.fmas << "}\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "flop_count: " << e.what() << "\n";
    return 1;
  }
}
