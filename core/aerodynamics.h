// Parasitic body drag and rotor drag (docs/model.md section 4.1), the
// published first-order model that RotorPy's Multirotor implements:
//
//   v_a = R^T (v - wind)                        body-frame airspeed
//   D   = -|v_a| diag(c_x, c_y, c_z) v_a        parasitic drag, at the CoM
//   v_i = v_a + Omega x r_i                     airspeed at hub i
//   H_i = -w_i diag(k_d, k_d, k_z) v_i          rotor drag (H-force), at hub i
//   F_b = D + sum_i H_i,  M_b = sum_i r_i x H_i
//
// Every term opposes the air's motion relative to the vehicle, so the drag
// power F_b . v_a + M_b . Omega = D . v_a + sum_i H_i . v_i <= 0 (w_i >= 0):
// drag only takes energy out (tests/core/aerodynamics_test.cc).
#pragma once

#include <array>

#include "quadtune/core/linalg.h"
#include "quadtune/core/scalar.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

// The body-frame drag force (N) and moment (N m).
template <typename T>
struct AeroWrench {
  Vec3<T> force;
  Vec3<T> moment;
};

class AeroModel {
 public:
  explicit AeroModel(const VehicleParams& params)
      : enabled_(params.aero.Enabled()),
        body_drag_(params.aero.body_drag),
        rotor_drag_(params.aero.rotor_drag),
        induced_drag_(params.aero.induced_drag),
        hubs_(params.RotorPositions()) {}

  bool enabled() const { return enabled_; }

  // The wrench for the rotation `r` (row-major), the inertial velocity `v`,
  // the world-frame wind, the body rates and the four rotor speeds w_i.
  template <typename T>
  AeroWrench<T> Wrench(const T* r, const Vec3<T>& v, const std::array<double, 3>& wind,
                       const Vec3<T>& omega, const std::array<T, 4>& w) const {
    const T ax = v.x - wind[0], ay = v.y - wind[1], az = v.z - wind[2];
    // R^T (v - wind): column k of R dotted with the relative velocity.
    const Vec3<T> va{r[0] * ax + r[3] * ay + r[6] * az, r[1] * ax + r[4] * ay + r[7] * az,
                     r[2] * ax + r[5] * ay + r[8] * az};
    const T speed = Sqrt(va.x * va.x + va.y * va.y + va.z * va.z);
    AeroWrench<T> out;
    out.force = Vec3<T>{-(speed * body_drag_[0]) * va.x, -(speed * body_drag_[1]) * va.y,
                        -(speed * body_drag_[2]) * va.z};
    out.moment = Vec3<T>{T(0), T(0), T(0)};
    for (int i = 0; i < 4; ++i) {
      const Vec3<T> hub{T(hubs_[i][0]), T(hubs_[i][1]), T(hubs_[i][2])};
      const Vec3<T> vi = va + Cross(omega, hub);
      const Vec3<T> h{-(w[i] * rotor_drag_) * vi.x, -(w[i] * rotor_drag_) * vi.y,
                      -(w[i] * induced_drag_) * vi.z};
      out.force += h;
      out.moment += Cross(hub, h);
    }
    return out;
  }

 private:
  bool enabled_;
  std::array<double, 3> body_drag_;
  double rotor_drag_, induced_drag_;
  std::array<RotorPosition, 4> hubs_;
};

}  // namespace quadtune
