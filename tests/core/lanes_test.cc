// The batched engine against the scalar path: quadtune's math kernels
// against glibc, and every SIMD lane of ROAC, GAC and the baseline against
// the one-lane run, bit for bit, including lanes that diverge early; the
// cost evaluator at several lane widths and thread counts.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "config/run_config.h"
#include "core/simd.h"
#include "problems/cost_evaluator.h"
#include "problems/gains.h"
#include "problems/simulate_scenario.h"

namespace quadtune {
namespace {

// Units in the last place between a and the reference b.
double Ulps(double a, double b) {
  if (a == b) return 0.0;
  const double ulp = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

std::vector<int> BatchWidths() {
  std::vector<int> w;
  for (int width : SupportedLaneWidths())
    if (width > 1) w.push_back(width);
  return w;
}

TEST(MathKernels, AgreeWithGlibcWithinAFewUlpsOnThePhysicsRanges) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-20.0, 20.0), unit(-1.0, 1.0), positive(1e-6, 1e3);
  double sin_e = 0, cos_e = 0, tan_e = 0, atan2_e = 0, asin_e = 0, acos_e = 0, exp_e = 0, log_e = 0;
  for (int i = 0; i < 100000; ++i) {
    const double x = angle(rng), y = angle(rng), u = unit(rng), p = positive(rng);
    sin_e = std::max(sin_e, Ulps(Sin(x), std::sin(x)));
    cos_e = std::max(cos_e, Ulps(Cos(x), std::cos(x)));
    tan_e = std::max(tan_e, Ulps(Tan(x), std::tan(x)));
    atan2_e = std::max(atan2_e, Ulps(Atan2(y, x), std::atan2(y, x)));
    asin_e = std::max(asin_e, Ulps(Asin(u), std::asin(u)));
    acos_e = std::max(acos_e, Ulps(Acos(u), std::acos(u)));
    exp_e = std::max(exp_e, Ulps(Exp(x * 30.0), std::exp(x * 30.0)));
    log_e = std::max(log_e, Ulps(Log(p), std::log(p)));
  }
  // glibc is correctly rounded or within 1 ulp; Cephes' kernels are within
  // 1-2 ulp of the truth, tan (a quotient) and atan2 (a reflection) one more.
  EXPECT_LE(sin_e, 2.0);
  EXPECT_LE(cos_e, 2.0);
  EXPECT_LE(tan_e, 4.0);
  EXPECT_LE(atan2_e, 3.0);
  EXPECT_LE(asin_e, 2.0);
  EXPECT_LE(acos_e, 2.0);
  EXPECT_LE(exp_e, 2.0);
  EXPECT_LE(log_e, 2.0);
}

TEST(MathKernels, HandleTheSpecialValuesAsC99) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Atan2(0.0, -0.0), M_PI);
  EXPECT_EQ(Atan2(-0.0, -1.0), -M_PI);
  EXPECT_EQ(Atan2(1.0, 0.0), M_PI / 2);
  EXPECT_EQ(Atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(Log(0.0), -inf);
  EXPECT_TRUE(std::isnan(Log(-1.0)));
  EXPECT_EQ(Log(inf), inf);
  EXPECT_NEAR(Log(5e-320), std::log(5e-320), 1e-13);  // subnormal input
  EXPECT_EQ(Exp(1000.0), inf);
  EXPECT_EQ(Exp(-1000.0), 0.0);
  EXPECT_TRUE(std::isnan(Asin(1.5)));
  EXPECT_TRUE(std::isnan(Acos(-1.5)));
  EXPECT_EQ(Acos(1.0), 0.0);
}

