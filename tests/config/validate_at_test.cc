// config/validate_at.h: the tables that place an Options::Validate rule at
// the YAML key that set the field (FieldKeys, Concat, ValidateAt).
#include "quadtune/config/internal/validate_at.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadtune/config/config_tree.h"
#include "quadtune/core/check.h"
#include "tests/testing/matchers.h"

namespace quadtune::config {
namespace {

// A cost-like config: a weights section and a top-level key.
class FieldTable : public ::testing::Test {
 protected:
  ConfigValue tree_ =
      ParseConfigText("weights:\n  sivcl: -1\n  sst: 2\nunsettled_penalty: 3\n", "t.yaml");
  ConfigMap root_{&tree_, "", ResolvedTree(), Location{"t.yaml", 1, 1}};
  ConfigMap weights_ = root_.Map("weights");
};

void ExpectRow(const FieldKey& row, const std::string& field, const ConfigMap* map,
               const std::string& key) {
  EXPECT_EQ(row.field, field);
  EXPECT_EQ(row.map, map) << field;
  EXPECT_EQ(row.key, key) << field;
}

TEST_F(FieldTable, FieldKeysNamesEachFieldPrefixKeySuffixAtTheGivenMap) {
  const std::vector<FieldKey> rows = FieldKeys(&weights_, {"sivcl", "sst"}, "cost.", "_weight");
  ASSERT_EQ(rows.size(), 2u);
  ExpectRow(rows[0], "cost.sivcl_weight", &weights_, "sivcl");
  ExpectRow(rows[1], "cost.sst_weight", &weights_, "sst");
  // Without prefix and suffix the field is the key.
  const std::vector<FieldKey> same = FieldKeys(&root_, {"unsettled_penalty"});
  ASSERT_EQ(same.size(), 1u);
  ExpectRow(same[0], "unsettled_penalty", &root_, "unsettled_penalty");
}

TEST_F(FieldTable, ConcatKeepsEveryRowOfEveryPartInOrder) {
  const std::vector<FieldKey> table = Concat({FieldKeys(&weights_, {"sivcl", "sst"}, "", "_weight"),
                                              {},
                                              FieldKeys(&root_, {"unsettled_penalty"})});
  ASSERT_EQ(table.size(), 3u);
  ExpectRow(table[0], "sivcl_weight", &weights_, "sivcl");
  ExpectRow(table[1], "sst_weight", &weights_, "sst");
  ExpectRow(table[2], "unsettled_penalty", &root_, "unsettled_penalty");
}

TEST_F(FieldTable, ValidateAtPlacesTheRuleOfARenamedFieldAtTheKeyThatSetIt) {
  const double sivcl = weights_.Number("sivcl", 1.0);
  weights_.Number("sst", 1.0);
  root_.Number("unsettled_penalty", 1.0);
  EXPECT_THROW_MESSAGE(ValidateAt(root_,
                                  Concat({FieldKeys(&weights_, {"sivcl", "sst"}, "", "_weight"),
                                          FieldKeys(&root_, {"unsettled_penalty"})}),
                                  [sivcl] { CheckPositive("CostOptions", "sivcl_weight", sivcl); }),
                       "^t\\.yaml:2:10: weights\\.sivcl = -1: must be > 0$");
}

}  // namespace
}  // namespace quadtune::config
