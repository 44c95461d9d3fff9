// ROAC's tunable gains by name.
//
//   Lambda, Gamma1, K_D, Gamma2          scalar times the identity (thesis Table 4.2):
//                                        setting one sets all four diagonal entries
//   Lambda_z, Lambda_phi, ..., K_D_psi   one diagonal entry (per-axis tuning)
// Every entry must stay > 0 (the Lyapunov requirement); tuning bounds must
// therefore be positive, which TuningProblem checks through the config.
#include <stdexcept>

#include "quadtune/problems/gains.h"

namespace quadtune {
namespace {

constexpr const char* kAxes[4] = {"z", "phi", "theta", "psi"};
constexpr const char* kMatrices[4] = {"Lambda", "Gamma1", "K_D", "Gamma2"};

Vec4<double>* Matrix(RoacSpec* spec, const std::string& name) {
  if (name == "Lambda") return &spec->gains.lambda;
  if (name == "Gamma1") return &spec->gains.gamma1;
  if (name == "K_D") return &spec->gains.k_d;
  if (name == "Gamma2") return &spec->gains.gamma2;
  return nullptr;
}

// Splits "Lambda_phi" into ("Lambda", 1); the whole name gives index -1.
std::pair<std::string, int> Split(const std::string& name) {
  for (int a = 0; a < 4; ++a) {
    const std::string suffix = std::string("_") + kAxes[a];
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return {name.substr(0, name.size() - suffix.size()), a};
  }
  return {name, -1};
}

[[noreturn]] void Unknown(const std::string& name) {
  std::string list;
  for (const auto& k : RoacGainNames()) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown roac gain '" + name + "'; known gains: " + list);
}

}  // namespace

std::vector<std::string> RoacGainNames() {
  std::vector<std::string> names(kMatrices, kMatrices + 4);
  for (const char* m : kMatrices)
    for (const char* a : kAxes) names.push_back(std::string(m) + "_" + a);
  return names;
}

void SetRoacGain(RoacSpec* spec, const std::string& name, double value) {
  const auto [matrix, axis] = Split(name);
  Vec4<double>* m = Matrix(spec, matrix);
  if (m == nullptr) Unknown(name);
  if (axis < 0)
    m->fill(value);
  else
    (*m)[axis] = value;
}

double GetRoacGain(const RoacSpec& spec, const std::string& name) {
  const auto [matrix, axis] = Split(name);
  const Vec4<double>* m = Matrix(const_cast<RoacSpec*>(&spec), matrix);
  if (m == nullptr) Unknown(name);
  return (*m)[axis < 0 ? 0 : axis];
}

}  // namespace quadtune
