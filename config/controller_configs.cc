#include "quadtune/config/controller_configs.h"

#include <iterator>
#include <utility>
#include <variant>

#include "quadtune/core/check.h"
#include "quadtune/core/controller.h"
#include "quadtune/problems/controller_registry.h"

namespace quadtune::config {
namespace {

std::vector<std::string> AltitudeAttitudeOutputs(const ControllerSpec&) {
  return AltitudeAttitudeOutputNames();
}

// GAC regulates R itself: its output is the attitude error, and z after it
// where its altitude loop is regulated (core/gac_controller.h).
std::vector<std::string> GacOutputNames(const ControllerSpec& spec) {
  if (std::get<GacSpec>(spec).settings.altitude.regulate_z) return {"attitude_error", "z"};
  return {"attitude_error"};
}

// The row for Spec: the registry's name for it, its section reader and its
// output names.
template <class Spec, Spec (*kRead)(ConfigMap, const Scenario&),
          std::vector<std::string> (*kOutputNames)(const ControllerSpec&) = AltitudeAttitudeOutputs>
constexpr ControllerReader ReaderFor() {
  return {internal::ControllerEntry<Spec>::kName,
          [](ConfigMap section, const Scenario& scenario) -> ControllerSpec {
            return kRead(std::move(section), scenario);
          },
          kOutputNames};
}

constexpr ControllerReader kControllerReaders[] = {
    ReaderFor<BaselineSpec, ReadBaselineSpec>(),
    ReaderFor<RoacSpec, ReadRoacSpec>(),
    ReaderFor<GacSpec, ReadGacSpec, GacOutputNames>(),
    ReaderFor<PdSo3Spec, ReadPdSo3Spec>(),
};
// A spec added to the variant without a row here fails to compile.
static_assert(std::size(kControllerReaders) == std::variant_size_v<ControllerSpec>,
              "one ControllerReader per ControllerSpec alternative");

}  // namespace

std::span<const ControllerReader> ControllerReaders() { return kControllerReaders; }

std::vector<std::string> ControllerOutputNames(const ControllerSpec& spec) {
  const std::string type = ControllerTypeName(spec);
  const ControllerReader* row = nullptr;
  for (const ControllerReader& reader : kControllerReaders)
    if (type == reader.type) row = &reader;
  QUADTUNE_DEMAND(row != nullptr, "every ControllerSpec alternative has a ControllerReader");
  return row->output_names(spec);
}

}  // namespace quadtune::config
