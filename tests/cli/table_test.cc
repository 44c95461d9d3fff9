// The one Table behind every CSV, Markdown and JSON table, and the number
// formats of reports (cli/io/table.h, cli/io/numbers.h).
#include "cli/io/table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "quadtune/jobs/numbers.h"

namespace quadtune::cli {
namespace {

Table Sample() {
  Table t(
      std::vector<Table::Column>{{"name"}, {"J", 3}, {"full", 0}, {"n"}, {"settle", 3, "never"}});
  t.AddRow({std::string("pso"), 14.28163, 0.1, Table::Count(600), 2.5});
  t.AddRow(
      {std::string("a, \"b\""), Table::Number(NAN), 1.0 / 3.0, Table::Count(-2), Table::Missing{}});
  return t;
}

TEST(Table, CsvKeepsFullPrecisionLeavesMissingCellsEmptyAndQuotesWhatNeedsIt) {
  EXPECT_EQ(Sample().Csv(),
            "name,J,full,n,settle\n"
            "pso,14.28163,0.1,600,2.5\n"
            "\"a, \"\"b\"\"\",,0.3333333333333333,-2,\n");
}

TEST(Table, CsvNumbersReadBackAsTheSameDouble) {
  Table t(std::vector<std::string>{"x"});
  const double values[] = {0.1, 1e-300, 123456789.123456789, -2.5e17, 5e-324};
  for (double v : values) t.AddRow({v});
  const std::string csv = t.Csv();
  size_t pos = csv.find('\n') + 1;
  for (double v : values) {
    const size_t end = csv.find('\n', pos);
    EXPECT_EQ(std::strtod(csv.substr(pos, end - pos).c_str(), nullptr), v);
    pos = end + 1;
  }
}

TEST(Table, MarkdownWritesEachColumnToItsDigitsAndItsMissingText) {
  EXPECT_EQ(Sample().Markdown(),
            "| name | J | full | n | settle |\n"
            "|---|---|---|---|---|\n"
            "| pso | 14.3 | 0.1 | 600 | 2.5 |\n"
            "| a, \"b\" | n/a | 0.3333333333333333 | -2 | never |\n");
}

TEST(Table, JsonIsAnArrayOfObjectsWithNullForMissing) {
  const nlohmann::ordered_json j = Sample().Json();
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["name"], "pso");
  EXPECT_EQ(j[0]["n"].get<int64_t>(), 600);
  EXPECT_TRUE(j[0]["n"].is_number_integer());
  EXPECT_EQ(j[0]["J"].get<double>(), 14.28163);
  EXPECT_TRUE(j[1]["J"].is_null());
  EXPECT_TRUE(j[1]["settle"].is_null());
  EXPECT_EQ(j[1].begin().key(), "name");  // column order kept
}

TEST(Table, ARowOfTheWrongWidthIsAProgrammerError) {
  Table t(std::vector<std::string>{"a", "b"});
  EXPECT_THROW(t.AddRow({1.0}), std::logic_error);
  EXPECT_TRUE(t.rows().empty());
}

TEST(Numbers, SignificantDigitsNotApplicableAndNull) {
  EXPECT_EQ(jobs::Significant(49.62773149108772), "49.6277");
  EXPECT_EQ(jobs::Significant(0.5019173081427617), "0.501917");
  EXPECT_EQ(jobs::Significant(1234567.0), "1.23457e+06");
  EXPECT_EQ(jobs::Significant(2.0), "2");
  EXPECT_EQ(jobs::Significant(0.000123456789, 3), "0.000123");
  EXPECT_EQ(jobs::Significant(NAN), "n/a");
  EXPECT_EQ(jobs::Significant(std::numeric_limits<double>::infinity()), "n/a");
  EXPECT_EQ(jobs::CsvNumber(NAN), "");
  EXPECT_EQ(jobs::CsvNumber(0.1), "0.1");
  EXPECT_TRUE(jobs::JsonNumber(NAN).is_null());
  EXPECT_TRUE(jobs::JsonNumber(-std::numeric_limits<double>::infinity()).is_null());
  EXPECT_EQ(jobs::JsonNumber(2.5).get<double>(), 2.5);
}

TEST(Numbers, MedianOfOddEvenAndNone) {
  EXPECT_EQ(jobs::Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(jobs::Median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_TRUE(std::isnan(jobs::Median({})));
}

}  // namespace
}  // namespace quadtune::cli
