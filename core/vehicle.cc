#include "core/vehicle.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace quadtune {
namespace {

void RequirePositive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream os;
    os << "Invalid VehicleParams::" << name << " = " << value << ": must be finite and > 0";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

double VehicleParams::HoverRotorSpeed() const { return std::sqrt(mass * g / (4.0 * thrust_coeff)); }

void VehicleParams::Validate() const {
  RequirePositive("g", g);
  RequirePositive("mass", mass);
  RequirePositive("Ixx", Ixx);
  RequirePositive("Iyy", Iyy);
  RequirePositive("Izz", Izz);
  RequirePositive("arm_length", arm_length);
  RequirePositive("thrust_coeff", thrust_coeff);
  RequirePositive("drag_coeff", drag_coeff);
  RequirePositive("w_max", w_max);
  if (!(Jr >= 0.0) || !std::isfinite(Jr)) {
    throw std::invalid_argument("Invalid VehicleParams::Jr = " + std::to_string(Jr) +
                                ": must be finite and >= 0");
  }
  if (!(w_min >= 0.0) || !(w_min < w_max)) {
    std::ostringstream os;
    os << "Invalid VehicleParams::w_min = " << w_min
       << ": must satisfy 0 <= w_min < w_max = " << w_max;
    throw std::invalid_argument(os.str());
  }
  if (!(motor_time_constant >= 0.0) || !std::isfinite(motor_time_constant)) {
    throw std::invalid_argument("Invalid VehicleParams::motor_time_constant = " +
                                std::to_string(motor_time_constant) + ": must be >= 0");
  }
  for (int i = 0; i < 4; ++i) {
    if (spin[i] != 1.0 && spin[i] != -1.0) {
      throw std::invalid_argument("Invalid VehicleParams::spin[" + std::to_string(i) +
                                  "]: must be +1 or -1");
    }
  }
  if (spin[0] + spin[1] + spin[2] + spin[3] != 0.0) {
    throw std::invalid_argument("Invalid VehicleParams::spin: two rotors must spin each way");
  }
}

}  // namespace quadtune
