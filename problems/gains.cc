#include "quadtune/problems/gains.h"

#include <stdexcept>

#include "quadtune/problems/controller_registry.h"

namespace quadtune {
namespace {

double* BaselineGain(BaselineGains* g, const std::string& name) {
  if (name == "kp_z") return &g->kp_z;
  if (name == "kd_z") return &g->kd_z;
  const char* axes[3] = {"phi", "theta", "psi"};
  for (int i = 0; i < 3; ++i) {
    if (name == std::string("kp_") + axes[i]) return &g->kp_attitude[i];
    if (name == std::string("kd_") + axes[i]) return &g->kd_attitude[i];
  }
  return nullptr;
}

[[noreturn]] void Unknown(const std::string& type, const std::string& name,
                          const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown " + type + " gain '" + name + "'; known gains: " + list);
}

}  // namespace

void SetGain(ControllerSpec* spec, const std::string& name, double value) {
  internal::VisitControllerEntry(*spec,
                                 [&](auto entry, auto& s) { entry.SetGain(&s, name, value); });
}

double GetGain(const ControllerSpec& spec, const std::string& name) {
  return internal::VisitControllerEntry(
      spec, [&](auto entry, const auto& s) { return entry.GetGain(s, name); });
}

std::vector<std::string> GainNames(const ControllerSpec& spec) {
  return internal::VisitControllerEntry(spec,
                                        [](auto entry, const auto&) { return entry.GainNames(); });
}

std::vector<GainConstraint> GainConstraints(const ControllerSpec& spec) {
  return internal::VisitControllerEntry(
      spec, [](auto entry, const auto& s) { return entry.GainConstraints(s); });
}

namespace internal {

std::vector<std::string> BaselineGainNames() {
  return {"kp_z",     "kd_z",   "kp_attitude", "kd_attitude", "kp_phi",
          "kp_theta", "kp_psi", "kd_phi",      "kd_theta",    "kd_psi"};
}

void SetBaselineGain(BaselineSpec* spec, const std::string& name, double value) {
  BaselineGains& b = spec->gains;
  if (name == "kp_attitude" || name == "kd_attitude") {
    auto& v = name == "kp_attitude" ? b.kp_attitude : b.kd_attitude;
    v = {value, value, value};
    return;
  }
  double* g = BaselineGain(&b, name);
  if (g == nullptr) Unknown("baseline", name, BaselineGainNames());
  *g = value;
}

double GetBaselineGain(const BaselineSpec& spec, const std::string& name) {
  BaselineGains b = spec.gains;
  if (name == "kp_attitude") return b.kp_attitude[0];
  if (name == "kd_attitude") return b.kd_attitude[0];
  const double* g = BaselineGain(&b, name);
  if (g == nullptr) Unknown("baseline", name, BaselineGainNames());
  return *g;
}

}  // namespace internal

}  // namespace quadtune
