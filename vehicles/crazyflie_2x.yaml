# Bitcraze Crazyflie 2.x (27 g nano-quadrotor), an 'x' frame, with its
# measured motor lag and RotorPy's rotor drag.
#
# Use it with one line at the top of a config, `extends:
# ../vehicles/crazyflie_2x.yaml` (relative to the config), and override any
# key in the config's own vehicle: section (maps merge key by key).
#
# Sources, number by number:
# [F] J. Foerster, "System Identification of the Crazyflie 2.0 Nano
#     Quadrocopter", bachelor's thesis, ETH Zurich, 2015: mass, inertia, arm,
#     thrust and yaw-moment coefficients (3.16e-10 N/rpm^2 and
#     7.94e-12 N m/rpm^2, 1 rpm = 2 pi / 60 rad/s).
# [E] J. Eschmann, D. Albani, G. Loianno, "Learning to Fly in Seconds",
#     IEEE Robotics and Automation Letters, 2024: the identified motor delay,
#     tau_m = 0.072 s, as RotorPy's crazyflie_params.py cites it.
# [R] RotorPy (S. Folk et al., University of Pennsylvania),
#     rotorpy/vehicles/crazyflie_params.py: rotor drag k_d and induced drag
#     k_z, the rotor-speed limit, the 'x' placement and its numbering.
#
# Where [F] and [R] differ, [F] is taken: it is the identification itself.
# [R] has mass 0.030 kg, Ixx = Iyy = 1.43e-5, Izz 2.89e-5 kg m^2, arm 0.043 m,
# thrust coefficient 2.3e-8 N/(rad/s)^2 and yaw moment 7.8e-10 N m/(rad/s)^2
# (k_m / k_f 0.034 m against [F]'s 0.025 m).
vehicle:
  mass: 0.027              # kg [F]
  Ixx: 1.395e-5            # kg m^2 [F]
  Iyy: 1.436e-5            # kg m^2 [F]
  Izz: 2.173e-5            # kg m^2 [F]
  # Rotor inertia: left out. Its gyroscopic torque Jr Omega_r Omega is
  # negligible for rotors this small (their inertia is orders of magnitude
  # below the body's); neither [F] nor [R] gives one.
  Jr: 0.0                  # kg m^2
  layout: x                # the Crazyflie 2.x frame is an 'x'; rotor order as [R] (docs/model.md section 3)
  arm_length: 0.046        # m, centre to motor [F]
  thrust_coeff: 2.88e-8    # N/(rad/s)^2 [F]
  drag_coeff: 7.24e-10     # N m/(rad/s)^2 [F]
  w_min: 0.0               # rad/s [R]
  w_max: 2500.0            # rad/s [R] (rotor_speed_max); hover needs 1516
  motor_time_constant: 0.072   # s [E] via [R] (tau_m)
  aero:
    body_drag: [0.0, 0.0, 0.0]   # N/(m/s)^2: [R] sets c_Dx = c_Dy = c_Dz = 0
    rotor_drag: 1.02506e-6       # kg/rad [R] (k_d = 10.2506e-07)
    induced_drag: 7.553e-7       # kg/rad [R] (k_z)