template <int W>
void ExpectLanesEqualScalarKernels() {
  using T = Lane<W>;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-10.0, 10.0), unit(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    double x[W], y[W], u[W];
    for (int l = 0; l < W; ++l) x[l] = angle(rng), y[l] = angle(rng), u[l] = unit(rng);
    const T bx = PackLanes<T>(x), by = PackLanes<T>(y), bu = PackLanes<T>(u);
    const T sin = Sin(bx), cos = Cos(bx), tan = Tan(bx), atan2 = Atan2(by, bx), asin = Asin(bu),
            acos = Acos(bu), exp = Exp(bx), log = Log(Abs(by));
    for (int l = 0; l < W; ++l) {
      ASSERT_EQ(LaneValue(sin, l), Sin(x[l]));
      ASSERT_EQ(LaneValue(cos, l), Cos(x[l]));
      ASSERT_EQ(LaneValue(tan, l), Tan(x[l]));
      ASSERT_EQ(LaneValue(atan2, l), Atan2(y[l], x[l]));
      ASSERT_EQ(LaneValue(asin, l), Asin(u[l]));
      ASSERT_EQ(LaneValue(acos, l), Acos(u[l]));
      ASSERT_EQ(LaneValue(exp, l), Exp(x[l]));
      ASSERT_EQ(LaneValue(log, l), Log(std::fabs(y[l])));
    }
  }
}

TEST(MathKernels, EveryLaneEqualsTheScalarKernelBitForBit) {
  for (int w : BatchWidths())
    DispatchLaneWidth(w, []<int W>() { ExpectLanesEqualScalarKernels<W>(); });
}

// Bitwise equality of everything a simulation reports (the wall time aside).
void ExpectSameResult(const SimulationResult& lane, const SimulationResult& scalar,
                      const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(lane.diverged, scalar.diverged);
  EXPECT_EQ(lane.divergence_time, scalar.divergence_time);
  EXPECT_EQ(lane.divergence_reason, scalar.divergence_reason);
  EXPECT_EQ(lane.steps, scalar.steps);
  EXPECT_EQ(lane.final_time, scalar.final_time);
  EXPECT_EQ(lane.rhs_evaluations, scalar.rhs_evaluations);
  EXPECT_EQ(lane.integral_names, scalar.integral_names);
  EXPECT_EQ(lane.integrals, scalar.integrals);  // std::vector<double> ==: bitwise for non-NaN
  EXPECT_EQ(lane.final_state, scalar.final_state);
  EXPECT_EQ(lane.peak_rotor_speed, scalar.peak_rotor_speed);
  ASSERT_EQ(lane.responses.size(), scalar.responses.size());
  for (size_t k = 0; k < lane.responses.size(); ++k) {
    const ResponseTracker &a = lane.responses[k], &b = scalar.responses[k];
    EXPECT_EQ(a.settling().settled(), b.settling().settled());
    EXPECT_EQ(a.settling().settling_time(), b.settling().settling_time());
    EXPECT_EQ(a.overshoot_percent(), b.overshoot_percent());
    EXPECT_EQ(a.rise_time(lane.horizon), b.rise_time(scalar.horizon));
    EXPECT_EQ(a.peak_abs_error(), b.peak_abs_error());
  }
}

// Runs `specs` on lanes of every supported width (packs of `width`, the
// last one padded) and each alone on the scalar path, and compares.
int ExpectLanesMatchScalar(const Scenario& scenario, const std::vector<ControllerSpec>& specs) {
  SimulationOptions options = scenario.simulation;
  options.record_every = 0;
  std::vector<SimulationResult> scalar;
  int diverged = 0;
  for (const ControllerSpec& s : specs) {
    scalar.push_back(SimulateScenario(scenario, s, options));
    diverged += scalar.back().diverged;
  }
  for (int width : BatchWidths()) {
    for (size_t begin = 0; begin < specs.size(); begin += width) {
      std::vector<const ControllerSpec*> pack;
      for (size_t i = begin; i < std::min(specs.size(), begin + width); ++i)
        pack.push_back(&specs[i]);
      const std::vector<SimulationResult> lanes =
          SimulateScenarioLanes(scenario, pack, options, width);
      if (lanes.size() != pack.size()) {
        ADD_FAILURE() << "SimulateScenarioLanes returned " << lanes.size() << " results for "
                      << pack.size();
        return diverged;
      }
      for (size_t m = 0; m < pack.size(); ++m)
        ExpectSameResult(lanes[m], scalar[begin + m],
                         "width " + std::to_string(width) + ", spec " + std::to_string(begin + m));
    }
  }
  return diverged;
}

