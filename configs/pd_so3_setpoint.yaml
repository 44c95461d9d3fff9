# The PD-on-SO(3) controller (core/pd_so3_controller.h; the worked example of
# docs/extending.md) on the set-point case of thesis section 4.2.3, as in
# roac_setpoint.yaml and gac_setpoint.yaml: the same plant, initial state,
# set points, disturbances and parameter mismatch, inside the full quadrotor
# plant with the thrust from its altitude loop.
#
# Interpretations:
# - The gains are per unit inertia (K_R = k_R J, K_Omega = k_Omega J), so
#   k_R 16 and k_Omega 7.2 give each attitude axis a natural frequency of
#   4 rad/s with damping 0.9, the baseline controller's defaults; the
#   altitude loop is the baseline's too.
# - The controller has no disturbance estimate: the sinusoidal disturbances
#   leave a small residual error, which is what the adaptive controllers
#   remove.
#   quadtune simulate configs/pd_so3_setpoint.yaml
name: pd_so3_setpoint
vehicle:
  w_min: 0.0
  w_max: 400.0
plant:
  model: full
  mass_factor: 1.25
  inertia_factor: 1.25
initial:
  position: [0.0, 0.0, 0.0]
  euler_deg: [10.0, 10.0, 10.0]
reference:
  z: 1.0
disturbance:
  kind: acceleration
  start_time: 0.0
  end_time: 7.5
  d1: {sinusoids: [{amplitude: 2.0, frequency: 2.0, phase: 1.0}]}
  d2: {sinusoids: [{amplitude: 0.25, frequency: 3.0, phase: 1.0}]}
  d3: {sinusoids: [{amplitude: 0.05, frequency: 2.0, phase: 1.0}]}
  d4: {sinusoids: [{amplitude: 0.05, frequency: 1.0, phase: 0.0}]}
simulation:
  time_step: 0.001
  horizon: 10.0
  record_every: 10
controller:
  type: pd_so3
  pd_so3:
    k_R: 16.0
    k_Omega: 7.2
    kp_z: 4.0
    kd_z: 3.6
cost:
  kind: thesis
  settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
