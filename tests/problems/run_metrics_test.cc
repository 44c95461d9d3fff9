// RunMetrics, the typed value behind metrics.json: its order, its dotted
// keys, what counts as a number, and the sections every run has
// (MeasureSimulation, MeasureCost) read back by the keys a tuning problem
// would use.
#include "quadtune/problems/run_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadtune/problems/controller_metrics.h"
#include "quadtune/problems/simulate_scenario.h"

namespace quadtune {
namespace {

using M = RunMetrics;

// {overshoot_pct: {z: 12.5, phi: NaN}, steps: 7, angles: [1, 2],
//  lyapunov: {margin: -0.25, certificate: false}, reason: "tilt"}
RunMetrics Sample() {
  M overshoot = M::Record();
  overshoot.Set("z", M::OfNumber(12.5)).Set("phi", M::OfNumber(NAN));
  M lyapunov = M::Record();
  lyapunov.Set("margin", M::OfNumber(-0.25)).Set("certificate", M::OfBool(false));
  M m = M::Record();
  m.Set("overshoot_pct", overshoot)
      .Set("steps", M::OfInteger(7))
      .Set("angles", M::OfNumbers({1.0, 2.0}))
      .Set("lyapunov", lyapunov)
      .Set("reason", M::OfText("tilt"));
  return m;
}

std::vector<std::string> Keys(const RunMetrics& m) {
  std::vector<std::string> keys;
  for (size_t i = 0; i < m.size(); ++i) keys.push_back(m.key(i));
  return keys;
}

TEST(RunMetrics, NumberReadsADottedKeyThroughRecordsAndLists) {
  const RunMetrics m = Sample();
  EXPECT_EQ(m.Number("overshoot_pct.z"), 12.5);
  EXPECT_EQ(m.Number("lyapunov.margin"), -0.25);
  EXPECT_EQ(m.Number("angles.0"), 1.0);  // a list's element by its index
  EXPECT_EQ(m.Number("angles.1"), 2.0);
  EXPECT_EQ(m.Number("steps"), 7.0);  // an integer reads as a number
  EXPECT_EQ(m.Bool("lyapunov.certificate"), false);
  ASSERT_NE(m.Find("reason"), nullptr);
  EXPECT_EQ(m.Find("reason")->text_value(), "tilt");
  EXPECT_EQ(m.Find(""), &m);  // the empty key is the value itself
}

TEST(RunMetrics, NumberIsEmptyForAnythingThatIsNotAMeasuredNumber) {
  const RunMetrics m = Sample();
  // A quantity that does not exist (NaN, infinite) is not a measurement.
  EXPECT_EQ(m.Number("overshoot_pct.phi"), std::nullopt);
  M inf = M::Record();
  inf.Set("x", M::OfNumber(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(inf.Number("x"), std::nullopt);
  // Keys that name nothing.
  for (const char* key : {"overshoot_pct.x", "nothing", "angles.2", "angles.-1", "angles.x",
                          "angles.", "steps.x", "lyapunov.", ".steps", "overshoot_pct..z"})
    EXPECT_EQ(m.Number(key), std::nullopt) << key;
  // Values that are not numbers: a bool, a text, a record, a list.
  for (const char* key : {"lyapunov.certificate", "reason", "lyapunov", "angles"})
    EXPECT_EQ(m.Number(key), std::nullopt) << key;
  EXPECT_EQ(m.Bool("lyapunov.margin"), std::nullopt);
  EXPECT_EQ(m.Bool("nothing"), std::nullopt);
}

TEST(RunMetrics, SetKeepsTheFirstOrderAndReplacesAValueInPlace) {
  M m = M::Record();
  m.Set("a", M::OfNumber(1.0)).Set("b", M::OfNumber(2.0)).Set("c", M::OfNumber(3.0));
  m.Set("b", M::OfText("two"));
  EXPECT_EQ(Keys(m), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(m.value(1).text_value(), "two");
  EXPECT_EQ(m.Number("b"), std::nullopt);
}

TEST(RunMetrics, UpdateMergesSectionsAsMetricsJsonDoes) {
  // simulate's metrics.json: the cost's settling_time_s (as charged) replaces
  // the simulation's in its place, and the cost's own keys follow.
  M run = M::Record();
  run.Set("steps", M::OfInteger(10)).Set("settling_time_s", M::OfNumber(NAN));
  M cost = M::Record();
  cost.Set("J", M::OfNumber(4.0)).Set("settling_time_s", M::OfNumber(11.0));
  run.Update(cost);
  EXPECT_EQ(Keys(run), (std::vector<std::string>{"steps", "settling_time_s", "J"}));
  EXPECT_EQ(run.Number("settling_time_s"), 11.0);
  EXPECT_EQ(run.Number("J"), 4.0);
}

TEST(RunMetrics, UsingAValueAsAnotherKindIsAProgrammerError) {
  M list = M::List();
  EXPECT_THROW(list.Set("a", M()), std::logic_error);
  M record = M::Record();
  EXPECT_THROW(record.Append(M()), std::logic_error);
  EXPECT_THROW(record.Update(M::List()), std::logic_error);
  EXPECT_THROW(M::OfText("x").number_value(), std::logic_error);
  EXPECT_THROW(M().bool_value(), std::logic_error);
  EXPECT_EQ(M().kind(), M::Kind::kNull);
}

TEST(MeasureCost, EveryTermIsAddressableByItsMetricsJsonKey) {
  CostBreakdown c;
  c.kind = CostKind::kThesis;
  c.J = 3.5;
  c.SIVCL = 1.0;
  c.SST = 2.0;
  c.SLRS = 0.5;
  c.output_names = {"z", "phi"};
  c.settling_time_s = {1.25, 11.0};
  c.settled = {true, false};
  c.overshoot_pct = {4.0, NAN};
  c.rise_time_s = {0.5, 0.75};
  c.iae = {0.1, 0.2};
  c.ise = {0.01, 0.04};
  c.itae = {0.3, 0.6};
  c.sivcl_per_rotor = {0.25, 0.25, 0.25, 0.25};
  c.slrs_per_input = {0.125, 0.375};
  c.peak_rotor_speed = 900.0;
  c.saturation_fraction = 0.125;
  const RunMetrics m = MeasureCost(c);
  EXPECT_EQ(Keys(m), (std::vector<std::string>{
                         "cost_kind", "J", "SIVCL", "SST", "SLRS", "settled", "settling_time_s",
                         "overshoot_pct", "rise_time_s", "iae", "ise", "itae", "sivcl_per_rotor",
                         "slrs_per_input", "peak_rotor_speed", "saturation_fraction"}));
  EXPECT_EQ(m.Find("cost_kind")->text_value(), ToString(CostKind::kThesis));
  EXPECT_EQ(m.Number("J"), 3.5);
  EXPECT_EQ(m.Number("settling_time_s.phi"), 11.0);
  EXPECT_EQ(m.Bool("settled.z"), true);
  EXPECT_EQ(m.Bool("settled.phi"), false);
  EXPECT_EQ(m.Number("overshoot_pct.z"), 4.0);
  EXPECT_EQ(m.Number("overshoot_pct.phi"), std::nullopt);  // NaN: does not exist
  EXPECT_EQ(m.Number("itae.phi"), 0.6);
  EXPECT_EQ(m.Number("sivcl_per_rotor.3"), 0.25);
  EXPECT_EQ(m.Number("slrs_per_input.1"), 0.375);
  EXPECT_EQ(m.Number("saturation_fraction"), 0.125);
}

// A short baseline step (as tests/problems/cost_evaluator_test.cc runs).
Scenario ShortStep() {
  Scenario s;
  s.name = "step";
  s.references[0] = Signal::Constant(1.0);
  s.simulation.horizon = 1.0;
  return s;
}

TEST(MeasureSimulation, ReportsTheResultByItsMetricsJsonKeys) {
  const Scenario s = ShortStep();
  const SimulationResult r = SimulateScenario(s, BaselineSpec{});
  ASSERT_FALSE(r.diverged);
  const RunMetrics m = MeasureSimulation(r);
  EXPECT_EQ(m.Bool("diverged"), false);
  // Null, not absent, when the run did not diverge.
  ASSERT_NE(m.Find("divergence_time_s"), nullptr);
  EXPECT_EQ(m.Find("divergence_time_s")->kind(), M::Kind::kNull);
  EXPECT_EQ(m.Find("divergence_reason")->kind(), M::Kind::kNull);
  EXPECT_EQ(m.Find("steps")->integer_value(), r.steps);
  EXPECT_EQ(m.Number("final_time_s"), r.final_time);
  EXPECT_EQ(m.Number("rhs_evaluations"), static_cast<double>(r.rhs_evaluations));
  ASSERT_FALSE(r.output_names.empty());
  for (size_t k = 0; k < r.output_names.size(); ++k) {
    const std::string& n = r.output_names[k];
    EXPECT_EQ(m.Bool("settled." + n), r.responses[k].settling().settled()) << n;
    const double overshoot = r.responses[k].overshoot_percent();
    EXPECT_EQ(m.Number("overshoot_pct." + n),
              std::isfinite(overshoot) ? std::optional<double>(overshoot) : std::nullopt)
        << n;
  }
  for (size_t i = 0; i < r.integral_names.size(); ++i)
    EXPECT_EQ(m.Number("integrals." + r.integral_names[i]), r.integrals[i]);
}

TEST(MeasureTrajectoryResponse, FirstOrderStepSettlesAtMinusTauLnBand) {
  // y = 1 - exp(-t / tau) from 0 to 1: |y - 1| = exp(-t / tau) enters the
  // band b |step| = b for good at -tau ln b. Sampled every 1 ms, the last
  // sample outside the band is up to 1 ms early; the interpolated entry is
  // off by about dt^2 / (8 tau).
  const double tau = 0.35, dt = 1e-3;
  Trajectory tr;
  tr.columns = {"t", "y", "y_ref"};
  for (int k = 0; k <= 4000; ++k) tr.rows.push_back({k * dt, 1.0 - std::exp(-k * dt / tau), 1.0});
  for (double b : {0.02, 0.05, 0.1}) {
    const ResponseTracker r = MeasureTrajectoryResponse(tr, 1, 2, {b, 0.0});
    ASSERT_TRUE(r.settling().settled()) << b;
    EXPECT_NEAR(r.settling().settling_time(), -tau * std::log(b), 1e-6) << b;
    EXPECT_EQ(r.overshoot_percent(), 0.0) << b;
  }
  // A floor wider than b |step| is the band: -tau ln 0.2.
  EXPECT_NEAR(MeasureTrajectoryResponse(tr, 1, 2, {0.02, 0.2}).settling().settling_time(),
              -tau * std::log(0.2), 1e-6);
  // Nothing to measure: not settled.
  EXPECT_FALSE(MeasureTrajectoryResponse(tr, 5, 2, {}).settling().settled());
  EXPECT_FALSE(MeasureTrajectoryResponse(Trajectory{}, 1, 2, {}).settling().settled());
}

TEST(MeasureTrajectoryResponse, RecordedAtEveryStepItIsTheSimulatorsOwnResponse) {
  // The same settling times and overshoots, bit for bit, as the trackers the
  // simulator feeds (metrics.json's), for every regulated output.
  Scenario s = ShortStep();
  s.initial.euler = {0.1, -0.05, 0.2};
  s.simulation.horizon = 3.0;
  s.simulation.record_every = 1;
  s.simulation.settling_bands = {{0.02, 0.01}, {0.05, 0.0087}, {0.02, 0.0087}, {0.02, 0.02}};
  const SimulationResult r = SimulateScenario(s, BaselineSpec{});
  ASSERT_FALSE(r.diverged);
  const Trajectory& tr = r.trajectory;
  ASSERT_EQ(r.output_names.size(), 4u);
  int settled = 0;
  for (size_t k = 0; k < r.output_names.size(); ++k) {
    const std::string& n = r.output_names[k];
    const ResponseTracker m = MeasureTrajectoryResponse(tr, tr.Column(n), tr.Column(n + "_ref"),
                                                        s.simulation.settling_bands[k]);
    const ResponseTracker& own = r.responses[k];
    ASSERT_EQ(m.settling().settled(), own.settling().settled()) << n;
    settled += own.settling().settled();
    if (own.settling().settled()) {
      EXPECT_EQ(m.settling().settling_time(), own.settling().settling_time()) << n;
    }
    EXPECT_EQ(m.overshoot_percent(), own.overshoot_percent()) << n;
  }
  EXPECT_GT(settled, 0);
}

TEST(ControllerMetrics, TheBaselineHasNoSectionOfItsOwn) {
  const Scenario s = ShortStep();
  StepStatistics stats = MetricsStatistics(s, BaselineSpec{});
  const SimulationResult r = SimulateScenario(s, BaselineSpec{}, s.simulation, &stats);
  const RunMetrics m = ControllerMetrics(s, BaselineSpec{}, r, stats);
  EXPECT_EQ(m.kind(), M::Kind::kRecord);
  EXPECT_EQ(m.size(), 0u);
  // The observer saw every step and the final time (record_every aside).
  EXPECT_EQ(stats.samples(), r.steps + 1);
}

}  // namespace
}  // namespace quadtune
