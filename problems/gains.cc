#include "problems/gains.h"

#include <stdexcept>

namespace quadtune {
namespace {

std::vector<std::string> BaselineGainNames() {
  return {"kp_z",     "kd_z",   "kp_attitude", "kd_attitude", "kp_phi",
          "kp_theta", "kp_psi", "kd_phi",      "kd_theta",    "kd_psi"};
}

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
  if (auto* r = std::get_if<RoacSpec>(spec)) return SetRoacGain(r, name, value);
  if (auto* g = std::get_if<GacSpec>(spec)) return SetGacGain(g, name, value);
  BaselineGains& b = std::get<BaselineSpec>(*spec).gains;
  if (name == "kp_attitude" || name == "kd_attitude") {
    auto& v = name == "kp_attitude" ? b.kp_attitude : b.kd_attitude;
    v = {value, value, value};
    return;
  }
  double* g = BaselineGain(&b, name);
  if (g == nullptr) Unknown("baseline", name, BaselineGainNames());
  *g = value;
}

double GetGain(const ControllerSpec& spec, const std::string& name) {
  if (const auto* r = std::get_if<RoacSpec>(&spec)) return GetRoacGain(*r, name);
  if (const auto* g = std::get_if<GacSpec>(&spec)) return GetGacGain(*g, name);
  BaselineGains b = std::get<BaselineSpec>(spec).gains;
  if (name == "kp_attitude") return b.kp_attitude[0];
  if (name == "kd_attitude") return b.kd_attitude[0];
  const double* g = BaselineGain(&b, name);
  if (g == nullptr) Unknown("baseline", name, BaselineGainNames());
  return *g;
}

std::vector<std::string> GainNames(const ControllerSpec& spec) {
  if (std::holds_alternative<RoacSpec>(spec)) return RoacGainNames();
  if (std::holds_alternative<GacSpec>(spec)) return GacGainNames();
  return BaselineGainNames();
}

std::vector<GainConstraint> GainConstraints(const ControllerSpec& spec) {
  if (const auto* g = std::get_if<GacSpec>(&spec)) return GacGainConstraints(*g);
  return {};
}

}  // namespace quadtune
