# ROAC tuned on the thesis's vehicle (vehicles/thesis.yaml: Table 4.1, a '+'
# frame, ideal motors, no drag) on the same set-point case as
# configs/crazyflie_tune.yaml and configs/hummingbird_tune.yaml pose it for
# theirs: start at rest at z = 0 with 10 deg on each Euler angle, set points
# z = 1 m and level, the true mass and inertia 1.25 x the controller's
# nominal ones, no disturbances, the normalised thesis cost (cost.references:
# auto, J(start) = 3) and the requirement hover.min_damping >= 0.3 (the loop
# linearised at hover, as configs/nano_tune.yaml states it). One row of
# results/vehicles/README.md's table over the three presets.
#
# configs/roac_setpoint.yaml is the thesis's own tuning case (disturbances
# on, raw units, one scalar K_D): it answers Table 4.2 and stays as it is;
# this config is that vehicle on the presets' common case, with a K_D per
# channel as the other two tune it.
#
# Gains: Table 4.2's best solution (the start point); Lambda, the z
# channel's Gamma1 and each channel's K_D tuned on a log scale over
# configs/roac_setpoint.yaml's box, the attitude Gamma1 at Table 4.2's value.
# Small: PSO, 600 evaluations, 20 particles (seconds on one thread).
#
# What it gives (seed 1): J 3 -> 0.3991 with Lambda 2.245, Gamma1_z 0.220,
# K_D 3.07 / 1.45 / 0.424 / 0.243 (z, phi, theta, psi); hover damping
# 0.413, no unstable modes (results/vehicles/README.md).
extends: ../vehicles/thesis.yaml
name: thesis_tune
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
    lambda: 1.5364   # 1/s, Table 4.2 (a = b = c = 1)
    gamma1: 1.2805   # Table 4.2
    k_d: 1.2092      # Table 4.2
    anti_windup: true
    projection:
      lower_factor: 0.25
      upper_factor: 5.0
    observer:
      enabled: true
      model: nominal
      poles: [-10.0, -15.0]   # the thesis's NDO; its motors are ideal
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
    - {name: Gamma1_z, lower: 0.05, upper: 20.0, scale: log}
    - {name: K_D_z, lower: 0.2, upper: 20.0, scale: log}
    - {name: K_D_phi, lower: 0.2, upper: 20.0, scale: log}
    - {name: K_D_theta, lower: 0.2, upper: 20.0, scale: log}
    - {name: K_D_psi, lower: 0.2, upper: 20.0, scale: log}
