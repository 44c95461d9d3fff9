// The altitude study of docs/roac.md: ROAC's closed loop linearised at hover
// (LinearizeAtHover, the linearisation `tune` writes to result.json) on
// configs/roac_setpoint.yaml, and the mode that makes z oscillate at Table
// 4.2's gains, as Gamma1, the observer and the adaptation change.
//
// The check against an independent truth: with the observer off and
// Gamma2 = 0, the altitude loop at hover reduces to
//   m s' = g m~ - K_D s,  m~' = -Gamma_m g s,  e' = -Lambda e + s
// (Y_11 = z_r'' + g -> g at hover), so its modes are -Lambda and the roots of
//   m lambda^2 + K_D lambda + Gamma_m g^2 = 0,
// with Gamma_m = Gamma1 (default law) or Gamma1 m^2 (normalised). The
// numerical linearisation of the full plant must find exactly these. The
// test prints the table docs/roac.md quotes:
//   build/tests/config/config_runs_tests --gtest_filter='RoacAltitudeModes*'
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/core/quadrotor_plant.h"
#include "quadtune/problems/simulate_controllers.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune {
namespace {

struct AltitudeMode {
  std::complex<double> lambda;  // the oscillatory altitude mode (Im > 0); 0 if none
  double share = 0.0;           // its eigenvector's weight on z, z' among the plant states
  std::vector<std::complex<double>> altitude;  // every mode with share > 0.5
};

// The modes whose eigenvectors lie mostly in z and z' (at level hover the
// altitude loop decouples from the attitude to first order), and among them
// the oscillatory one with the most weight there.
AltitudeMode FindAltitudeMode(const Eigen::MatrixXd& a) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, true);
  AltitudeMode m;
  const int z = QuadrotorPlant::kPosition + 2, vz = QuadrotorPlant::kVelocity + 2;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    const std::complex<double> l = es.eigenvalues()[k];
    const Eigen::VectorXcd v = es.eigenvectors().col(k);
    const double plant = v.head(QuadrotorPlant::kStateSize).squaredNorm();
    if (plant < 1e-300) continue;
    const double share = (std::norm(v[z]) + std::norm(v[vz])) / plant;
    if (share > 0.5 && l.imag() >= 0.0) m.altitude.push_back(l);
    if (l.imag() > 1e-6 && share > m.share) m.share = share, m.lambda = l;
  }
  return m;
}

config::RunConfig Setpoint(const std::vector<std::string>& overrides) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml",
                               overrides);
}

std::string Row(const std::string& label, const AltitudeMode& m) {
  char buf[256];
  if (m.lambda == std::complex<double>(0.0)) {
    std::snprintf(buf, sizeof buf, "| %s | none | - | - |", label.c_str());
  } else {
    std::snprintf(buf, sizeof buf, "| %s | %.4g %+.4gi | %.3g | %.3g |", label.c_str(),
                  m.lambda.real(), m.lambda.imag(), m.lambda.imag() / (2 * M_PI),
                  -m.lambda.real() / std::abs(m.lambda));
  }
  std::string s = buf;
  s += " real altitude modes:";
  for (const auto& l : m.altitude)
    if (std::fabs(l.imag()) <= 1e-6) {
      std::snprintf(buf, sizeof buf, " %.3g", l.real());
      s += buf;
    }
  return s;
}

