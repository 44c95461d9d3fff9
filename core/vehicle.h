// Vehicle parameters of the quadrotor (docs/model.md section 1, thesis Table 4.1).
#pragma once

#include <array>
#include <string>

namespace quadtune {

// Where the rotors sit (docs/model.md section 3). kPlus and kX place four
// rotors at arm_length from the centre of mass; kExplicit takes
// VehicleParams::rotor_positions.
//   kPlus: rotor 1 on +x, 2 on -y, 3 on -x, 4 on +y (the thesis's).
//   kX:    the '+' frame turned 45 deg about +z: rotor 1 front-left
//          (+x, +y), 2 front-right (+x, -y), 3 back-right, 4 back-left, each
//          at arm_length / sqrt(2) from both axes.
enum class RotorLayout { kPlus, kX, kExplicit };

// A hub position in body coordinates (x forward, y left, z up), m.
using RotorPosition = std::array<double, 3>;

// Aerodynamic drag (docs/model.md section 4.1, core/aerodynamics.h), off
// (all zero) by default: the thesis's plant has none.
struct AeroParams {
  // Parasitic drag D = -|v_a| diag(c) v_a at the centre of mass,
  // N/(m/s)^2 along body x, y, z.
  std::array<double, 3> body_drag = {0.0, 0.0, 0.0};
  // Rotor drag H_i = -w_i diag(k_d, k_d, k_z) v_i at each hub: k_d
  // (in-plane, the H-force) and k_z (along the rotor axis, induced inflow),
  // N/(rad/s * m/s) = kg/rad.
  double rotor_drag = 0.0;
  double induced_drag = 0.0;

  bool Enabled() const {
    return body_drag[0] != 0.0 || body_drag[1] != 0.0 || body_drag[2] != 0.0 || rotor_drag != 0.0 ||
           induced_drag != 0.0;
  }
};

struct VehicleParams {
  double g = 9.81;                // gravity, m/s^2 (the thesis prints "9.8°": a typo for 9.81)
  double mass = 0.650;            // kg
  double Ixx = 7.5e-3;            // kg m^2
  double Iyy = 7.5e-3;            // kg m^2
  double Izz = 1.3e-2;            // kg m^2
  double Jr = 6e-5;               // rotor inertia, kg m^2
  double arm_length = 0.23;       // L, m
  double thrust_coeff = 3.13e-5;  // b, N s^2 (f_i = b w_i^2)
  double drag_coeff = 7.5e-7;     // d, N m s^2 (yaw reaction d w_i^2)
  // Rotor-speed limits, rad/s. The thesis gives none. The default maximum
  // leaves headroom for hover at twice the nominal mass (w_h(2m) = 319 rad/s)
  // and for the set-point manoeuvre; the minimum keeps the motors spinning.
  double w_min = 0.0;
  double w_max = 400.0;
  // First-order motor time constant, s (w' = (w_cmd - w)/tau). 0 = ideal motor.
  double motor_time_constant = 0.0;
  // Spin directions s_i about body z. docs/model.md section 3: s = [+1, -1, +1, -1]
  // keeps the thesis's yaw row u4 = d(-w1^2 + w2^2 - w3^2 + w4^2), and then
  // Omega_r = sum s_i w_i = w1 - w2 + w3 - w4.
  std::array<double, 4> spin = {+1.0, -1.0, +1.0, -1.0};
  RotorLayout layout = RotorLayout::kPlus;
  // The hub positions for layout kExplicit (ignored otherwise): the mixer
  // must make thrust and the three torques independently, and the thrust
  // centre must be the centre of mass (sum of x and of y zero), so that
  // hover is four equal speeds.
  std::array<RotorPosition, 4> rotor_positions{};
  AeroParams aero;

  // The hub positions in force: the layout's at arm_length, or
  // rotor_positions.
  std::array<RotorPosition, 4> RotorPositions() const;

  // Hover rotor speed sqrt(m g / (4 b)), rad/s.
  double HoverRotorSpeed() const;
  // Throws std::invalid_argument naming the field, its value and the rule.
  void Validate() const;
};

}  // namespace quadtune
