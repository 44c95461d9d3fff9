# GAC tuned on the real Crazyflie 2.x (vehicles/crazyflie_2x.yaml: the 'x'
# frame, the measured 72 ms motor lag, RotorPy's rotor drag), on the
# set-point case configs/crazyflie_tune.yaml tunes ROAC on (start at rest at
# z = 0 with 10 deg on each Euler angle, z = 1 m and level, the true mass
# and inertia 1.25 x nominal, no disturbances), with GAC inside the full
# plant and its thrust from its altitude loop, no cones, as
# configs/gac_setpoint.yaml flies it on the thesis's vehicle.
#
# Gains: the papers' k_R 0.4, k_Omega 0.296, k_Delta 0.5 (c = 1) were set
# for a 7.5e-3 kg m^2 body (configs/gac_setpoint.yaml); u = -k_R e_R -
# k_Omega e_Omega acts through the inertia, so each is rescaled by this
# vehicle's Ixx over that one (1.395e-5 / 7.5e-3 = 1.86e-3), which keeps the
# attitude bandwidth sqrt(k_R / Ixx) (7.3 rad/s) and the adaptation's time
# constant; c is a rate (1/s) and kept, and so is the Lyapunov bound
# c_max(k_R, k_Omega), which is unchanged when k_R, k_Omega and J scale
# together. The altitude loop's kp_z, kd_z are accelerations per metre and
# kept. The box is configs/gac_setpoint_tune.yaml's, rescaled the same way.
#
# Tuned under GAC's own constraint, c <= c_max(k_R, k_Omega) (lyapunov_c,
# core/gac_lyapunov_bound.h, the default domain), and the requirement
# hover.min_damping >= 0.3 on the loop linearised at R_d, as
# configs/crazyflie_tune.yaml's; cost normalised at the start gains
# (cost.references: auto). J(start) = 2: SIVCL is 0 at the start, so it
# takes the fixed m g x 1 s unit. GAC's cost regulates its attitude
# error angle only (configs/gac_setpoint.yaml), so its J ranks GAC tunings
# and is not comparable with ROAC's. Small: PSO, 600 evaluations, 20
# particles (seconds on one thread).
#
# What it gives (seed 1): J 2 -> 1.168 (SIVCL 0, SST 0.186, SLRS 0.982)
# with k_R 6.37e-4, k_Omega 2.80e-4, c 3.39, k_Delta 5.33e-4; lyapunov_c
# margin 0.25, hover damping 0.309, no unstable modes. Gains tuned with an
# ideal motor diverge within 0.53 s flown with the lag
# (results/vehicles/README.md).
extends: ../vehicles/crazyflie_2x.yaml
name: crazyflie_gac_tune
plant:
  model: full
  mass_factor: 1.25
  inertia_factor: 1.25
initial:
  position: [0.0, 0.0, 0.0]
  euler_deg: [10.0, 10.0, 10.0]
reference:
  z: 1.0
simulation:
  time_step: 0.001
  horizon: 10.0
  record_every: 10
controller:
  type: gac
  gac:
    k_R: 7.44e-4       # the papers' 0.4, rescaled (above)
    k_Omega: 5.506e-4  # the papers' 0.296, rescaled
    c: 1.0
    k_Delta: 9.3e-4    # the papers' 0.5, rescaled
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
  weights: {sivcl: 1.0, sst: 1.0, slrs: 1.0}
  references: auto
  settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
tuning:
  optimizer: pso
  seed: 1
  threads: 0
  max_evaluations: 600
  pso:
    swarm_size: 20
  requirements:
    - {metric: hover.min_damping, min: 0.3}
  gains:
    - {name: k_R, lower: 7.44e-5, upper: 7.44e-2, scale: log}
    - {name: k_Omega, lower: 5.6e-5, upper: 5.6e-2, scale: log}
    - {name: c, lower: 0.01, upper: 10.0, scale: log}
    - {name: k_Delta, lower: 9.3e-5, upper: 9.3e-2, scale: log}