config::RunConfig Config(const std::string& name, std::vector<std::string> overrides) {
  return config::LoadRunConfig(std::string(QUADTUNE_SOURCE_DIR) + "/configs/" + name, overrides);
}

// Gains from tame to wild: the wild ones leave the envelope early, at
// different times, so frozen lanes sit beside running ones.
std::vector<ControllerSpec> Spread(const ControllerSpec& base,
                                   const std::vector<std::string>& names,
                                   const std::vector<std::vector<double>>& values) {
  std::vector<ControllerSpec> specs;
  for (const std::vector<double>& v : values) {
    ControllerSpec s = base;
    for (size_t i = 0; i < names.size(); ++i) SetGain(&s, names[i], v[i]);
    specs.push_back(s);
  }
  return specs;
}

TEST(Lanes, RoacLanesEqualTheScalarPathIncludingLanesThatDivergeEarly) {
  // A tight envelope (the start is at 10 deg of tilt) so that the gains that
  // swing wide leave it, each at its own time.
  const config::RunConfig rc =
      Config("roac_setpoint.yaml", {"simulation.horizon=1.5", "simulation.envelope.max_tilt_deg=16",
                                    "simulation.envelope.max_body_rate=0.8"});
  const std::vector<ControllerSpec> specs = Spread(rc.controller, {"Lambda", "Gamma1", "K_D"},
                                                   {{1.5, 1.3, 1.2},
                                                    {20.0, 20.0, 0.2},
                                                    {4.0, 2.0, 1.5},
                                                    {0.2, 0.05, 20.0},
                                                    {8.0, 4.8, 1.8},
                                                    {20.0, 0.05, 0.2},
                                                    {2.5, 1.0, 3.0},
                                                    {12.0, 20.0, 0.3},
                                                    {1.0, 0.5, 0.8},
                                                    {6.0, 3.0, 2.0},
                                                    {15.0, 15.0, 15.0}});
  const int diverged = ExpectLanesMatchScalar(rc.scenario, specs);
  std::cout << diverged << " of " << specs.size() << " ROAC runs diverged\n";
  EXPECT_GE(diverged, 2) << "the wild gains are meant to leave the envelope";
  EXPECT_LT(diverged, static_cast<int>(specs.size()) - 2);
}

TEST(Lanes, RoacLanesEqualTheScalarPathOnTheDesignModelWithNoiseAndDelay) {
  const config::RunConfig rc = Config(
      "roac_setpoint.yaml", {"simulation.horizon=0.6", "plant.model=design",
                             "measurement.attitude_std_deg=0.1", "measurement.delay_steps=2"});
  ExpectLanesMatchScalar(rc.scenario,
                         Spread(rc.controller, {"Lambda", "K_D"},
                                {{1.5, 1.2}, {3.0, 2.0}, {0.5, 0.8}, {20.0, 0.2}, {5.0, 5.0}}));
}

TEST(Lanes, GacLanesEqualTheScalarPathWithConesOnTheRigidBodyAndInTheFullPlant) {
  const config::RunConfig rigid = Config("gac_tune.yaml", {"simulation.horizon=2.0"});
  const std::vector<std::vector<double>> gains = {{0.4, 0.296, 1.0}, {5.0, 0.05, 0.01},
                                                  {0.05, 5.0, 2.0},  {1.0, 1.0, 0.5},
                                                  {3.0, 0.1, 1.5},   {0.2, 0.2, 0.2}};
  ExpectLanesMatchScalar(rigid.scenario, Spread(rigid.controller, {"k_R", "k_Omega", "c"}, gains));
  const config::RunConfig full = Config(
      "gac_tune.yaml", {"simulation.horizon=1.0", "plant.model=full",
                        "simulation.envelope.max_tilt_deg=85", "disturbance.kind=acceleration"});
  ExpectLanesMatchScalar(full.scenario, Spread(full.controller, {"k_R", "k_Omega", "c"}, gains));
}

