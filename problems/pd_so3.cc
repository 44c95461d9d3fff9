// The PD-on-SO(3) controller on the full plant or the attitude-only rigid
// body, for one run and for a batch of lanes, and its gains by name.
#include <stdexcept>

#include "quadtune/core/linearize.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/core/rigid_body_plant.h"
#include "quadtune/core/simd.h"
#include "quadtune/core/simulator.h"
#include "quadtune/problems/pd_so3_spec.h"

namespace quadtune {
namespace {

// Builds the plant for `scenario` and returns f(plant): the one place the
// plant model is chosen, shared by the scalar, lane and linearised paths.
template <class F>
auto WithPdSo3Plant(const Scenario& scenario, const PdSo3Spec& spec, F&& f) {
  spec.Validate();
  switch (scenario.plant_model) {
    case PlantModel::kRigidBody:
      return f(
          RigidBodyPlant(scenario.plant, scenario.schedule, scenario.disturbance, spec.rigid_body));
    case PlantModel::kFull:
      return f(QuadrotorPlant(scenario.plant, scenario.schedule, scenario.disturbance));
    case PlantModel::kDesign: break;
  }
  throw std::invalid_argument("Scenario '" + scenario.name +
                              "': the pd_so3 controller runs on plant.model rigid_body or full, "
                              "not " +
                              ToString(scenario.plant_model) +
                              " (the design model has Euler-angle torques)");
}

template <int W>
std::vector<SimulationResult> PdSo3Lanes(const Scenario& scenario,
                                         std::span<const PdSo3Spec* const> specs,
                                         const SimulationOptions& options) {
  using T = Lane<W>;
  for (const PdSo3Spec* s : specs) s->Validate();
  const int n = static_cast<int>(specs.size());
  PdSo3Gains<T> gains;
  gains.k_R = PackFrom<T>(n, [&](int l) { return specs[l]->gains.k_R; });
  gains.k_Omega = PackFrom<T>(n, [&](int l) { return specs[l]->gains.k_Omega; });
  gains.kp_z = PackFrom<T>(n, [&](int l) { return specs[l]->gains.kp_z; });
  gains.kd_z = PackFrom<T>(n, [&](int l) { return specs[l]->gains.kd_z; });
  const PdSo3Controller<T> controller(scenario.model, gains);
  return WithPdSo3Plant(scenario, *specs[0], [&](const auto& plant) {
    const auto r = SimulateLanes(plant, controller, scenario.references, scenario.initial, options,
                                 scenario.measurement, scenario.signal_table.get());
    return std::vector<SimulationResult>(r.begin(), r.begin() + n);
  });
}

double* Gain(PdSo3Gains<double>* g, const std::string& name) {
  if (name == "k_R") return &g->k_R;
  if (name == "k_Omega") return &g->k_Omega;
  if (name == "kp_z") return &g->kp_z;
  if (name == "kd_z") return &g->kd_z;
  std::string list;
  for (const auto& k : PdSo3GainNames()) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown pd_so3 gain '" + name + "'; known gains: " + list);
}

}  // namespace

SimulationResult SimulatePdSo3(const Scenario& scenario, const PdSo3Spec& spec,
                               const SimulationOptions& options, StepObserver* observer) {
  const PdSo3Controller<double> controller(scenario.model, spec.gains);
  return WithPdSo3Plant(scenario, spec, [&](const auto& plant) {
    return Simulate(plant, controller, scenario.references, scenario.initial, options,
                    scenario.measurement, observer, scenario.signal_table.get());
  });
}

Eigen::MatrixXd LinearizePdSo3(const Scenario& scenario, const PdSo3Spec& spec) {
  const PdSo3Controller<double> controller(scenario.model, spec.gains);
  return WithPdSo3Plant(scenario, spec, [&](const auto& plant) {
    return LinearizeClosedLoop(plant, controller, scenario.references, scenario.initial);
  });
}

std::vector<std::string> PdSo3GainNames() { return {"k_R", "k_Omega", "kp_z", "kd_z"}; }

void SetPdSo3Gain(PdSo3Spec* spec, const std::string& name, double value) {
  *Gain(&spec->gains, name) = value;
}

double GetPdSo3Gain(const PdSo3Spec& spec, const std::string& name) {
  PdSo3Gains<double> g = spec.gains;
  return *Gain(&g, name);
}

namespace internal {

bool PdSo3SpecsShareLanes(const PdSo3Spec& a, const PdSo3Spec& b) {
  const Vec3<double>&la = a.rigid_body.torque_limit, &lb = b.rigid_body.torque_limit;
  return la.x == lb.x && la.y == lb.y && la.z == lb.z;
}

std::vector<SimulationResult> SimulatePdSo3Lanes(const Scenario& scenario,
                                                 std::span<const PdSo3Spec* const> specs,
                                                 const SimulationOptions& options, int width) {
  return DispatchLaneWidth(width, [&]<int W>() { return PdSo3Lanes<W>(scenario, specs, options); });
}

}  // namespace internal
}  // namespace quadtune
