#include "quadtune/core/rotors.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace quadtune {
namespace {

// Whether `p` and `spin` are the '+' frame at arm length p[0][0] (z is free:
// a thrust along body z makes no torque through it).
bool IsPlusFrame(const std::array<RotorPosition, 4>& p, const std::array<double, 4>& spin) {
  const double l = p[0][0];
  return l > 0.0 && p[0][1] == 0.0 && p[1][0] == 0.0 && p[1][1] == -l && p[2][0] == -l &&
         p[2][1] == 0.0 && p[3][0] == 0.0 && p[3][1] == l && spin[0] == 1.0 && spin[1] == -1.0 &&
         spin[2] == 1.0 && spin[3] == -1.0;
}

// The inverse of `m` by Gauss-Jordan elimination with partial pivoting.
// VehicleParams::Validate has refused a singular geometry.
RotorModel::Matrix Inverse(RotorModel::Matrix a) {
  RotorModel::Matrix inv{};
  for (int i = 0; i < 4; ++i) inv[i][i] = 1.0;
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    if (a[pivot][c] == 0.0) throw std::invalid_argument("RotorModel: singular mixer");
    std::swap(a[c], a[pivot]);
    std::swap(inv[c], inv[pivot]);
    const double scale = 1.0 / a[c][c];
    for (int k = 0; k < 4; ++k) {
      a[c][k] *= scale;
      inv[c][k] *= scale;
    }
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int k = 0; k < 4; ++k) {
        a[r][k] -= f * a[c][k];
        inv[r][k] -= f * inv[c][k];
      }
    }
  }
  return inv;
}

}  // namespace

RotorModel::RotorModel(const VehicleParams& params)
    : b_(params.thrust_coeff),
      l_(params.arm_length),
      d_(params.drag_coeff),
      w2_min_(params.w_min * params.w_min),
      w2_max_(params.w_max * params.w_max) {
  params.Validate();
  const std::array<RotorPosition, 4> p = params.RotorPositions();
  plus_ = IsPlusFrame(p, params.spin);
  if (plus_) l_ = p[0][0];
  for (int i = 0; i < 4; ++i) {
    mixer_[0][i] = b_;
    mixer_[1][i] = b_ * p[i][1];
    mixer_[2][i] = -b_ * p[i][0];
    mixer_[3][i] = -d_ * params.spin[i];
  }
  allocation_ = Inverse(mixer_);
}

}  // namespace quadtune