// A run that records computes the Euler angles for its trajectory; GAC's
// tuning runs skip them (GAC never reads them). Neither may change a number.
TEST(Lanes, RecordingATrajectoryChangesNoResultForGacOrRoac) {
  for (const char* name : {"gac_tune.yaml", "roac_setpoint.yaml"}) {
    const config::RunConfig rc = Config(name, {"simulation.horizon=1.0"});
    SimulationOptions quiet = rc.scenario.simulation, recording = quiet;
    quiet.record_every = 0;
    recording.record_every = 7;
    const SimulationResult a = SimulateScenario(rc.scenario, rc.controller, recording);
    const SimulationResult b = SimulateScenario(rc.scenario, rc.controller, quiet);
    EXPECT_FALSE(a.trajectory.rows.empty()) << name;
    ExpectSameResult(a, b, name);
  }
}

TEST(Lanes, BaselineLanesEqualTheScalarPathInSampledModeIncludingDivergence) {
  const config::RunConfig rc =
      Config("baseline_tune.yaml", {"simulation.horizon=1.0", "simulation.control.mode=sampled"});
  const int diverged = ExpectLanesMatchScalar(
      rc.scenario, Spread(rc.controller, {"kp_z", "kd_z", "kp_attitude", "kd_attitude"},
                          {{4.0, 3.6, 16.0, 7.2},
                           {40.0, 0.1, 400.0, 0.05},
                           {1.0, 1.0, 4.0, 3.0},
                           {9.0, 5.0, 36.0, 12.0},
                           {100.0, 0.01, 900.0, 0.01}}));
  EXPECT_GE(diverged, 1);
}

TEST(Lanes, CostEvaluatorIsBitIdenticalForAnyLaneWidthAndThreadCount) {
  config::RunConfig rc = Config("roac_setpoint.yaml", {"simulation.horizon=0.5"});
  ScenarioSampling sampling;
  sampling.samples = 2;
  sampling.seed = 5;
  sampling.mass_factor = {Distribution::Kind::kUniform, 0.9, 1.1};
  CostEvaluator evaluator =
      CostEvaluator::FromSampling(rc.scenario, sampling, rc.cost, rc.aggregation);
  std::vector<ControllerSpec> specs;
  for (int i = 0; i < 11; ++i) {  // 11: a partial pack at every width
    ControllerSpec s = rc.controller;
    SetGain(&s, "Lambda", 0.5 + 1.7 * i);
    SetGain(&s, "K_D", 0.3 + 0.4 * i);
    specs.push_back(s);
  }
  std::vector<AggregatedCost> reference;
  for (int lanes : SupportedLaneWidths()) {
    for (int threads : {1, 2}) {
      evaluator.set_lanes(lanes);
      optim::ThreadPool pool(threads);
      std::vector<AggregatedCost> out(specs.size());
      evaluator.Evaluate(specs, out, &pool);
      if (reference.empty()) {
        ASSERT_EQ(lanes, 1);
        reference = out;
        continue;
      }
      for (size_t i = 0; i < specs.size(); ++i) {
        SCOPED_TRACE("lanes " + std::to_string(lanes) + ", threads " + std::to_string(threads));
        // Bitwise equality: a PSO amplifies any difference.
        EXPECT_EQ(out[i].J, reference[i].J);
        EXPECT_EQ(out[i].SIVCL, reference[i].SIVCL);
        EXPECT_EQ(out[i].SST, reference[i].SST);
        EXPECT_EQ(out[i].SLRS, reference[i].SLRS);
        EXPECT_EQ(out[i].any_diverged, reference[i].any_diverged);
      }
    }
  }
}

TEST(Lanes, AnUnsupportedWidthIsRejectedWithTheSupportedOnes) {
  config::RunConfig rc = Config("roac_setpoint.yaml", {});
  CostEvaluator evaluator = CostEvaluator::FromSampling(rc.scenario, {}, rc.cost, rc.aggregation);
  try {
    evaluator.set_lanes(3);
    FAIL() << "lanes = 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Invalid lanes = 3: this build supports 1"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace quadtune
