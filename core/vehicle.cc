#include "quadtune/core/vehicle.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {
namespace {

// The determinant of a 4x4 matrix by cofactor expansion along the first
// row (a check at construction, not a hot path).
double Determinant4(const double (&m)[4][4]) {
  auto det3 = [&m](int c0, int c1, int c2) {
    return m[1][c0] * (m[2][c1] * m[3][c2] - m[2][c2] * m[3][c1]) -
           m[1][c1] * (m[2][c0] * m[3][c2] - m[2][c2] * m[3][c0]) +
           m[1][c2] * (m[2][c0] * m[3][c1] - m[2][c1] * m[3][c0]);
  };
  return m[0][0] * det3(1, 2, 3) - m[0][1] * det3(0, 2, 3) + m[0][2] * det3(0, 1, 3) -
         m[0][3] * det3(0, 1, 2);
}

}  // namespace

double VehicleParams::HoverRotorSpeed() const { return std::sqrt(mass * g / (4.0 * thrust_coeff)); }

std::array<RotorPosition, 4> VehicleParams::RotorPositions() const {
  switch (layout) {
    case RotorLayout::kPlus: {
      const double l = arm_length;
      return {{{l, 0.0, 0.0}, {0.0, -l, 0.0}, {-l, 0.0, 0.0}, {0.0, l, 0.0}}};
    }
    case RotorLayout::kX: {
      const double a = arm_length * M_SQRT1_2;
      return {{{a, a, 0.0}, {a, -a, 0.0}, {-a, -a, 0.0}, {-a, a, 0.0}}};
    }
    case RotorLayout::kExplicit: break;
  }
  return rotor_positions;
}

void VehicleParams::Validate() const {
  constexpr const char* kStruct = "VehicleParams";
  CheckPositive(kStruct, "g", g);
  CheckPositive(kStruct, "mass", mass);
  CheckPositive(kStruct, "Ixx", Ixx);
  CheckPositive(kStruct, "Iyy", Iyy);
  CheckPositive(kStruct, "Izz", Izz);
  CheckPositive(kStruct, "arm_length", arm_length);
  CheckPositive(kStruct, "thrust_coeff", thrust_coeff);
  CheckPositive(kStruct, "drag_coeff", drag_coeff);
  CheckPositive(kStruct, "w_max", w_max);
  CheckNonNegative(kStruct, "Jr", Jr);
  CheckGe(kStruct, "w_min", w_min, 0.0);
  CheckGt(kStruct, "w_max", w_max, w_min, "w_min");
  CheckNonNegative(kStruct, "motor_time_constant", motor_time_constant);
  for (int i = 0; i < 4; ++i)
    CheckThat(spin[i] == 1.0 || spin[i] == -1.0, kStruct, Indexed("spin", i), spin[i],
              "must be +1 or -1");
  if (spin[0] + spin[1] + spin[2] + spin[3] != 0.0)
    CheckFail(kStruct, "spin", "", "two rotors must spin each way");
  for (int k = 0; k < 3; ++k)
    CheckNonNegative(kStruct, Indexed("aero.body_drag", k), aero.body_drag[k]);
  CheckNonNegative(kStruct, "aero.rotor_drag", aero.rotor_drag);
  CheckNonNegative(kStruct, "aero.induced_drag", aero.induced_drag);
  if (layout != RotorLayout::kExplicit) return;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k)
      CheckFinite(kStruct, Indexed("rotor_positions", i) + "[" + std::to_string(k) + "]",
                  rotor_positions[i][k]);
  // Independence: the mixer's columns, scaled to be dimensionless (rows
  // 1, y_i / r, -x_i / r, -s_i with r the largest lever), must span R^4.
  // Its determinant is -8 for the '+' frame and -16 for the 'x' frame, 0
  // for one that cannot (spins +1, +1, -1, -1 on either: yaw and a tilt
  // share a column pattern); below 1e-6 the allocation would amplify
  // round-off by more than a million.
  double r = 0.0;
  for (const RotorPosition& p : rotor_positions)
    r = std::max({r, std::fabs(p[0]), std::fabs(p[1])});
  if (!(r > 0.0)) CheckFail(kStruct, "rotor_positions", "", "must not all lie on the z axis");
  double m[4][4];
  for (int i = 0; i < 4; ++i) {
    m[0][i] = 1.0;
    m[1][i] = rotor_positions[i][1] / r;
    m[2][i] = -rotor_positions[i][0] / r;
    m[3][i] = -spin[i];
  }
  if (!(std::fabs(Determinant4(m)) > 1e-6))
    CheckFail(kStruct, "rotor_positions", "",
              "cannot produce independent thrust and roll, pitch and yaw torques (the mixer "
              "matrix is singular: determinant " +
                  CheckValueText(Determinant4(m)) + " of the normalised matrix)");
  double sx = 0.0, sy = 0.0;
  for (const RotorPosition& p : rotor_positions) {
    sx += p[0];
    sy += p[1];
  }
  if (std::fabs(sx) > 1e-9 * r || std::fabs(sy) > 1e-9 * r)
    CheckFail(kStruct, "rotor_positions", "",
              "the thrust centre (mean hub position " + CheckValueText(sx / 4) + ", " +
                  CheckValueText(sy / 4) +
                  " m) must be the centre of mass: hover is four equal speeds in this model");
}

}  // namespace quadtune
