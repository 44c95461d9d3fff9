// The ROAC section's reader (config/roac_config.cc): gain entries, the
// observer, the metrics window and the projection bounds, with located
// refusals, and the defaults it fills in.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "quadtune/config/run_config.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

// --- Config rules ----------------------------------------------------------

std::string RoacText(const std::string& roac_body, const std::string& extra = "") {
  return "name: t\n" + extra + "simulation: {horizon: 2.0}\ncontroller:\n  type: roac\n  roac:\n" +
         roac_body;
}

TEST(RoacConfig, RejectsNonPositiveGainEntriesWithALocatedMessage) {
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(RoacText("    lambda: -1\n"), "bad.yaml"),
                       R"(^bad\.yaml:6:\d+: controller\.roac\.lambda = -1: must be > 0)");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(RoacText("    gamma1: [1, 0, 1, 1]\n"), "bad.yaml"),
                       R"(^bad\.yaml:6:\d+: controller\.roac\.gamma1\[1\] = 0: must be > 0)");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(RoacText("    k_d: 0\n"), "bad.yaml"),
                       R"(bad\.yaml:6:\d+: controller\.roac\.k_d = 0: must be > 0)");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(RoacText("    gamma2: [1, 1, 1, -3]\n"), "bad.yaml"),
                       R"(controller\.roac\.gamma2\[3\] = -3: must be > 0)");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(RoacText("    lambda: [1, 2, 3]\n"), "bad.yaml"),
                       R"(controller\.roac\.lambda.*list of 4 numbers)");
}

TEST(RoacConfig, RejectsUnknownKeysAndBrokenCrossFieldRules) {
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(RoacText("    lamda: 1\n"), "bad.yaml"), "lamda");
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig(RoacText("    observer: {poles: [-1, 2]}\n"), "bad.yaml"),
      R"(controller\.roac\.observer\.poles\[1\] = 2)");
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig(RoacText("    observer: {poles: [-1, -2, -3]}\n"), "bad.yaml"),
      R"(observer\.poles.*list of 2 .* or 8)");
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig(
          RoacText("    observer: {poles: [-1, -2], gains: [1, 1, 1, 1, 1, 1, 1, 1]}\n"),
          "bad.yaml"),
      "either observer.poles or observer.gains");
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig(RoacText("    observer: {gains: [1, -5, 1, 1, 1, 1, 1, 1]}\n"),
                             "bad.yaml"),
      R"(observer\.gains.*must be stable.*l2\[0\] = -5)");
  EXPECT_THROW_MESSAGE(config::ParseRunConfig(RoacText("    metrics_window: [0, 3]\n"), "bad.yaml"),
                       R"(metrics_window.*at or before simulation\.horizon)");
  // The true mass (6 x nominal) must lie inside the projection bounds (5 x).
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig(RoacText("    projection: {upper_factor: 5}\n",
                                      "plant: {mass_factor: 6}\nvehicle: {w_max: 2000}\n"),
                             "bad.yaml"),
      R"(controller\.roac\.projection\.upper_factor = 5: the projection bounds must contain the true values.*true m = 3\.9)");
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig(RoacText("    projection: {lower_factor: 1.5}\n"), "bad.yaml"),
      "must contain the nominal value");
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig(RoacText("    adapt_disturbance: false\n    gamma2: 1\n"), "bad.yaml"),
      "adapt_disturbance is false");
}

TEST(RoacConfig, Gamma2DefaultsToZeroWithTheObserverOnAndScalarsFillTheDiagonal) {
  auto spec = [](const std::string& body) {
    return std::get<RoacSpec>(config::ParseRunConfig(RoacText(body), "t.yaml").controller);
  };
  const RoacSpec off = spec("    lambda: 2\n");
  EXPECT_EQ(off.gains.lambda, (Vec4<double>{2, 2, 2, 2}));
  EXPECT_EQ(off.gains.gamma2, (Vec4<double>{0.5, 0.5, 0.5, 0.5}));
  EXPECT_EQ(off.metrics_start, 1.0);  // the second half of the 2 s horizon
  EXPECT_EQ(off.metrics_end, 2.0);
  const RoacSpec on = spec("    observer: {enabled: true}\n");
  EXPECT_EQ(on.gains.gamma2, (Vec4<double>{0, 0, 0, 0}));
  const RoacSpec on_adaptive = spec("    observer: {enabled: true}\n    gamma2: [1, 2, 3, 4]\n");
  EXPECT_EQ(on_adaptive.gains.gamma2, (Vec4<double>{1, 2, 3, 4}));
  const RoacSpec frozen = spec("    adapt_parameters: false\n    k_d: [1, 2, 3, 4]\n");
  EXPECT_EQ(frozen.gains.gamma1, (Vec4<double>{0, 0, 0, 0}));
  EXPECT_EQ(frozen.gains.k_d, (Vec4<double>{1, 2, 3, 4}));
  // Poles -10, -15 by default: l1 = 25, l2 = 150 - w^2.
  EXPECT_EQ(on.observer.l1[0], 25.0);
  EXPECT_EQ(on.observer.l2[1], 150.0 - 9.0);
}

TEST(RoacNormalisedAdaptation, ConfigKeyDefaultsToFalseAndRejectsUnknownKeys) {
  const std::string path = std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml";
  EXPECT_FALSE(
      std::get<RoacSpec>(config::LoadRunConfig(path, {}).controller).normalised_adaptation);
  EXPECT_THROW_MESSAGE(config::LoadRunConfig(path, {"controller.roac.adaptation.normalized=true"}),
                       "normalized");
  EXPECT_THROW_MESSAGE(config::LoadRunConfig(path, {"controller.roac.adaptation.normalised=2"}),
                       "normalised");
}

}  // namespace
}  // namespace quadtune
