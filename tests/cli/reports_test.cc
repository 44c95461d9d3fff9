// Gains at a bound flagged, and the robustness of
// a tuned optimum, checked against independent evaluations through the CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "cli/commands/simulate.h"
#include "cli/commands/tune.h"
#include "cli/io/output.h"
#include "cli/io/sweep_report.h"
#include "quadtune/jobs/numbers.h"
#include "quadtune/jobs/robustness.h"
#include "quadtune/jobs/sweep.h"
#include "tests/testing/capture.h"
#include "tests/testing/files.h"

namespace quadtune::cli {
namespace {

namespace fs = std::filesystem;
using quadtune::testing::Captured;
using quadtune::testing::FreshDir;
using quadtune::testing::ReadFile;

nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

TEST(AtBound, MeasuresOnTheSearchScaleWithinOnePerCentOfTheBox) {
  TunedGain log_gain;
  log_gain.name = "Gamma1";
  log_gain.lower = 0.05, log_gain.upper = 20.0, log_gain.log_scale = true;
  // The box is log10(400) = 2.602 decades wide; 1 % of it is 0.02602 decade,
  // a factor 10^0.02602 = 1.0618 from a bound.
  EXPECT_EQ(jobs::AtBound(log_gain, 0.0500079), "lower");  // the main job's Gamma1
  EXPECT_EQ(jobs::AtBound(log_gain, 0.05 * 1.061), "lower");
  EXPECT_EQ(jobs::AtBound(log_gain, 0.05 * 1.063), "");
  EXPECT_EQ(jobs::AtBound(log_gain, 20.0 / 1.061), "upper");
  EXPECT_EQ(jobs::AtBound(log_gain, 20.0 / 1.063), "");
  EXPECT_EQ(jobs::AtBound(log_gain, 1.0), "");
  TunedGain linear;
  linear.name = "kp_z";
  linear.lower = 0.0, linear.upper = 10.0;  // 1 % = 0.1
  EXPECT_EQ(jobs::AtBound(linear, 0.099), "lower");
  EXPECT_EQ(jobs::AtBound(linear, 0.101), "");
  EXPECT_EQ(jobs::AtBound(linear, 9.901), "upper");
  EXPECT_EQ(jobs::AtBound(log_gain, 0.0500079), "lower");
  EXPECT_EQ(jobs::AtBound(linear, 5.0), "");
}

TEST(Robustness, RoundsAsPrintedAndPerturbsDeterministically) {
  EXPECT_EQ(jobs::RoundSignificant(3.1076912345, 6), 3.10769);
  EXPECT_EQ(jobs::RoundSignificant(0.0500079123, 6), 0.0500079);
  EXPECT_EQ(jobs::RoundSignificant(1.77544499, 6), 1.77544);
  const auto corners = jobs::PerturbationSigns(3);
  ASSERT_EQ(corners.size(), 8u);
  std::set<std::vector<double>> distinct;
  for (const auto& s : corners) distinct.insert(std::vector<double>(s.data(), s.data() + s.size()));
  EXPECT_EQ(distinct.size(), 8u);  // every corner of the cube once
  const auto many = jobs::PerturbationSigns(6);
  ASSERT_EQ(many.size(), static_cast<size_t>(jobs::kMaxDirections));
  const auto again = jobs::PerturbationSigns(6);
  for (size_t k = 0; k < many.size(); ++k) {
    EXPECT_EQ(many[k], again[k]);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(std::fabs(many[k][i]), 1.0);
  }
}

// The J that `quadtune simulate` gives for the ROAC set-point config at the
// gains of a result.json map (Lambda, Gamma1, K_D), horizon as tuned. The
// config has one scenario, so the tuner's aggregate is that run's J, and
// the comparisons below are exact: the same simulation, bit for bit.
double SimulatedJ(const nlohmann::json& gains, const fs::path& dir) {
  SimulateArgs sim;
  sim.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml";
  sim.out = dir.string();
  sim.force = true;
  auto set = [&](const char* key, const char* gain) {
    std::ostringstream os;
    os.precision(17);
    os << "controller.roac." << key << "=" << gains.at(gain).get<double>();
    sim.overrides.push_back(os.str());
  };
  sim.overrides = {"simulation.horizon=2"};
  set("lambda", "Lambda");
  set("gamma1", "Gamma1");
  set("k_d", "K_D");
  const int rc = Captured([&] { return RunSimulate(sim); });
  EXPECT_EQ(rc, 0);
  return ReadJson(dir / "metrics.json").at("J").get<double>();
}

TEST(Robustness, TheReportedJAreThoseSimulateGivesAtThoseGains) {
  const fs::path dir = FreshDir("robust_tune");
  TuneArgs args;
  args.config = std::string(QUADTUNE_SOURCE_DIR) + "/configs/roac_setpoint.yaml";
  args.overrides = {"simulation.horizon=2", "tuning.max_evaluations=24",
                    "tuning.pso.swarm_size=12"};
  args.out = (dir / "tune").string();
  args.quiet = true;
  std::string summary;
  const int status = Captured([&] { return RunTune(args); }, &summary);
  ASSERT_EQ(status, 0);
  const nlohmann::json r = ReadJson(dir / "tune" / "result.json");
  ASSERT_TRUE(r.contains("robustness")) << r.dump(2);
  const auto& rb = r["robustness"];
  const double best = r["best"]["J"].get<double>();

  // J at the printed gains: the gains rounded to 6 digits, simulated anew.
  for (const auto& [name, v] : r["best"]["gains"].items())
    EXPECT_EQ(rb["printed_gains"][name].get<double>(), jobs::RoundSignificant(v.get<double>(), 6))
        << name;
  EXPECT_EQ(SimulatedJ(rb["printed_gains"], dir / "sim_printed"), rb["J_printed"].get<double>());
  // The best itself reproduces the reported J.
  EXPECT_EQ(SimulatedJ(r["best"]["gains"], dir / "sim_best"), best);
  // The worst perturbed point of each level: its gains are the best's times
  // (1 +- level), and simulate gives the J reported for them.
  ASSERT_EQ(rb["perturbations"].size(), 2u);
  for (const auto& p : rb["perturbations"]) {
    const double level = p["relative"].get<double>();
    for (const auto& [name, v] : p["worst_gains"].items()) {
      const double ratio = v.get<double>() / r["best"]["gains"][name].get<double>();
      EXPECT_NEAR(std::fabs(ratio - 1.0), level, 1e-12) << name;
    }
    const double worst = SimulatedJ(p["worst_gains"], dir / "sim_worst");
    EXPECT_EQ(worst, p["worst_J"].get<double>());
  }
  // The flattest candidate is one whose worst J is no worse than the best's.
  EXPECT_LE(rb["flattest_candidate"]["worst_J"].get<double>(),
            rb["nominal_best"]["worst_J"].get<double>());
  EXPECT_EQ(SimulatedJ(rb["flattest_candidate"]["gains"], dir / "sim_robust"),
            rb["flattest_candidate"]["J"].get<double>());
  // gains.csv carries both gain sets.
  const std::string csv = ReadFile(dir / "tune" / "gains.csv");
  EXPECT_EQ(
      csv.rfind("gain,value,initial,lower,upper,scale,at_bound,flattest_candidate_value\n", 0), 0u)
      << csv;
  // The summary prints the J of the gains as shown (to the summary's 6
  // significant digits; result.json has it in full), and flags fragility
  // exactly when a figure exceeds the best by more than 1 %.
  EXPECT_NE(summary.find("J at the gains as printed (6 digits): " +
                         jobs::Significant(rb["J_printed"].get<double>())),
            std::string::npos)
      << summary;
  bool fragile = rb["J_printed"].get<double>() > best + 0.01 * std::fabs(best);
  for (const auto& p : rb["perturbations"])
    fragile = fragile || p["worst_J"].get<double>() > best + 0.01 * std::fabs(best);
  EXPECT_EQ(rb["fragile"].get<bool>(), fragile);
  EXPECT_EQ(summary.find("% above the best") != std::string::npos, fragile) << summary;
  // at_bound: one entry per gain, and a warning naming each flagged gain.
  const auto& ab = r["best"]["at_bound"];
  ASSERT_EQ(ab.size(), 3u);
  for (const auto& [name, side] : ab.items()) {
    const double x = r["best"]["gains"][name].get<double>();
    const double lo = std::log10(name == "Gamma1" ? 0.05 : 0.2), hi = std::log10(20.0);
    const bool low = std::log10(x) - lo <= 0.01 * (hi - lo),
               high = hi - std::log10(x) <= 0.01 * (hi - lo);
    EXPECT_EQ(side.is_null() ? "" : side.get<std::string>(), low    ? "lower"
                                                             : high ? "upper"
                                                                    : "")
        << name;
    EXPECT_EQ(summary.find("gain " + name + " is at its") != std::string::npos, low || high)
        << summary;
  }
  fs::remove_all(dir);
}

TEST(CandidateOptima, AreEachParticlesBestAndSurviveAResume) {
  // A multimodal f on [-1, 1]^2 (Rastrigin-like, minimum at 0.3, 0.3), a
  // PSO run of 10 generations of 6: some particles' bests are found early.
  const optim::FunctionProblem f(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1),
                                 [](const Eigen::VectorXd& x) {
                                   const Eigen::ArrayXd d = x.array() - 0.3;
                                   return (d.square() + 0.3 * (1.0 - (6.0 * M_PI * d).cos())).sum();
                                 });
  optim::OptimizerOptions o;
  o.optimizer = "pso";
  o.seed = 7;
  o.max_evaluations = 60;
  o.threads = 1;
  o.pso.swarm_size = 6;
  o.pso.stall_iterations = 0;
  std::optional<optim::PsoState> at4;
  o.pso.checkpoint_every = 1;
  o.pso.checkpoint_callback = [&](const optim::PsoState& s) {
    if (s.iteration == 8) at4 = s;
  };
  const jobs::RecordingProblem whole(f);
  const optim::Result r = optim::Minimize(whole, o);
  ASSERT_EQ(whole.batches().size(), 10u);
  // Each particle's best, found by brute force over its own points.
  std::vector<std::pair<double, Eigen::VectorXd>> expected;
  for (int i = 0; i < 6; ++i) {
    double best = INFINITY;
    Eigen::VectorXd at;
    for (const auto& b : whole.batches())
      if (f.Evaluate(b.x[i]).cost < best) best = f.Evaluate(b.x[i]).cost, at = b.x[i];
    expected.emplace_back(best, at);
  }
  std::sort(expected.begin(), expected.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto candidates = jobs::CandidateOptima(whole, 6, 10);
  ASSERT_EQ(candidates.size(), 6u);
  for (size_t k = 0; k < 6; ++k) EXPECT_EQ(candidates[k], expected[k].second) << k;
  EXPECT_EQ(candidates[0], r.best_x);
  // Resumed after generation 8: the checkpoint's personal bests stand for
  // the generations the new recorder did not see (without them, the
  // candidates differ: the check below would be vacuous otherwise).
  ASSERT_TRUE(at4.has_value());
  o.pso.checkpoint_every = 0;
  o.pso.checkpoint_callback = nullptr;
  o.pso.resume_from = at4;
  jobs::RecordingProblem resumed(f), unseeded(f);
  resumed.RecordPersonalBests(*at4);
  optim::Minimize(resumed, o);
  optim::Minimize(unseeded, o);
  EXPECT_EQ(jobs::CandidateOptima(resumed, 6, 10), candidates);
  EXPECT_NE(jobs::CandidateOptima(unseeded, 6, 10), candidates);
  // Other optimisers: the best distinct points evaluated, best first.
  const auto points = jobs::CandidateOptima(whole, 0, 3);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0], r.best_x);
  EXPECT_LE(f.Evaluate(points[1]).cost, f.Evaluate(points[2]).cost);
}

