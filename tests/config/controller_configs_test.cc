// The controller readers' table (config/controller_configs.h): one row per
// ControllerSpec alternative, named as the problems layer's registry names
// it, and the one source of controller.type's valid values, its default, its
// error message and its did-you-mean.
#include "quadtune/config/controller_configs.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "quadtune/config/run_config.h"
#include "quadtune/problems/controller_spec.h"
#include "tests/testing/matchers.h"

namespace quadtune {
namespace {

// The alternative at `index` of the variant, default-constructed.
template <size_t... I>
ControllerSpec AlternativeAt(size_t index, std::index_sequence<I...>) {
  ControllerSpec spec;
  ((index == I ? (spec = std::variant_alternative_t<I, ControllerSpec>{}, 0) : 0), ...);
  return spec;
}

TEST(ControllerReaders, HoldOneRowPerSpecNamedAsTheRegistryNamesIt) {
  const auto readers = config::ControllerReaders();
  ASSERT_EQ(readers.size(), std::variant_size_v<ControllerSpec>);
  for (size_t i = 0; i < readers.size(); ++i) {
    const ControllerSpec spec =
        AlternativeAt(i, std::make_index_sequence<std::variant_size_v<ControllerSpec>>{});
    EXPECT_EQ(readers[i].type, ControllerTypeName(spec)) << "row " << i;
  }
}

TEST(ControllerReaders, EachRowReadsItsTypeAndReportsItsOutputs) {
  for (const config::ControllerReader& reader : config::ControllerReaders()) {
    const std::string type = reader.type;
    const config::RunConfig rc =
        config::ParseRunConfig("controller:\n  type: " + type + "\n", "test.yaml");
    EXPECT_EQ(ControllerTypeName(rc.controller), type);
    // GAC regulates R itself; the others z and the three Euler angles.
    const std::vector<std::string> expected =
        type == "gac" ? std::vector<std::string>{"attitude_error"}
                      : std::vector<std::string>{"z", "phi", "theta", "psi"};
    EXPECT_EQ(config::ControllerOutputNames(rc.controller), expected) << type;
    EXPECT_EQ(rc.scenario.simulation.settling_bands.size(), expected.size()) << type;
  }
}

TEST(ControllerReaders, TheFirstRowIsTheDefaultType) {
  const config::RunConfig rc = config::ParseRunConfig("name: t\n", "test.yaml");
  EXPECT_EQ(ControllerTypeName(rc.controller), config::ControllerReaders()[0].type);
  EXPECT_TRUE(std::holds_alternative<BaselineSpec>(rc.controller));
}

TEST(ControllerReaders, AnUnknownTypeListsTheRowsAndSuggestsTheNearest) {
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig("controller:\n  type: pd_so\n", "test.yaml"),
      "^test\\.yaml:2:9: controller\\.type = pd_so: must be one of: baseline, roac, gac, pd_so3 "
      "\\(did you mean 'pd_so3'\\?\\)$");
  EXPECT_THROW_MESSAGE(
      config::ParseRunConfig("controller:\n  type: gac\n  pd_so3: {}\n", "test.yaml"),
      "^test\\.yaml:3:11: controller\\.pd_so3 = \\(a map\\): is a section for controller\\.type = "
      "pd_so3, but type is gac$");
}

}  // namespace
}  // namespace quadtune
