// core/check.h: each check accepts what its rule allows and refuses the rest
// (NaN included) with one CheckError whose fields and message are pinned
// here; QUADTUNE_DEMAND throws std::logic_error naming the file and line.
#include "quadtune/core/check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "quadtune/core/roac_controller.h"

namespace quadtune {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The CheckError `f` throws (fails the test when it throws none).
template <typename F>
CheckError Caught(F&& f) {
  try {
    f();
  } catch (const CheckError& e) {
    return e;
  }
  ADD_FAILURE() << "no CheckError";
  return CheckError("", "", "", "");
}

TEST(CheckError, MessageNamesTheStructTheFieldTheValueAndTheRule) {
  const CheckError e("RoacOptions", "min_tilt_cosine", "1.5", "must be in (0, 1]");
  EXPECT_STREQ(e.what(), "Invalid RoacOptions::min_tilt_cosine = 1.5: must be in (0, 1]");
  EXPECT_EQ(e.struct_name(), "RoacOptions");
  EXPECT_EQ(e.field(), "min_tilt_cosine");
  EXPECT_EQ(e.value(), "1.5");
  EXPECT_EQ(e.rule(), "must be in (0, 1]");
  // One type for callers that catch what Validate always threw.
  const std::invalid_argument& base = e;
  EXPECT_STREQ(base.what(), e.what());
}

TEST(CheckError, AnEmptyValueIsLeftOutOfTheMessage) {
  const CheckError e("CostOptions", "sst_channel_weights", "", "has 2 entries, expected 4");
  EXPECT_STREQ(e.what(), "Invalid CostOptions::sst_channel_weights: has 2 entries, expected 4");
}

TEST(CheckError, SplitsTheFieldIntoItsNameAndTrailingIndex) {
  EXPECT_EQ(CheckError("S", "lambda[2]", "", "").FieldName(), "lambda");
  EXPECT_EQ(CheckError("S", "lambda[2]", "", "").FieldIndex(), 2);
  EXPECT_EQ(CheckError("S", "changes[11].time", "", "").FieldName(), "changes[11].time");
  EXPECT_EQ(CheckError("S", "changes[11].time", "", "").FieldIndex(), -1);
  EXPECT_EQ(CheckError("S", "changes[1].inertia_factor[0]", "", "").FieldName(),
            "changes[1].inertia_factor");
  EXPECT_EQ(CheckError("S", "changes[1].inertia_factor[0]", "", "").FieldIndex(), 0);
  EXPECT_EQ(CheckError("S", "time_step", "", "").FieldName(), "time_step");
  EXPECT_EQ(CheckError("S", "time_step", "", "").FieldIndex(), -1);
  EXPECT_EQ(CheckError("S", "odd[x]", "", "").FieldIndex(), -1);
  EXPECT_EQ(CheckError("S", "odd[]", "", "").FieldIndex(), -1);
}

TEST(CheckValueText, WritesSixSignificantDigitsAndIntegersWhole) {
  EXPECT_EQ(CheckValueText(0.1), "0.1");  // not std::to_string's 0.100000
  EXPECT_EQ(CheckValueText(1.0 / 3.0), "0.333333");
  EXPECT_EQ(CheckValueText(225.1234567), "225.123");
  EXPECT_EQ(CheckValueText(1e-9), "1e-09");
  EXPECT_EQ(CheckValueText(-kInf), "-inf");
  EXPECT_EQ(CheckValueText(kNan).find("nan") != std::string::npos, true);
  EXPECT_EQ(CheckValueText(1234567), "1234567");
  EXPECT_EQ(CheckValueText(int64_t{-3}), "-3");
}

TEST(Indexed, AppendsTheIndex) { EXPECT_EQ(Indexed("a_min", 3), "a_min[3]"); }

TEST(CheckGt, RefusesTheBoundAndBelowAndNan) {
  EXPECT_NO_THROW(CheckGt("S", "f", 0.5, 0.0));
  EXPECT_STREQ(Caught([] { CheckGt("S", "f", 0.0, 0.0); }).what(), "Invalid S::f = 0: must be > 0");
  EXPECT_STREQ(Caught([] { CheckGt("S", "f", kNan, 0.0); }).rule().c_str(), "must be > 0");
  EXPECT_STREQ(Caught([] { CheckGt("S", "n", 0, 0); }).what(), "Invalid S::n = 0: must be > 0");
}

TEST(CheckGt, NamesABoundThatIsAnotherField) {
  const CheckError e = Caught([] { CheckGt("RoacBounds", "a_max[0]", 0.1, 0.2, "a_min[0]"); });
  EXPECT_STREQ(e.what(), "Invalid RoacBounds::a_max[0] = 0.1: must be > a_min[0] (0.2)");
  EXPECT_EQ(e.bound_field(), "a_min[0]");
  EXPECT_EQ(Caught([] { CheckGt("S", "f", 0.0, 0.0); }).bound_field(), "");
}

TEST(CheckGe, AcceptsTheBound) {
  EXPECT_NO_THROW(CheckGe("S", "f", 0.0, 0.0));
  EXPECT_STREQ(Caught([] { CheckGe("S", "f", -0.5, 0.0); }).what(),
               "Invalid S::f = -0.5: must be >= 0");
  EXPECT_THROW(CheckGe("S", "f", kNan, 0.0), CheckError);
}

TEST(CheckLt, RefusesTheBound) {
  EXPECT_NO_THROW(CheckLt("S", "f", -1.0, 0.0));
  EXPECT_STREQ(Caught([] { CheckLt("Envelope", "min_altitude", 5.0, 5.0, "max_altitude"); }).what(),
               "Invalid Envelope::min_altitude = 5: must be < max_altitude (5)");
  EXPECT_THROW(CheckLt("S", "f", kNan, 0.0), CheckError);
}

TEST(CheckLe, AcceptsTheBound) {
  EXPECT_NO_THROW(CheckLe("S", "f", 1.0, 1.0));
  EXPECT_STREQ(Caught([] { CheckLe("S", "f", 1.5, 1.0); }).what(),
               "Invalid S::f = 1.5: must be <= 1");
  EXPECT_THROW(CheckLe("S", "f", kNan, 1.0), CheckError);
}

TEST(CheckIn, StatesWhichEndsBelong) {
  EXPECT_STREQ(Caught([] { CheckIn("S", "f", 0.0, 0.0, 1.0, Ends::kOpenClosed); }).rule().c_str(),
               "must be in (0, 1]");
  EXPECT_NO_THROW(CheckIn("S", "f", 1.0, 0.0, 1.0, Ends::kOpenClosed));
  EXPECT_STREQ(Caught([] { CheckIn("S", "f", 1.0, 0.0, 1.0, Ends::kClosedOpen); }).rule().c_str(),
               "must be in [0, 1)");
  EXPECT_NO_THROW(CheckIn("S", "f", 0.0, 0.0, 1.0, Ends::kClosedOpen));
  EXPECT_STREQ(Caught([] { CheckIn("S", "f", 1.0, 0.0, 1.0, Ends::kOpen); }).rule().c_str(),
               "must be in (0, 1)");
  EXPECT_THROW(CheckIn("S", "f", 0.0, 0.0, 1.0, Ends::kOpen), CheckError);
  EXPECT_NO_THROW(CheckIn("S", "f", 0.0, 0.0, 1.0, Ends::kClosed));
  EXPECT_NO_THROW(CheckIn("S", "f", 1.0, 0.0, 1.0, Ends::kClosed));
  EXPECT_STREQ(Caught([] { CheckIn("S", "f", 2.0, 0.0, 1.0, Ends::kClosed); }).what(),
               "Invalid S::f = 2: must be in [0, 1]");
  EXPECT_THROW(CheckIn("S", "f", kNan, 0.0, 1.0, Ends::kClosed), CheckError);
  EXPECT_STREQ(Caught([] { CheckIn("S", "n", 7, 0, 5, Ends::kClosed); }).what(),
               "Invalid S::n = 7: must be in [0, 5]");
}

TEST(CheckFinite, RefusesInfinityAndNan) {
  EXPECT_NO_THROW(CheckFinite("S", "f", -1e300));
  EXPECT_STREQ(Caught([] { CheckFinite("S", "f", kInf); }).what(),
               "Invalid S::f = inf: must be finite");
  EXPECT_THROW(CheckFinite("S", "f", kNan), CheckError);
}

TEST(CheckPositive, StatesTheRuleTheValueBroke) {
  EXPECT_NO_THROW(CheckPositive("S", "f", 1e-300));
  EXPECT_STREQ(Caught([] { CheckPositive("S", "f", 0.0); }).what(),
               "Invalid S::f = 0: must be > 0");
  EXPECT_STREQ(Caught([] { CheckPositive("S", "f", kInf); }).what(),
               "Invalid S::f = inf: must be finite");
  EXPECT_THROW(CheckPositive("S", "f", kNan), CheckError);
}

TEST(CheckNonNegative, AcceptsZeroAndRefusesInfinity) {
  EXPECT_NO_THROW(CheckNonNegative("S", "f", 0.0));
  EXPECT_STREQ(Caught([] { CheckNonNegative("S", "f", -1.0); }).what(),
               "Invalid S::f = -1: must be >= 0");
  EXPECT_STREQ(Caught([] { CheckNonNegative("S", "f", kInf); }).rule().c_str(), "must be finite");
}

TEST(Check, UsesTheGivenRule) {
  EXPECT_NO_THROW(CheckThat(true, "S", "f", 1.0, "must be odd"));
  EXPECT_STREQ(Caught([] { CheckThat(false, "S", "f", 2.0, "must be odd"); }).what(),
               "Invalid S::f = 2: must be odd");
}

TEST(CheckFail, ThrowsTheGivenParts) {
  const CheckError e = Caught([] { CheckFail("RunOptions", "seed", "unset", "must be set"); });
  EXPECT_STREQ(e.what(), "Invalid RunOptions::seed = unset: must be set");
}

// A Validate written with the checks throws their structured error.
TEST(CheckInValidate, RoacOptionsReportsMinTiltCosine) {
  RoacOptions o;
  o.min_tilt_cosine = 1.5;
  const CheckError e = Caught([&] { o.Validate(); });
  EXPECT_EQ(e.struct_name(), "RoacOptions");
  EXPECT_EQ(e.field(), "min_tilt_cosine");
  EXPECT_STREQ(e.what(), "Invalid RoacOptions::min_tilt_cosine = 1.5: must be in (0, 1]");
}

TEST(QuadtuneDemand, PassesWhenTheConditionHolds) {
  EXPECT_NO_THROW(QUADTUNE_DEMAND(1 + 1 == 2, "arithmetic"));
}

TEST(QuadtuneDemand, ThrowsLogicErrorWithFileLineConditionAndMessage) {
  const int line = __LINE__ + 2;
  try {
    QUADTUNE_DEMAND(2 < 1, "two is not below one");
    FAIL() << "no throw";
  } catch (const std::invalid_argument&) {
    FAIL() << "a programmer error must not look like a user error";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), std::string(__FILE__) + ":" + std::to_string(line) +
                                         ": QUADTUNE_DEMAND(2 < 1) failed: two is not below one");
  }
}

}  // namespace
}  // namespace quadtune