TEST(RoacAltitudeModes, MatchTheReducedAltitudeLoopWithTheObserverOffAndGamma2Zero) {
  for (bool normalised : {false, true}) {
    for (double gamma1 : {0.05, 0.3, 1.2805, 4.8}) {
      const config::RunConfig rc = Setpoint({"controller.roac.gamma1=" + std::to_string(gamma1),
                                             "controller.roac.observer.enabled=false",
                                             "controller.roac.adapt_disturbance=false",
                                             std::string("controller.roac.adaptation.normalised=") +
                                                 (normalised ? "true" : "false")});
      const RoacSpec& spec = std::get<RoacSpec>(rc.controller);
      const AltitudeMode mode = FindAltitudeMode(LinearizeAtHover(rc.scenario, rc.controller));
      const double m = rc.scenario.model.mass, g = rc.scenario.model.g, k = spec.gains.k_d[0];
      const double gamma_m = gamma1 * (normalised ? m * m : 1.0);
      // m l^2 + k l + gamma_m g^2 = 0: complex roots for these gains.
      const double disc = k * k - 4.0 * m * gamma_m * g * g;
      ASSERT_LT(disc, 0.0);
      const std::complex<double> expected(-k / (2 * m), std::sqrt(-disc) / (2 * m));
      // Central differences at h ~ 1e-6: ~1e-8 relative on these entries.
      EXPECT_NEAR(mode.lambda.real(), expected.real(), 1e-5 * std::abs(expected))
          << "Gamma1 " << gamma1 << (normalised ? " normalised" : "");
      EXPECT_NEAR(mode.lambda.imag(), expected.imag(), 1e-5 * std::abs(expected))
          << "Gamma1 " << gamma1 << (normalised ? " normalised" : "");
      EXPECT_GT(mode.share, 0.99);  // an altitude mode, not an attitude one
    }
  }
}

// Prints the study's table (no assertion beyond the modes' existence): the
// oscillatory altitude mode at Table 4.2's Lambda and K_D for each Gamma1,
// with the observer on and off, with adaptation on and off, default and
// normalised law.
TEST(RoacAltitudeModes, PrintTheStudyTable) {
  std::printf("| case | lambda (1/s) | f (Hz) | zeta |\n|---|---|---|---|\n");
  for (bool normalised : {false, true}) {
    const std::string norm =
        std::string("controller.roac.adaptation.normalised=") + (normalised ? "true" : "false");
    for (bool observer : {true, false}) {
      const std::string obs =
          std::string("controller.roac.observer.enabled=") + (observer ? "true" : "false");
      for (double gamma1 : {0.05, 0.3, 1.2805, 4.8}) {
        const config::RunConfig rc =
            Setpoint({"controller.roac.gamma1=" + std::to_string(gamma1), obs, norm});
        const AltitudeMode m = FindAltitudeMode(LinearizeAtHover(rc.scenario, rc.controller));
        char label[128];
        std::snprintf(label, sizeof label, "%s, NDO %s, Gamma1 %g",
                      normalised ? "normalised" : "default", observer ? "on" : "off", gamma1);
        std::printf("%s\n", Row(label, m).c_str());
      }
      if (!normalised) {
        const config::RunConfig rc =
            Setpoint({"controller.roac.adapt_parameters=false", obs, norm});
        const AltitudeMode m = FindAltitudeMode(LinearizeAtHover(rc.scenario, rc.controller));
        std::printf(
            "%s\n",
            Row(std::string("adaptation off, NDO ") + (observer ? "on" : "off"), m).c_str());
      }
      // The scenario's own plant (mass and inertias 1.25 x nominal) instead
      // of the nominal one LinearizeAtHover uses: with the NDO's nominal H,
      // the observer is then inside the altitude loop. Level hover at the z
      // set point; the Jacobian's altitude block does not depend on where
      // m_hat and d_hat sit (their products with s and z_r'' vanish there).
      for (double gamma1 : {0.3, 1.2805, 4.8}) {
        config::RunConfig rc =
            Setpoint({"controller.roac.gamma1=" + std::to_string(gamma1), obs, norm});
        Scenario sc = rc.scenario;
        sc.initial = InitialCondition{};
        sc.initial.position = {0.0, 0.0, sc.references[0].Value(0.0)};
        sc.disturbance = Disturbance{};
        const AltitudeMode m =
            FindAltitudeMode(LinearizeRoac(sc, std::get<RoacSpec>(rc.controller)));
        char label[160];
        std::snprintf(label, sizeof label, "%s, NDO %s, Gamma1 %g, true plant 1.25 x nominal",
                      normalised ? "normalised" : "default", observer ? "on" : "off", gamma1);
        std::printf("%s\n", Row(label, m).c_str());
      }
    }
  }
}

}  // namespace
}  // namespace quadtune
