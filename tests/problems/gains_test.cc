// The gain layout (problems/gains.h): each name a tuning config may give
// reads and writes exactly the spec fields it names, scalar names set every
// axis, unknown names are refused with the known ones listed, and GAC's
// Lyapunov constraint is the bound function's own value.
#include "quadtune/problems/gains.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/core/gac_lyapunov_bound.h"

namespace quadtune {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// --- Baseline ---------------------------------------------------------------

// Every field of the baseline gains, flattened in a fixed order, so that a
// test can see which of them a SetGain changed.
std::vector<double> Fields(const BaselineGains& g) {
  return {g.kp_z,           g.kd_z,           g.kp_attitude[0], g.kp_attitude[1],
          g.kp_attitude[2], g.kd_attitude[0], g.kd_attitude[1], g.kd_attitude[2]};
}

TEST(BaselineGains, EachNameSetsExactlyTheFieldsItNames) {
  struct Case {
    std::string name;
    std::vector<int> fields;  // indices into Fields()
  };
  // The truth, from the header's list: per-axis names one entry, the
  // attitude names all three axes.
  const std::vector<Case> cases = {
      {"kp_z", {0}},
      {"kd_z", {1}},
      {"kp_phi", {2}},
      {"kp_theta", {3}},
      {"kp_psi", {4}},
      {"kd_phi", {5}},
      {"kd_theta", {6}},
      {"kd_psi", {7}},
      {"kp_attitude", {2, 3, 4}},
      {"kd_attitude", {5, 6, 7}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ControllerSpec spec = BaselineSpec{};
    const std::vector<double> before = Fields(std::get<BaselineSpec>(spec).gains);
    SetGain(&spec, c.name, 123.25);
    const std::vector<double> after = Fields(std::get<BaselineSpec>(spec).gains);
    for (int k = 0; k < static_cast<int>(after.size()); ++k) {
      const bool named = std::find(c.fields.begin(), c.fields.end(), k) != c.fields.end();
      EXPECT_EQ(after[k], named ? 123.25 : before[k]) << "field " << k;
    }
    EXPECT_EQ(GetGain(spec, c.name), 123.25);
  }
}

TEST(BaselineGains, GetReadsTheNamedEntryAndTheAttitudeNamesReadTheRollAxis) {
  BaselineSpec b;
  b.gains.kp_z = 1.5;
  b.gains.kd_z = 2.5;
  b.gains.kp_attitude = {10.0, 11.0, 12.0};
  b.gains.kd_attitude = {20.0, 21.0, 22.0};
  const ControllerSpec spec = b;
  EXPECT_EQ(GetGain(spec, "kp_z"), 1.5);
  EXPECT_EQ(GetGain(spec, "kd_z"), 2.5);
  EXPECT_EQ(GetGain(spec, "kp_phi"), 10.0);
  EXPECT_EQ(GetGain(spec, "kp_theta"), 11.0);
  EXPECT_EQ(GetGain(spec, "kp_psi"), 12.0);
  EXPECT_EQ(GetGain(spec, "kd_phi"), 20.0);
  EXPECT_EQ(GetGain(spec, "kd_theta"), 21.0);
  EXPECT_EQ(GetGain(spec, "kd_psi"), 22.0);
  EXPECT_EQ(GetGain(spec, "kp_attitude"), 10.0);
  EXPECT_EQ(GetGain(spec, "kd_attitude"), 20.0);
}

TEST(BaselineGains, NamesAreTheDocumentedListAndOthersAreRefused) {
  const ControllerSpec spec = BaselineSpec{};
  EXPECT_THAT(GainNames(spec), ElementsAre("kp_z", "kd_z", "kp_attitude", "kd_attitude", "kp_phi",
                                           "kp_theta", "kp_psi", "kd_phi", "kd_theta", "kd_psi"));
  ControllerSpec copy = spec;
  EXPECT_THAT([&] { SetGain(&copy, "kp_x", 1.0); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("unknown baseline gain 'kp_x'; known gains: kp_z, kd_z, kp_attitude, "
                            "kd_attitude, kp_phi, kp_theta, kp_psi, kd_phi, kd_theta, kd_psi")));
  EXPECT_THAT([&] { GetGain(spec, "Lambda"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown baseline gain 'Lambda'")));
  EXPECT_TRUE(GainConstraints(spec).empty());
}

// --- ROAC -------------------------------------------------------------------

// The four diagonal matrices of RoacGains, by the names the header gives.
Vec4<double>& RoacMatrix(RoacSpec& s, int m) {
  std::array<Vec4<double>*, 4> all = {&s.gains.lambda, &s.gains.gamma1, &s.gains.k_d,
                                      &s.gains.gamma2};
  return *all[m];
}

// A spec whose 16 entries are all different, so that a wrong index shows.
RoacSpec DistinctRoac() {
  RoacSpec s;
  for (int m = 0; m < 4; ++m)
    for (int a = 0; a < 4; ++a) RoacMatrix(s, m)[a] = 1.0 + 10.0 * m + a;
  return s;
}

TEST(RoacGains, ScalarNamesSetAllFourEntriesAndAxisNamesOne) {
  const char* matrices[4] = {"Lambda", "Gamma1", "K_D", "Gamma2"};
  const char* axes[4] = {"z", "phi", "theta", "psi"};
  for (int m = 0; m < 4; ++m) {
    // Scalar times the identity: every entry of that matrix, no other matrix.
    {
      SCOPED_TRACE(matrices[m]);
      ControllerSpec spec = DistinctRoac();
      SetGain(&spec, matrices[m], 0.75);
      RoacSpec expected = DistinctRoac();
      RoacMatrix(expected, m) = {0.75, 0.75, 0.75, 0.75};
      RoacSpec& got = std::get<RoacSpec>(spec);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(RoacMatrix(got, k), RoacMatrix(expected, k)) << k;
      EXPECT_EQ(GetGain(spec, matrices[m]), 0.75);
    }
    for (int a = 0; a < 4; ++a) {
      const std::string name = std::string(matrices[m]) + "_" + axes[a];
      SCOPED_TRACE(name);
      ControllerSpec spec = DistinctRoac();
      EXPECT_EQ(GetGain(spec, name), 1.0 + 10.0 * m + a);
      SetGain(&spec, name, -3.5);
      RoacSpec expected = DistinctRoac();
      RoacMatrix(expected, m)[a] = -3.5;
      RoacSpec& got = std::get<RoacSpec>(spec);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(RoacMatrix(got, k), RoacMatrix(expected, k)) << k;
    }
  }
  // A scalar name reads the z entry (they are all equal once it was set).
  EXPECT_EQ(GetGain(ControllerSpec{DistinctRoac()}, "K_D"), 21.0);
}

TEST(RoacGains, TheOtherSpecFieldsAreLeftAlone) {
  RoacSpec s = DistinctRoac();
  s.lower_factor = {0.5, 0.5, 0.5, 0.5};
  s.metrics_start = 1.25;
  ControllerSpec spec = s;
  for (const std::string& name : RoacGainNames()) SetGain(&spec, name, 2.0);
  const RoacSpec& got = std::get<RoacSpec>(spec);
  EXPECT_EQ(got.lower_factor, s.lower_factor);
  EXPECT_EQ(got.upper_factor, s.upper_factor);
  EXPECT_EQ(got.d_max, s.d_max);
  EXPECT_EQ(got.metrics_start, 1.25);
  EXPECT_EQ(got.anti_windup, s.anti_windup);
}

TEST(RoacGains, NamesAreTheFourMatricesThenEachAxisAndOthersAreRefused) {
  const ControllerSpec spec = RoacSpec{};
  std::vector<std::string> expected = {"Lambda", "Gamma1", "K_D", "Gamma2"};
  for (const char* m : {"Lambda", "Gamma1", "K_D", "Gamma2"})
    for (const char* a : {"z", "phi", "theta", "psi"}) expected.push_back(std::string(m) + "_" + a);
  EXPECT_EQ(GainNames(spec), expected);
  for (const char* bad : {"lambda", "Lambda_x", "Lambda_", "K", "kp_z"}) {
    ControllerSpec copy = spec;
    EXPECT_THAT([&] { SetGain(&copy, bad, 1.0); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(
                    "unknown roac gain '" + std::string(bad) + "'; known gains: Lambda, Gamma1")))
        << bad;
    EXPECT_THAT(
        [&] { GetGain(spec, bad); },
        ThrowsMessage<std::invalid_argument>(HasSubstr("unknown roac gain '" + std::string(bad))))
        << bad;
  }
  EXPECT_TRUE(GainConstraints(spec).empty());
}

// --- GAC --------------------------------------------------------------------

// A GAC spec whose bound is well defined: one cone 90 degrees from the
// sensor, psi_bar inside (0, h1 = 1.9).
GacSpec BoundedGac() {
  GacSpec s;
  s.gains = {0.5, 0.4, 0.3, 0.7};
  s.settings.geometry.AddCone({{0.0, 1.0, 0.0}, 30.0 * M_PI / 180.0});
  s.domain = GacDomain::FromMargins(1.2, s.settings.geometry.Cones(), {5.0 * M_PI / 180.0});
  return s;
}

// An inertia spread widely enough (lambda_m / lambda_M = 1/40) that at
// BoundedGac()'s gains the positivity limit c_max_V, not c_max_M, binds.
VehicleParams Model() {
  VehicleParams p;
  p.Ixx = 1e-3;
  p.Iyy = 9e-3;
  p.Izz = 4e-2;
  return p;
}

// The bound straight from core/gac_lyapunov_bound.h, with diag(Ixx, Iyy, Izz).
GacLyapunovBound BoundOf(const GacSpec& s, double c, const VehicleParams& p) {
  Mat3<double> inertia;
  inertia(0, 0) = p.Ixx;
  inertia(1, 1) = p.Iyy;
  inertia(2, 2) = p.Izz;
  return ComputeGacLyapunovBound(s.gains.k_R, s.gains.k_Omega, c, inertia, s.settings.geometry.G,
                                 s.settings.geometry.Cones(), s.settings.geometry.alpha, s.domain,
                                 s.bound_options);
}

TEST(GacGains, EachNameSetsItsOwnField) {
  GacSpec s = BoundedGac();
  ControllerSpec spec = s;
  SetGain(&spec, "k_R", 1.5);
  SetGain(&spec, "k_Omega", 2.5);
  SetGain(&spec, "c", 3.5);
  SetGain(&spec, "k_Delta", 4.5);
  SetGain(&spec, "kp_z", 5.5);
  SetGain(&spec, "kd_z", 6.5);
  SetGain(&spec, "ki_z", 7.5);
  const GacSpec& got = std::get<GacSpec>(spec);
  EXPECT_EQ(got.gains.kp_z, 5.5);
  EXPECT_EQ(got.gains.kd_z, 6.5);
  EXPECT_EQ(got.gains.ki_z, 7.5);
  EXPECT_EQ(got.gains.k_R, 1.5);
  EXPECT_EQ(got.gains.k_Omega, 2.5);
  EXPECT_EQ(got.gains.c, 3.5);
  EXPECT_EQ(got.gains.k_Delta, 4.5);
  EXPECT_FALSE(got.c_fraction.has_value());
  for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{{"k_R", 1.5},
                                                                               {"k_Omega", 2.5},
                                                                               {"c", 3.5},
                                                                               {"k_Delta", 4.5},
                                                                               {"kp_z", 5.5},
                                                                               {"kd_z", 6.5},
                                                                               {"ki_z", 7.5}})
    EXPECT_EQ(GetGain(spec, name), value) << name;
  // c_fraction is the reparameterisation's own field, not gains.c.
  SetGain(&spec, "c_fraction", 0.25);
  EXPECT_EQ(std::get<GacSpec>(spec).c_fraction, 0.25);
  EXPECT_EQ(std::get<GacSpec>(spec).gains.c, 3.5);
  EXPECT_EQ(GetGain(spec, "c_fraction"), 0.25);
  // Unset, it reads as the middle of (0, 1): where a tuning of it starts.
  EXPECT_EQ(GetGain(ControllerSpec{BoundedGac()}, "c_fraction"), 0.5);
}

TEST(GacGains, NamesAreTheDocumentedListAndOthersAreRefused) {
  const ControllerSpec spec = BoundedGac();
  EXPECT_THAT(GainNames(spec),
              ElementsAre("k_R", "k_Omega", "c", "k_Delta", "c_fraction", "kp_z", "kd_z", "ki_z"));
  ControllerSpec copy = spec;
  EXPECT_THAT(
      [&] { SetGain(&copy, "k_r", 1.0); },
      ThrowsMessage<std::invalid_argument>(HasSubstr(
          "unknown gac gain 'k_r'; known gains: k_R, k_Omega, c, k_Delta, c_fraction, kp_z, "
          "kd_z, ki_z")));
  EXPECT_THAT([&] { GetGain(spec, "Lambda"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown gac gain 'Lambda'")));
}

TEST(GacGains, TheLyapunovConstraintIsTheBoundFunctionsValue) {
  const std::vector<GainConstraint> constraints = GainConstraints(BoundedGac());
  ASSERT_EQ(constraints.size(), 1u);
  EXPECT_EQ(constraints[0].name, "lyapunov_c");
  const VehicleParams model = Model();
  // Both limits count: here c_max is the smaller, c_max_V.
  ASSERT_LT(BoundOf(BoundedGac(), 0.3, model).c_max_V, BoundOf(BoundedGac(), 0.3, model).c_max_M);
  for (double c : {0.01, 0.3, 5.0}) {
    GacSpec s = BoundedGac();
    s.gains.c = c;
    const GacLyapunovBound truth = BoundOf(s, c, model);
    const GainConstraintValue v = constraints[0].evaluate(s, model);
    EXPECT_EQ(v.value, c);
    EXPECT_EQ(v.limit, truth.c_max);  // bit for bit: the same function
    EXPECT_EQ(v.g(), c - truth.c_max);
    EXPECT_EQ(v.g() <= 0.0, truth.Satisfied()) << "c = " << c;
  }
  // Without the positivity limit, c_max_M alone.
  GacSpec m_only = BoundedGac();
  m_only.bound_options.include_positivity_limit = false;
  EXPECT_EQ(GainConstraints(m_only)[0].evaluate(m_only, model).limit,
            BoundOf(BoundedGac(), m_only.gains.c, model).c_max_M);
  // The limit depends on the model's inertia (lambda_M, lambda_m).
  VehicleParams heavier = model;
  heavier.Izz *= 3.0;
  EXPECT_NE(constraints[0].evaluate(BoundedGac(), heavier).limit,
            constraints[0].evaluate(BoundedGac(), model).limit);
}

TEST(GacGains, WithCFractionTheConstraintHoldsAtThatFractionOfTheBound) {
  GacSpec s = BoundedGac();
  s.c_fraction = 0.25;
  const VehicleParams model = Model();
  const GainConstraintValue v = GainConstraints(s)[0].evaluate(s, model);
  // c = 0.25 c_max, whatever gains.c says: the bound becomes a box.
  const double c_max = BoundOf(s, s.gains.c, model).c_max;
  EXPECT_EQ(v.value, 0.25 * c_max);
  EXPECT_EQ(v.limit, BoundOf(s, 0.25 * c_max, model).c_max);
  EXPECT_LT(v.g(), 0.0);
}

}  // namespace
}  // namespace quadtune
