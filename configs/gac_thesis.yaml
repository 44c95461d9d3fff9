# GAC inside the full quadrotor plant with the thesis's time-varying
# disturbance (thesis section 4.3, docs/model.md section 8.4).
#
# Interpretations:
# - Delta = [2 sin(2t+1), 0.25 sin(3t+1), 0.05 sin(2t+1)] (the first three
#   ROAC disturbances, (3.28)) about the body x, y, z axes, read as angular
#   ACCELERATIONS (rad/s^2): the plant adds the torque J Delta. Read as torques
#   they would swamp a 7.5e-3 kg m^2 vehicle (2 N m of roll); as
#   accelerations they are at most 0.015 N m, well inside the rotors' reach.
#   GAC's adaptive law assumes a constant Delta; this one is not, so
#   Delta_bar follows it only approximately.
# - The full plant: rotor mixer, rotor-speed saturation [0, 400] rad/s and
#   the gyroscopic torque (which GAC does not model). GAC makes the thrust
#   from an altitude loop (PD on z with gravity compensation) holding 1 m.
# - The published manoeuvre R_0 = exp(225 deg hat(e3)) -> R_d = I with the
#   four cones. Its first yaw torque command (0.29 N m) exceeds what the
#   rotors can make at hover (~0.15 N m): they saturate for about 40 ms at the
#   start, which the cost's SIVCL term and saturated_time record. The
#   Lyapunov bound certifies nothing here (time-varying Delta, saturation,
#   and a start outside its domain).
# - The sensor r = body x; the cones are inertial directions about the
#   vehicle, not places.
name: gac_thesis
plant:
  model: full
disturbance:
  kind: acceleration   # rad/s^2: torque J Delta
  d2:
    sinusoids: [{amplitude: 2.0, frequency: 2.0, phase: 1.0}]
  d3:
    sinusoids: [{amplitude: 0.25, frequency: 3.0, phase: 1.0}]
  d4:
    sinusoids: [{amplitude: 0.05, frequency: 2.0, phase: 1.0}]
initial:
  position: [0.0, 0.0, 1.0]
  euler_deg: [0.0, 0.0, 225.0]   # R_0 = exp(225 deg hat(e3))
reference:
  z: 1.0   # the altitude loop holds 1 m; GAC's attitude reference is R_d below
simulation:
  time_step: 0.001
  horizon: 10.0
  record_every: 10
  envelope:
    # GAC regulates attitude and altitude only: while the vehicle is tilted
    # (up to 40 deg of pitch early in the turn) nothing holds its horizontal
    # position, and it drifts about 120 m in 10 s. That is no divergence here.
    max_horizontal: 1000.0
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
    constraints:
      - {v: [0.174, -0.934, -0.034], theta_deg: 40.0}
      - {v: [0.0, 0.7071, 0.7071], theta_deg: 40.0}
      - {v: [-0.853, 0.436, -0.286], theta_deg: 40.0}
      - {v: [-0.122, -0.140, -0.983], theta_deg: 20.0}
    desired_attitude:
      euler_deg: [0.0, 0.0, 0.0]
    # W = I: Delta_bar estimates the disturbance torque J Delta (N m).
    domain:
      psi_bar: 1.85
      beta_margin_deg: 2.0
    altitude:
      kp_z: 4.0   # 1/s^2
      kd_z: 3.6   # 1/s