TEST(SweepTables, MarkGainsAtABound) {
  config::SweepSpec s;
  s.source = "sweep.yaml";
  config::SweepAxis axis;
  axis.key = "tuning.seed";
  axis.label = "seed";
  s.axes.push_back(axis);
  auto row = [](int point, double gamma, const std::string& gamma_side) {
    jobs::SweepPointReport r;
    r.point = point;
    r.axes = {std::to_string(point + 1)};
    r.optimizer = "pso";
    r.seed = point + 1;
    r.gains = {{"Lambda", 3.0}, {"Gamma1", gamma}};
    r.at_bound =
        std::vector<std::pair<std::string, std::string>>{{"Lambda", ""}, {"Gamma1", gamma_side}};
    r.J = r.SIVCL = r.SST = r.SLRS = r.wall_time_s = 1.0;
    r.evaluations = 10;
    r.status = "max_evaluations";
    return r;
  };
  const SweepFiles t =
      RenderSweepReport(jobs::MakeSweepReport(s, {row(0, 0.0500079, "lower"), row(1, 1.5, "")}));
  EXPECT_NE(t.md.find("| 0.0500079\\* |"), std::string::npos) << t.md;
  EXPECT_NE(t.md.find("| 1.5 |"), std::string::npos) << t.md;
  EXPECT_NE(t.md.find("\\* at a bound of its box"), std::string::npos) << t.md;
  std::istringstream csv(t.csv);
  std::string header, first, second;
  std::getline(csv, header), std::getline(csv, first), std::getline(csv, second);
  // After the gains, before J; the last columns stay wall_time_s, status.
  EXPECT_NE(header.find(",Lambda,Gamma1,at_bound,J,"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - 19), ",wall_time_s,status");
  EXPECT_NE(first.find(",3,0.0500079,Gamma1=lower,1,"), std::string::npos) << first;
  EXPECT_NE(second.find(",3,1.5,,1,"), std::string::npos) << second;  // nothing at a bound
  EXPECT_EQ(t.md.find("at_bound"), std::string::npos);  // the Markdown marks the gains instead
}

}  // namespace
}  // namespace quadtune::cli
