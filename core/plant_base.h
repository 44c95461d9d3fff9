// What the plants have in common apart from their equations, written once:
//
//   PlantBase       the true vehicle (nominal parameters before the
//                   schedule's multipliers), its parameter schedule and the
//                   disturbance, with the accessors the closed loop and the
//                   simulator read (params(), schedule(), disturbance(),
//                   MassPropertiesAt). Every plant derives from it.
//   RotorPlantBase  PlantBase plus the rotor drive (core/rotor_drive.h) and
//                   what follows from it alone: allocation and saturation
//                   (Actuate), the running cost's actuator constants, trim
//                   thrust and the initial rotor speed. The plants with
//                   rotors (QuadrotorPlant, DesignModelPlant) derive from it.
//
// They are bases for code sharing only: nothing is virtual, nothing holds a
// plant through them, and their constructors are protected. The equations
// (Derivative, Measure, SetInitialState) stay in each plant, next to the
// model they write down.
#pragma once

#include "quadtune/core/disturbance.h"
#include "quadtune/core/parameter_schedule.h"
#include "quadtune/core/rotor_drive.h"
#include "quadtune/core/rotors.h"
#include "quadtune/core/running_cost.h"
#include "quadtune/core/vehicle.h"

namespace quadtune {

class PlantBase {
 public:
  const VehicleParams& params() const { return params_; }
  const ParameterSchedule& schedule() const { return schedule_; }
  const Disturbance& disturbance() const { return disturbance_; }

  // True mass and inertia at time t (the schedule applied to params()).
  MassProperties MassPropertiesAt(double t) const { return schedule_.At(params_, t); }

 protected:
  // `true_params` are the plant's nominal physical parameters (before the
  // schedule's multipliers). Throws std::invalid_argument if they or the
  // schedule are invalid (the parameters are checked first).
  PlantBase(const VehicleParams& true_params, const ParameterSchedule& schedule,
            const Disturbance& disturbance);

 private:
  VehicleParams params_;
  ParameterSchedule schedule_;
  Disturbance disturbance_;
};

class RotorPlantBase : public PlantBase {
 public:
  const RotorModel& rotors() const { return drive_.rotors(); }
  bool has_motor_lag() const { return drive_.has_motor_lag(); }

  // Allocation of the commanded thrust and torques to rotor speeds, and
  // saturation.
  template <typename T>
  Actuation<T> Actuate(const Wrench<T>& command) const {
    return drive_.Actuate(command);
  }
  ActuatorCostConstants ActuatorCost() const { return drive_.ActuatorCost(); }
  // Effort is measured from trim: u1_trim = m g with the true mass in force.
  double TrimThrust(const MassProperties& mass) const { return mass.mass * params().g; }
  // Hover speed for the true initial mass: the motors' start, and the
  // "previous step" rotor speeds an ideal motor reports at t = 0.
  double InitialRotorSpeed() const { return drive_.HoverSpeed(MassPropertiesAt(0.0).mass); }

 protected:
  // As PlantBase's; the rotor model checks the parameters again.
  RotorPlantBase(const VehicleParams& true_params, const ParameterSchedule& schedule,
                 const Disturbance& disturbance)
      : PlantBase(true_params, schedule, disturbance), drive_(true_params) {}

  const RotorDrive& drive() const { return drive_; }

 private:
  RotorDrive drive_;
};

}  // namespace quadtune
