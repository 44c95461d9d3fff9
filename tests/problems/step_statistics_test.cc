// StepStatistics on rows fed by hand: the whole-run summaries, the
// half-open window [start, end) over step starts, and what a missing column
// gives.
#include "quadtune/problems/step_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

namespace quadtune {
namespace {

double Difference(double, std::span<const double> v) { return v[0] - v[1]; }

// Steps of 0.5 s at t = 0, 0.5, 1, 1.5, 2 (k = 0..4), then the final sample
// k = 5 at 2.5 s; a = 0, 1, 3, -4, 100, 7 and b = 0 throughout.
StepStatistics Fed(double start, double end, std::vector<int>* ids) {
  StepStatistics stats;
  stats.SetWindow(start, end);
  ids->push_back(stats.AddWindowed({"a", "b"}, Difference));
  ids->push_back(stats.AddWindowed({"a", "missing"}, Difference));
  stats.Begin({"t", "a", "b"}, 0.5);
  const double a[6] = {0.0, 1.0, 3.0, -4.0, 100.0, 7.0};
  for (int k = 0; k < 6; ++k) stats.Row(k, {0.5 * k, a[k], 0.0});
  return stats;
}

TEST(StepStatistics, SummariesAreOverEverySample) {
  std::vector<int> ids;
  const StepStatistics stats = Fed(1.0, 2.0, &ids);
  EXPECT_EQ(stats.samples(), 6);
  StepStatistics::Summary s;
  ASSERT_TRUE(stats.Find("a", &s));
  EXPECT_EQ(s.first, 0.0);
  EXPECT_EQ(s.last, 7.0);  // the final sample is a sample
  EXPECT_EQ(s.min, -4.0);
  EXPECT_EQ(s.max, 100.0);
  EXPECT_FALSE(stats.Find("missing", &s));
}

TEST(StepStatistics, TheWindowHoldsTheStepsThatStartInsideItHalfOpen) {
  std::vector<int> ids;
  const StepStatistics stats = Fed(1.0, 2.0, &ids);
  // [1, 2): the steps at 1 and 1.5 s (a = 3, -4); the step at 2 s is outside.
  EXPECT_EQ(stats.window_samples(), 2);
  EXPECT_DOUBLE_EQ(stats.Rms(ids[0]), std::sqrt((9.0 + 16.0) / 2.0));
  EXPECT_EQ(stats.MaxAbs(ids[0]), 4.0);
  // A quantity whose column the run lacks does not exist.
  EXPECT_TRUE(std::isnan(stats.Rms(ids[1])));
  EXPECT_TRUE(std::isnan(stats.MaxAbs(ids[1])));
}

TEST(StepStatistics, AWindowWithNoStepHasNoStatistics) {
  std::vector<int> ids;
  const StepStatistics stats = Fed(10.0, 20.0, &ids);
  EXPECT_EQ(stats.window_samples(), 0);
  EXPECT_TRUE(std::isnan(stats.Rms(ids[0])));
  EXPECT_TRUE(std::isnan(stats.MaxAbs(ids[0])));
}

}  // namespace
}  // namespace quadtune
