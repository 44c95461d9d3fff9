# ROAC tuned on the AscTec Hummingbird (vehicles/asctec_hummingbird.yaml:
# RotorPy's 0.5 kg 'x' frame with its 5 ms motor lag and its body, rotor
# and induced drag) on the same set-point case as configs/thesis_tune.yaml
# and configs/crazyflie_tune.yaml pose it for theirs: start at rest at z = 0
# with 10 deg on each Euler angle, set points z = 1 m and level, the true
# mass and inertia 1.25 x the controller's nominal ones, no disturbances (no
# wind), the normalised thesis cost (cost.references: auto, J(start) = 3)
# and the requirement hover.min_damping >= 0.3 (the loop linearised at
# hover). One row of results/vehicles/README.md's table over the three
# presets. Hover at the true mass needs 524 rad/s of w_max = 1500.
#
# Gains: Table 4.2's best solution rescaled to keep its closed-loop time
# constants, as configs/nano_setpoint.yaml does for the Crazyflie: Lambda
# kept, Gamma1 and K_D times this vehicle's mass or inertia over the
# thesis's (0.5 / 0.65 for z; 3.65e-3 / 7.5e-3, 3.68e-3 / 7.5e-3,
# 7.03e-3 / 1.3e-2 for phi, theta, psi). The box is configs/thesis_tune.yaml's
# rescaled the same way. The NDO keeps the thesis's poles (-10, -15 rad/s):
# the 5 ms motor (1/tau_m = 200 rad/s) is far faster.
# Small: PSO, 600 evaluations, 20 particles (seconds on one thread).
#
# What it gives (seed 1): J 3 -> 0.2182 with Lambda 7.51, Gamma1_z 0.0418,
# K_D 1.79 / 0.287 / 0.199 / 0.172 (z, phi, theta, psi); hover damping
# 0.637, no unstable modes (results/vehicles/README.md).
extends: ../vehicles/asctec_hummingbird.yaml
name: hummingbird_tune
plant:
  model: full
  mass_factor: 1.25
  inertia_factor: 1.25
initial:
  position: [0.0, 0.0, 0.0]
  velocity: [0.0, 0.0, 0.0]
  euler_deg: [10.0, 10.0, 10.0]
  body_rates_deg: [0.0, 0.0, 0.0]
reference:
  z: 1.0
  phi_deg: 0.0
  theta_deg: 0.0
  psi_deg: 0.0
simulation:
  time_step: 0.001
  horizon: 10.0
  record_every: 10
controller:
  type: roac
  roac:
    lambda: 1.5364                            # 1/s, Table 4.2 (a = b = c = 1)
    gamma1: [0.9850, 0.6232, 0.6283, 0.6925]  # Table 4.2's 1.2805, rescaled
    k_d: [0.9302, 0.5885, 0.5933, 0.6539]     # Table 4.2's 1.2092, rescaled
    anti_windup: true
    projection:
      lower_factor: 0.25
      upper_factor: 5.0
    observer:
      enabled: true
      model: nominal
      poles: [-10.0, -15.0]   # the thesis's NDO (above)
cost:
  kind: thesis
  weights: {sivcl: 1.0, sst: 1.0, slrs: 1.0}   # Table 4.2's first row: a = b = c = 1
  # Each term divided by its value at the start gains on this scenario
  # (docs/model.md, "Normalisation"): J(start) = 3.
  references: auto
  settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
  unsettled_penalty: 1.0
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
    - {name: Lambda, lower: 0.2, upper: 20.0, scale: log}
    - {name: Gamma1_z, lower: 0.038, upper: 15.4, scale: log}
    - {name: K_D_z, lower: 0.154, upper: 15.4, scale: log}
    - {name: K_D_phi, lower: 0.097, upper: 9.7, scale: log}
    - {name: K_D_theta, lower: 0.098, upper: 9.8, scale: log}
    - {name: K_D_psi, lower: 0.108, upper: 10.8, scale: log}
