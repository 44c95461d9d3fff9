// The sweep job (jobs/sweep.h) through its callbacks, on one rank: each
// point's tuning is the tuning of that point's config run on its own, a
// finished point is not run again (one left interrupted is), and an
// interrupt stops the sweep between points with what was done.
#include "quadtune/jobs/sweep.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadtune/jobs/tune_result.h"

namespace quadtune::jobs {
namespace {

const std::string kConfigs = std::string(QUADTUNE_SOURCE_DIR) + "/configs/";

// configs/sweep_small.yaml: 2 weight sets x 2 seeds, 24 evaluations each.
config::SweepSpec SmallSweep() { return config::LoadSweepSpec(kConfigs + "sweep_small.yaml", {}); }

// What the callbacks saw, in order.
struct Seen {
  std::vector<size_t> started, written;
  std::vector<SweepPointFiles> files;
};

SweepOptions Recording(Seen* seen) {
  SweepOptions o;
  o.on_point_started = [seen](size_t i, int rank) {
    EXPECT_EQ(rank, 0);
    seen->started.push_back(i);
  };
  o.render_point = [](size_t i, const TuneReport& report) {
    return SweepPointFiles{{"point", std::to_string(i)},
                           {"J", std::to_string(report.result.best_cost)}};
  };
  o.write_point = [seen](size_t i, const SweepPointFiles& files) {
    seen->written.push_back(i);
    seen->files.push_back(files);
  };
  return o;
}

TEST(SweepJob, EachPointIsItsConfigsOwnTuningWrittenAsItFinishes) {
  const config::SweepSpec sweep = SmallSweep();
  Seen seen;
  const SweepReport report = RunSweepPoints(sweep, Recording(&seen));
  ASSERT_EQ(report.points.size(), 4u);
  EXPECT_FALSE(report.interrupted);
  EXPECT_EQ(seen.started, (std::vector<size_t>{0, 1, 2, 3}));
  EXPECT_EQ(seen.written, (std::vector<size_t>{0, 1, 2, 3}));
  for (size_t i = 0; i < 4; ++i) {
    // The truth: point i's config tuned on its own.
    const TuneReport alone = RunTuning(config::LoadSweepPoint(sweep, i, std::nullopt));
    const SweepPointReport& p = report.points[i];
    EXPECT_EQ(p.point, static_cast<int>(i));
    EXPECT_EQ(p.J, alone.result.best_cost) << i;  // bit for bit
    EXPECT_EQ(p.evaluations, alone.result.evaluations) << i;
    ASSERT_EQ(p.gains.size(), alone.gains.size());
    for (size_t g = 0; g < p.gains.size(); ++g)
      EXPECT_EQ(p.gains[g], std::make_pair(alone.gains[g].gain.name, alone.gains[g].best)) << i;
    // render_point's files reach write_point unchanged, in their order.
    EXPECT_EQ(seen.files[i], (SweepPointFiles{{"point", std::to_string(i)},
                                              {"J", std::to_string(alone.result.best_cost)}}));
  }
}

TEST(SweepJob, AFinishedPointIsReadBackAndAnInterruptedOneRunsAgain) {
  const config::SweepSpec sweep = SmallSweep();
  // Point 1's record from an earlier run, with a J no tuning of it gives,
  // so that the report shows where its row came from; point 2's record
  // says its tuning was interrupted.
  nlohmann::ordered_json one = TuneResultJson(RunTuning(config::LoadSweepPoint(sweep, 1, {})));
  one["best"]["J"] = 123.5;
  nlohmann::ordered_json two = TuneResultJson(RunTuning(config::LoadSweepPoint(sweep, 2, {})));
  two["status"] = "interrupted";
  Seen seen;
  SweepOptions options = Recording(&seen);
  options.finished = {nullptr, one, two};  // point 3: past the end, to run
  const SweepReport report = RunSweepPoints(sweep, options);
  EXPECT_EQ(seen.started, (std::vector<size_t>{0, 2, 3}));
  EXPECT_EQ(seen.written, (std::vector<size_t>{0, 2, 3}));
  ASSERT_EQ(report.points.size(), 4u);
  EXPECT_EQ(report.points[1].J, 123.5);
  EXPECT_EQ(report.points[2].status, "max_evaluations");
}

TEST(SweepJob, AnInterruptStopsBetweenPointsWithTheFinishedOnes) {
  const config::SweepSpec sweep = SmallSweep();
  Seen seen;
  SweepOptions options = Recording(&seen);
  // Raised once the first point is written, as a signal during its
  // tuning's last generation would be seen after it.
  options.interrupt = [&seen] { return !seen.written.empty(); };
  const SweepReport report = RunSweepPoints(sweep, options);
  EXPECT_TRUE(report.interrupted);
  EXPECT_EQ(seen.written, (std::vector<size_t>{0}));
  ASSERT_EQ(report.points.size(), 1u);
  EXPECT_EQ(report.points[0].status, "max_evaluations");
  EXPECT_EQ(report.num_points, 4u);
}

TEST(SweepJob, APointThatCannotRunIsRefusedBeforeAnyRuns) {
  config::SweepSpec sweep = SmallSweep();
  SweepOptions options;
  options.lanes = 3;  // no build has 3 lanes
  options.lanes_label = "--lanes";
  try {
    CheckSweep(sweep, options);
    FAIL() << "lanes 3 accepted";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("sweep point 0: ", 0), 0u) << what;
    EXPECT_NE(what.find("--lanes 3"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace quadtune::jobs
