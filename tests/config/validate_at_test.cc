// config/validate_at.h: the tables that place an Options::Validate rule at
// the YAML key that set the field (FieldKeys, Concat, ValidateAt).
#include "config/validate_at.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/config_tree.h"
#include "core/check.h"
#include "tests/testing/matchers.h"

namespace quadtune::config {
namespace {

constexpr const char* kText = "weights:\n  sivcl: -1\n  sst: 2\nunsettled_penalty: 3\n";

TEST(FieldKeys, NamesEachFieldPrefixKeySuffixAtTheGivenMap) {
  ConfigValue tree = ParseConfigText(kText, "t.yaml");
  ConfigMap root(&tree, "", ResolvedTree(), Location{"t.yaml", 1, 1});
  ConfigMap w = root.Map("weights");
  const std::vector<FieldKey> rows = FieldKeys(&w, {"sivcl", "sst"}, "cost.", "_weight");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].field, "cost.sivcl_weight");
  EXPECT_EQ(rows[0].key, "sivcl");
  EXPECT_EQ(rows[0].map, &w);
  EXPECT_EQ(rows[1].field, "cost.sst_weight");
  EXPECT_EQ(rows[1].key, "sst");
  // Without prefix and suffix the field is the key.
  const std::vector<FieldKey> same = FieldKeys(&root, {"unsettled_penalty"});
  ASSERT_EQ(same.size(), 1u);
  EXPECT_EQ(same[0].field, "unsettled_penalty");
  EXPECT_EQ(same[0].map, &root);
}

TEST(Concat, KeepsEveryRowOfEveryPartInOrder) {
  ConfigValue tree = ParseConfigText(kText, "t.yaml");
  ConfigMap root(&tree, "", ResolvedTree(), Location{"t.yaml", 1, 1});
  ConfigMap w = root.Map("weights");
  const std::vector<FieldKey> table = Concat({FieldKeys(&w, {"sivcl", "sst"}, "", "_weight"),
                                              {},
                                              FieldKeys(&root, {"unsettled_penalty"})});
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[0].field, "sivcl_weight");
  EXPECT_EQ(table[1].field, "sst_weight");
  EXPECT_EQ(table[2].field, "unsettled_penalty");
  EXPECT_EQ(table[2].map, &root);
}

TEST(ValidateAt, PlacesTheRuleOfARenamedFieldAtTheKeyThatSetIt) {
  ConfigValue tree = ParseConfigText(kText, "t.yaml");
  ConfigMap root(&tree, "", ResolvedTree(), Location{"t.yaml", 1, 1});
  ConfigMap w = root.Map("weights");
  const double sivcl = w.Number("sivcl", 1.0);
  w.Number("sst", 1.0);
  root.Number("unsettled_penalty", 1.0);
  EXPECT_THROW_MESSAGE(ValidateAt(root,
                                  Concat({FieldKeys(&w, {"sivcl", "sst"}, "", "_weight"),
                                          FieldKeys(&root, {"unsettled_penalty"})}),
                                  [sivcl] { CheckPositive("CostOptions", "sivcl_weight", sivcl); }),
                       "^t\\.yaml:2:10: weights\\.sivcl = -1: must be > 0$");
}

}  // namespace
}  // namespace quadtune::config
