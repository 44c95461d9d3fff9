// The scenario signal table (core/signal_table.h): at every time an RK4 run
// on the grid k dt asks (recorded from Rk4Step itself), the tabulated
// references and disturbance are bit for bit what Signal::Evaluate and
// Disturbance::Evaluate give; times off the grid, beyond the table or
// outside the disturbance's window are not found; a table stands in only
// for the very same signals; its memory is bounded; and scenarios with the
// same signals share one table.
#include "quadtune/core/signal_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "quadtune/core/rk4.h"
#include "quadtune/core/scenario.h"

namespace quadtune {
namespace {

bool SameBits(const SignalSample& a, const SignalSample& b) {
  return std::memcmp(&a.value, &b.value, sizeof a.value) == 0 &&
         std::memcmp(&a.rate, &b.rate, sizeof a.rate) == 0 &&
         std::memcmp(&a.acceleration, &b.acceleration, sizeof a.acceleration) == 0;
}
bool SameBits(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

std::array<Signal, 4> References() {
  std::array<Signal, 4> r;
  r[0] = Signal{1.0, {{0.25, 0.5}, {0.6, -0.2}}, {{0.3, 2.0, 0.1}}};
  r[1] = Signal::Constant(0.05);
  r[2] = Signal{0.0, {}, {{0.1, 0.5, 0.0}, {0.02, 7.0, 1.3}}};
  r[3] = Signal{-0.1, {{0.5, 0.3}}, {}};
  return r;
}

Disturbance SomeDisturbance() {
  Disturbance d;
  d.channels[0] = Signal{0.0, {}, {{2.0, 2.0, 1.0}}};
  d.channels[1] = Signal{0.0, {}, {{0.25, 3.0, 1.0}}};
  d.channels[2] = Signal::Constant(0.01);
  d.channels[3] = Signal{0.0, {{0.3, 0.05}}, {{0.05, 1.0, 0.0}}};
  d.start_time = 0.0123;
  d.end_time = 0.7;
  return d;
}

// The times fixed-step RK4 asks over n steps of dt, as the simulator takes
// them: Rk4Step(k dt, dt, ..., (k + 1) dt), then the final sample at n dt.
std::vector<double> StageTimes(double dt, long n) {
  std::vector<double> times;
  std::array<double, 1> x{0.0};
  for (long k = 0; k < n; ++k) {
    const double t = k * dt;
    Rk4Step(
        t, dt, &x,
        [&](double ts, const std::array<double, 1>&, std::array<double, 1>* xd, int) {
          times.push_back(ts);
          (*xd)[0] = 0.0;
        },
        (k + 1) * dt);
  }
  times.push_back(n * dt);
  return times;
}

void ExpectEqualsDirectEvaluation(const SignalTable& table, const std::array<Signal, 4>& refs,
                                  const Disturbance& dist, double t) {
  const SignalTable::Entry e = table.At(t);
  ASSERT_NE(e.reference, nullptr) << "t = " << t;
  for (int c = 0; c < 4; ++c)
    EXPECT_TRUE(SameBits(e.reference->channel[c], refs[c].Evaluate(t))) << "t = " << t;
  if (t >= dist.start_time && t < dist.end_time) {
    ASSERT_NE(e.disturbance, nullptr) << "t = " << t;
    EXPECT_TRUE(SameBits(*e.disturbance, dist.Evaluate(t))) << "t = " << t;
  } else {
    EXPECT_EQ(e.disturbance, nullptr) << "t = " << t;  // zero there, evaluated directly
  }
}

TEST(SignalTable, EveryStageTimeEqualsDirectEvaluationBitForBit) {
  const std::array<Signal, 4> refs = References();
  const Disturbance dist = SomeDisturbance();
  for (double dt : {1e-3, 2e-3, 0.7e-3, 1.0 / 3.0 * 1e-3}) {
    SCOPED_TRACE("dt = " + std::to_string(dt));
    const long n = static_cast<long>(std::lround(1.0 / dt));
    const auto table = SignalTable::Build(refs, dist, dt, n);
    ASSERT_NE(table, nullptr);
    const std::vector<double> times = StageTimes(dt, n);
    ASSERT_EQ(times.size(), static_cast<size_t>(4 * n + 1));
    for (double t : times) ExpectEqualsDirectEvaluation(*table, refs, dist, t);
    EXPECT_EQ(table->reference_entries(), 2 * n + 1);
  }
}

TEST(SignalTable, TimesOffTheGridOrBeyondItAreNotFound) {
  const double dt = 1e-3;
  const auto table = SignalTable::Build(References(), SomeDisturbance(), dt, 1000);
  ASSERT_NE(table, nullptr);
  for (double t : {0.1 * dt, 0.25 * dt, 0.5e-3 + 1e-12, 0.3337, 1.0 + dt, 2.0, -dt, -0.0, -1e-300,
                   std::nan("")}) {
    const SignalTable::Entry e = table->At(t);
    EXPECT_EQ(e.reference, nullptr) << t;
    EXPECT_EQ(e.disturbance, nullptr) << t;
  }
  // One ulp off a grid time.
  const double t = 123 * dt;
  EXPECT_NE(table->At(t).reference, nullptr);
  EXPECT_EQ(table->At(std::nextafter(t, 1.0)).reference, nullptr);
  EXPECT_EQ(table->At(std::nextafter(t, 0.0)).reference, nullptr);
}

TEST(SignalTable, StandsInOnlyForTheSameSignalsBitForBit) {
  const std::array<Signal, 4> refs = References();
  const Disturbance dist = SomeDisturbance();
  const auto table = SignalTable::Build(refs, dist, 1e-3, 100);
  ASSERT_NE(table, nullptr);
  EXPECT_TRUE(table->Matches(refs, dist, 1e-3));
  EXPECT_FALSE(table->Matches(refs, dist, 2e-3));
  std::array<Signal, 4> r = refs;
  r[2].sinusoids[1].phase = std::nextafter(1.3, 2.0);
  EXPECT_FALSE(table->Matches(r, dist, 1e-3));
  r = refs;
  r[1].constant = 0.0;
  std::array<Signal, 4> negative_zero = r;
  negative_zero[1].constant = -0.0;  // == 0.0, but other bits downstream
  const auto zero_table = SignalTable::Build(r, dist, 1e-3, 100);
  EXPECT_FALSE(zero_table->Matches(negative_zero, dist, 1e-3));
  Disturbance d = dist;
  d.end_time = 0.8;
  EXPECT_FALSE(table->Matches(refs, d, 1e-3));
  d = dist;
  d.kind = DisturbanceKind::kForceTorque;
  EXPECT_FALSE(table->Matches(refs, d, 1e-3));
  d = dist;
  d.channels[3].steps.clear();
  EXPECT_FALSE(table->Matches(refs, d, 1e-3));
}

TEST(SignalTable, ConstantSignalsAreNotTabulated) {
  std::array<Signal, 4> constant;
  for (Signal& s : constant) s = Signal::Constant(0.5);
  EXPECT_EQ(SignalTable::Build(constant, Disturbance{}, 1e-3, 1000), nullptr);
  // Only the disturbance: no reference entries.
  const auto table = SignalTable::Build(constant, SomeDisturbance(), 1e-3, 1000);
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->reference_entries(), 0);
  EXPECT_GT(table->disturbance_entries(), 0);
  // The window [0.0123, 0.7) at 1 ms: the half-step grid times 0.0125 ... 0.6995.
  EXPECT_EQ(table->disturbance_begin(), 25);
  EXPECT_EQ(table->disturbance_entries(), 1400 - 25);
  EXPECT_EQ(table->bytes(), static_cast<size_t>(1375 * 32));
}

TEST(SignalTable, MemoryIsBoundedAndTheRestIsEvaluatedDirectly) {
  const std::array<Signal, 4> refs = References();
  const Disturbance dist = SomeDisturbance();
  SignalTableOptions o;
  o.max_bytes = 64 * 1024;
  const double dt = 1e-3;
  const long n = 10000;
  const auto table = SignalTable::Build(refs, dist, dt, n, o);
  ASSERT_NE(table, nullptr);
  EXPECT_LE(table->bytes(), o.max_bytes);
  EXPECT_LT(table->reference_entries(), 2 * n + 1);
  EXPECT_GT(table->reference_entries(), 0);
  long found = 0;
  for (double t : StageTimes(dt, n)) {
    const SignalTable::Entry e = table->At(t);
    if (e.reference == nullptr) continue;
    ++found;
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(SameBits(e.reference->channel[c], refs[c].Evaluate(t)));
  }
  EXPECT_GT(found, 0);
  EXPECT_EQ(table->At(9.0).reference, nullptr);
}

TEST(SignalTable, ScenariosWithTheSameSignalsShareOneTable) {
  Scenario a;
  a.references = References();
  a.disturbance = SomeDisturbance();
  a.simulation.horizon = 1.0;
  Scenario b = a;
  b.plant.mass *= 1.1;         // a sampled variant: the same signals
  b.simulation.horizon = 2.0;  // the longer horizon sets the length
  Scenario c = a;
  c.disturbance.channels[0].sinusoids[0].phase = 1.5;  // other signals
  Scenario d;                                          // nothing to tabulate
  std::vector<Scenario> set = {a, b, c, d};
  AttachSignalTables(&set);
  ASSERT_NE(set[0].signal_table, nullptr);
  EXPECT_EQ(set[0].signal_table, set[1].signal_table);
  EXPECT_EQ(set[0].signal_table->reference_entries(), 2 * 2000 + 1);
  ASSERT_NE(set[2].signal_table, nullptr);
  EXPECT_NE(set[2].signal_table, set[0].signal_table);
  EXPECT_TRUE(set[2].signal_table->Matches(c.references, c.disturbance, c.simulation.time_step));
  EXPECT_EQ(set[3].signal_table, nullptr);
  // A total budget: past it, no more tables.
  AttachSignalTables(&set, set[0].signal_table->bytes());
  EXPECT_NE(set[0].signal_table, nullptr);
  EXPECT_EQ(set[2].signal_table, nullptr);
}

}  // namespace
}  // namespace quadtune
