# GAC on the set-point case of thesis section 4.2.3, for the ROAC-vs-GAC
# comparison of Table 4.4 (configs/compare_roac_gac.yaml): the same plant,
# initial state, set points, disturbances and parameter mismatch as
# roac_setpoint.yaml, with GAC inside the full quadrotor plant, the thrust
# from its altitude loop, and no cones (docs/model.md section 9, Table 4.4:
# for this comparison GAC runs inside the full plant with an altitude loop
# and no cones).
#
# Interpretations:
# - The disturbances d2..d4 are angular accelerations (J d torque), d1 a
#   vertical acceleration, as in roac_setpoint.yaml; W = I, so Delta_bar
#   estimates the torque J [d2 d3 d4].
# - The published GAC gains (k_R 0.4, k_Omega 0.296, k_Delta 0.5) were set
#   for the papers' rigid body; on this 7.5e-3 kg m^2 quadrotor they give an
#   attitude bandwidth of about sqrt(k_R / Ixx) = 7.3 rad/s.
# - The attitude error angle of R_d^T R is GAC's regulated output (one
#   output, settling band 2 % of the 17 degree initial error with a 0.5
#   degree floor); the altitude loop's z is not among GAC's outputs, so the
#   comparison reports attitude settling for both controllers.
name: gac_setpoint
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
  type: gac
  gac:
    k_R: 0.4
    k_Omega: 0.296
    c: 1.0
    k_Delta: 0.5
    G: [0.9, 1.1, 1.0]
    alpha: 15.0
    sensor: [1.0, 0.0, 0.0]
    constraints: []
    desired_attitude:
      euler_deg: [0.0, 0.0, 0.0]
    altitude:
      kp_z: 4.0
      kd_z: 3.6
cost:
  kind: thesis
  settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
