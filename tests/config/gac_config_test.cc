// The GAC section's reader (config/gac_config.cc): cone axes, angles,
// domains and the desired attitude, with located refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "quadtune/config/controller_configs.h"
#include "quadtune/config/run_config.h"
#include "quadtune/core/so3.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

config::RunConfig Parse(const std::string& gac_section, const std::string& plant = "rigid_body") {
  const std::string text = "name: t\nplant:\n  model: " + plant +
                           "\nsimulation:\n  horizon: 1.0\ncontroller:\n  type: gac\n  gac:\n" +
                           gac_section;
  return config::ParseRunConfig(text, "test.yaml");
}

TEST(GacConfig, NormalisesConeAxesAndWarnsWhenTheNormIsOff) {
  ::testing::internal::CaptureStderr();
  const config::RunConfig rc =
      Parse("    constraints:\n      - {v: [0.174, -0.934, -0.034], theta_deg: 40}\n");
  const std::string warning = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(warning.find("controller.gac.constraints[0].v has norm 0.950"), std::string::npos)
      << warning;
  const GacCone& cone = std::get<GacSpec>(rc.controller).settings.geometry.cones[0];
  EXPECT_NEAR(Norm(cone.v), 1.0, 1e-15);
  ::testing::internal::CaptureStderr();
  Parse("    constraints:\n      - {v: [0, 0.7071, 0.7071], theta_deg: 40}\n");  // norm 0.99999
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(GacConfig, RejectsZeroAxesBadAnglesAndDomainsOutsideTheirRanges) {
  EXPECT_THROW_MESSAGE(
      Parse("    constraints:\n      - {v: [0, 0, 0], theta_deg: 40}\n"),
      "test.yaml:\\d+:\\d+: controller.gac.constraints\\[0\\].v = .*must not be the zero vector");
  EXPECT_THROW_MESSAGE(Parse("    constraints:\n      - {v: [0, 1, 0], theta_deg: 95}\n"),
                       "controller.gac.constraints\\[0\\].theta_deg = 95: must be in \\(0, 90\\]");
  EXPECT_THROW_MESSAGE(Parse("    domain: {psi_bar: 1.9}\n"),
                       "controller.gac.domain.psi_bar = 1.9: must be in \\(0, 1.9\\)");
  EXPECT_THROW_MESSAGE(
      Parse("    constraints:\n      - {v: [0, 1, 0], theta_deg: 40}\n    domain: {beta: [0.8]}\n"),
      "controller.gac.domain.beta .*must be in \\(-1, cos theta_1");
  EXPECT_THROW_MESSAGE(Parse("    k_R: 0\n"), "controller.gac.k_R = 0: must be > 0");
  EXPECT_THROW_MESSAGE(Parse("    G: [1, 1, 0.5]\n"), "controller.gac.G .*distinct");
  EXPECT_THROW_MESSAGE(Parse("    constraints:\n      - {v: [1, 0, 0], theta_deg: 10}\n"),
                       "desired_attitude.*inside constraint 1");
  EXPECT_THROW_MESSAGE(Parse("    torque_limit: 0.1\n", "full"), "torque_limit.*rigid_body only");
  EXPECT_THROW_MESSAGE(Parse("    k_Rr: 1\n"), "k_Rr");  // unknown keys are errors
}

TEST(GacConfig, ReadsTheDesiredAttitudeInEachForm) {
  const Mat3<double> expected = Exp(Vec3<double>{0.0, 0.0, M_PI / 2});
  for (const std::string& form :
       {std::string("{euler_deg: [0, 0, 90]}"), std::string("{axis: [0, 0, 2], angle_deg: 90}"),
        std::string("{matrix: [0, -1, 0, 1, 0, 0, 0, 0, 1]}")}) {
    const config::RunConfig rc = Parse("    desired_attitude: " + form + "\n");
    EXPECT_TRUE(quadtune::testing::CompareMatrices(
        ToEigen(std::get<GacSpec>(rc.controller).settings.geometry.R_d), ToEigen(expected), 1e-12))
        << form;
  }
  EXPECT_THROW_MESSAGE(Parse("    desired_attitude: {matrix: [1, 0, 0, 0, 1, 0, 0, 0, 2]}\n"),
                       "must be a rotation matrix");
}

TEST(GacConfig, ReadsTheAltitudeLoopAndPlacesItsRefusalsAtTheirKeys) {
  const config::RunConfig rc = Parse(
      "    altitude: {kp_z: 5, kd_z: 4, ki_z: 1.5, integral_limit: 2, tilt_guard: 0.3, "
      "regulate_z: true}\n",
      "full");
  const GacSpec& spec = std::get<GacSpec>(rc.controller);
  EXPECT_EQ(spec.gains.kp_z, 5.0);
  EXPECT_EQ(spec.gains.kd_z, 4.0);
  EXPECT_EQ(spec.gains.ki_z, 1.5);
  EXPECT_EQ(spec.settings.altitude.integral_limit, 2.0);
  EXPECT_EQ(spec.settings.altitude.tilt_guard, 0.3);
  EXPECT_TRUE(spec.settings.altitude.regulate_z);
  // z regulated: a second output, with a position's settling floor.
  EXPECT_EQ(config::ControllerOutputNames(rc.controller),
            (std::vector<std::string>{"attitude_error", "z"}));
  ASSERT_EQ(rc.scenario.simulation.settling_bands.size(), 2u);
  EXPECT_EQ(rc.scenario.simulation.settling_bands[1].absolute_floor, 0.01);
  // Defaults: no integral action, 5 m/s^2 of clamp, attitude_error alone.
  const GacSpec plain = std::get<GacSpec>(Parse("    k_R: 0.4\n", "full").controller);
  EXPECT_EQ(plain.gains.ki_z, 0.0);
  EXPECT_EQ(plain.settings.altitude.integral_limit, 5.0);
  EXPECT_FALSE(plain.settings.altitude.regulate_z);
  EXPECT_EQ(config::ControllerOutputNames(Parse("    k_R: 0.4\n", "full").controller),
            (std::vector<std::string>{"attitude_error"}));

  EXPECT_THROW_MESSAGE(Parse("    altitude:\n      ki_z: -1\n", "full"),
                       "^test.yaml:10:13: controller.gac.altitude.ki_z = -1: must be >= 0$");
  EXPECT_THROW_MESSAGE(Parse("    altitude:\n      kd_z: 0\n", "full"),
                       "^test.yaml:10:13: controller.gac.altitude.kd_z = 0: must be > 0$");
  EXPECT_THROW_MESSAGE(
      Parse("    altitude:\n      integral_limit: -2\n", "full"),
      "^test.yaml:10:23: controller.gac.altitude.integral_limit = -2: must be > 0$");
  EXPECT_THROW_MESSAGE(Parse("    altitude:\n      regulate_z: 3\n", "full"),
                       "controller.gac.altitude.regulate_z");
  // The rigid body has no thrust: none of the loop's keys applies there.
  for (const char* key : {"ki_z: 1", "integral_limit: 1", "regulate_z: true"})
    EXPECT_THROW_MESSAGE(Parse(std::string("    altitude: {") + key + "}\n"),
                         "controller.gac.altitude.*applies to plant.model = full only");
}

}  // namespace
}  // namespace quadtune
