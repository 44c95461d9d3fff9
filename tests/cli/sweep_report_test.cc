// sweep's writers (cli/io/sweep_report.h) over a small hand-built report:
// table.csv, table.md and table.json against the text written out by hand.
#include "cli/io/sweep_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace quadtune::cli {
namespace {

// Two seeds of one weight: the first with a gain at a bound, the second with
// no feasible point (no J, no G).
jobs::SweepReport Sample() {
  config::SweepSpec s;
  s.source = "s.yaml";
  s.base = "b.yaml";
  config::SweepAxis weight, seed;
  weight.key = "cost.weights.sivcl", weight.label = "w";
  seed.key = "tuning.seed", seed.label = "seed";
  s.axes = {weight, seed};
  jobs::SweepPointReport p0;
  p0.point = 0;
  p0.axes = {"1", "1"};
  p0.optimizer = "pso";
  p0.seed = 1;
  p0.gains = {{"K", 2.5}, {"G", 0.05}};
  p0.at_bound = std::vector<std::pair<std::string, std::string>>{{"K", ""}, {"G", "lower"}};
  p0.J = 1.5, p0.SIVCL = 1.0, p0.SST = 0.25, p0.SLRS = 0.25;
  p0.evaluations = 10;
  p0.wall_time_s = 0.5;
  p0.status = "max_evaluations";
  jobs::SweepPointReport p1 = p0;
  p1.point = 1;
  p1.axes = {"1", "2"};
  p1.seed = 2;
  p1.gains = {{"K", 3.5}, {"G", NAN}};
  p1.at_bound = std::vector<std::pair<std::string, std::string>>{{"K", ""}, {"G", ""}};
  p1.J = p1.SIVCL = p1.SST = p1.SLRS = NAN;
  p1.wall_time_s = 0.25;
  return jobs::MakeSweepReport(s, {p0, p1});
}

TEST(SweepReport, AggregatesOverTheSeedAxisPerOtherAxisValueAndOptimizer) {
  const jobs::SweepReport r = Sample();
  EXPECT_EQ(r.gains, (std::vector<std::string>{"K", "G"}));
  EXPECT_EQ(r.num_points, 0u);  // the hand-built axes have no values
  ASSERT_EQ(r.aggregates.size(), 1u);
  const jobs::SweepAggregate& g = r.aggregates[0];
  EXPECT_EQ(g.group, "1 / pso");
  EXPECT_EQ(g.runs, 2u);
  ASSERT_EQ(g.quantities.size(), 3u);
  EXPECT_EQ(g.quantities[1].first, "K");
  ASSERT_TRUE(g.quantities[1].second.has_value());
  EXPECT_EQ(g.quantities[1].second->median, 3.0);
  EXPECT_EQ(g.quantities[1].second->std, std::sqrt(0.5));  // sample deviation of 2.5, 3.5
}

TEST(SweepReport, CsvHasEveryDigitAnAtBoundColumnAndEmptyMissingCells) {
  EXPECT_EQ(RenderSweepReport(Sample()).csv,
            "point,w,seed,optimizer,K,G,at_bound,J,SIVCL,SST,SLRS,evaluations,wall_time_s,status\n"
            "0,1,1,pso,2.5,0.05,G=lower,1.5,1,0.25,0.25,10,0.5,max_evaluations\n"
            "1,1,2,pso,3.5,,,,,,,10,0.25,max_evaluations\n");
}

TEST(SweepReport, MarkdownMarksGainsAtABoundAndAggregatesOverSeeds) {
  const jobs::SweepReport r = Sample();
  const std::string md =
      "# Sweep s.yaml\n\n"
      "| point | w | seed | optimizer | K | G | J | SIVCL | SST | SLRS | evaluations | "
      "wall_time_s | status |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
      "| 0 | 1 | 1 | pso | 2.5 | 0.05\\* | 1.5 | 1 | 0.25 | 0.25 | 10 | 0.5 | max_evaluations |\n"
      "| 1 | 1 | 2 | pso | 3.5 | n/a | n/a | n/a | n/a | n/a | 10 | 0.25 | max_evaluations |\n"
      "\n\\* at a bound of its box (within 1 % of the box on its search scale): the box, not the "
      "cost, chose it; widen the box.\n"
      "\nAggregates over seeds (median [min, max] +- standard deviation):\n\n"
      "| group | runs | J | K | G |\n"
      "|---|---|---|---|---|\n"
      "| 1 / pso | 2 | 1.5 [1.5, 1.5] +- 0 | 3 [2.5, 3.5] +- 0.707107 | 0.05 [0.05, 0.05] +- 0 |\n";
  EXPECT_EQ(RenderSweepReport(r).md, md);
  std::ostringstream summary;
  PrintSweepSummary(r, summary);
  EXPECT_EQ(summary.str(), md);
}

TEST(SweepReport, JsonKeepsTheRowsAndAggregatesWithNullForMissing) {
  EXPECT_EQ(RenderSweepReport(Sample()).json.dump(),
            R"({"sweep":"s.yaml","base":"b.yaml","rows":[)"
            R"({"point":0,"axes":["1","1"],"optimizer":"pso","seed":1,"gains":{"K":2.5,"G":0.05},)"
            R"("at_bound":{"K":null,"G":"lower"},"J":1.5,"SIVCL":1.0,"SST":0.25,"SLRS":0.25,)"
            R"("evaluations":10,"wall_time_s":0.5,"status":"max_evaluations"},)"
            R"({"point":1,"axes":["1","2"],"optimizer":"pso","seed":2,"gains":{"K":3.5,"G":null},)"
            R"("at_bound":{"K":null,"G":null},"J":null,"SIVCL":null,"SST":null,"SLRS":null,)"
            R"("evaluations":10,"wall_time_s":0.25,"status":"max_evaluations"}],)"
            R"("aggregates":[{"group":"1 / pso","runs":2,)"
            R"("J":{"median":1.5,"min":1.5,"max":1.5,"std":0.0},)"
            R"("K":{"median":3.0,"min":2.5,"max":3.5,"std":0.7071067811865476},)"
            R"("G":{"median":0.05,"min":0.05,"max":0.05,"std":0.0}}]})");
}

TEST(SweepReport, APointReadsBackFromItsResultJson) {
  config::SweepSpec s;
  config::SweepAxis seed;
  seed.key = "tuning.seed", seed.label = "seed";
  for (const char* v : {"6", "7"}) {
    config::ConfigValue value;
    value.kind = config::ConfigValue::Kind::kScalar;
    value.scalar = v;
    seed.values.push_back(value);
  }
  s.axes = {seed};
  const nlohmann::ordered_json result = nlohmann::ordered_json::parse(R"({
    "optimizer": "pso", "seed": 7, "evaluations": 40, "wall_time_s": 0.125,
    "status": "max_evaluations",
    "best": {"gains": {"K": 2.0, "G": null}, "J": null, "SIVCL": 1.5, "SST": null,
             "SLRS": null, "at_bound": {"K": "upper", "G": null}}})");
  const jobs::SweepPointReport p = jobs::SweepPointFromResult(s, 1, result);
  EXPECT_EQ(p.point, 1);
  EXPECT_EQ(p.axes, std::vector<std::string>{"7"});
  EXPECT_EQ(p.optimizer, "pso");
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.evaluations, 40);
  EXPECT_EQ(p.wall_time_s, 0.125);
  ASSERT_EQ(p.gains.size(), 2u);
  EXPECT_EQ(p.gains[0], (std::pair<std::string, double>{"K", 2.0}));
  EXPECT_TRUE(std::isnan(p.gains[1].second));
  EXPECT_TRUE(std::isnan(p.J));
  EXPECT_EQ(p.SIVCL, 1.5);
  ASSERT_TRUE(p.at_bound.has_value());
  EXPECT_EQ(*p.at_bound,
            (std::vector<std::pair<std::string, std::string>>{{"K", "upper"}, {"G", ""}}));
}

}  // namespace
}  // namespace quadtune::cli
