#include "quadtune/core/vehicle.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {
double VehicleParams::HoverRotorSpeed() const { return std::sqrt(mass * g / (4.0 * thrust_coeff)); }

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
}

}  // namespace quadtune
