# ROAC tuned on the real Crazyflie 2.x: the 'x' frame, the measured 72 ms
# motor lag and RotorPy's rotor drag (vehicles/crazyflie_2x.yaml names every
# number's source), on the thesis's section 4.2.3 set-point case as
# configs/nano_setpoint.yaml poses it for this vehicle (the same initial
# errors, set points, 1.25 x mass and inertia in the plant, controller
# structure and normalised cost, cost.references: auto).
#
# configs/nano_setpoint.yaml flies the same numbers as a '+' frame with
# ideal motors and no drag; its tuned gains, flown here, are the question
# results/vehicles/README.md answers.
#
# The tuning is kept small (PSO, 600 evaluations, 20 particles: seconds);
# the gain box is configs/nano_tune.yaml's. nano_tune's requirement
# (hover.min_damping >= 0.3) is left out: with the 72 ms lag no candidate
# of this box meets it (all 600 infeasible, every one with unstable modes
# in the loop linearised at hover), so it would leave no feasible table.
#
# What it gives (seed 1): J 3 -> 1.178 (SIVCL 0.034, SST 0.375, SLRS 0.769)
# with Lambda 1.589, Gamma1_z 0.0333, K_D 0.1149 / 4.2e-4 / 6.0e-4 / 5.4e-4
# (z, phi, theta, psi); the run does not leave the envelope, but the loop
# linearised at hover has 8 unstable modes (min damping -0.11). nano_tune's
# gains (tuned on the ideal-motor '+' frame, J 0.3617 there) flown here
# leave the envelope at t = 7.1 s (results/vehicles/README.md).
extends: ../vehicles/crazyflie_2x.yaml
name: crazyflie_tune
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
    lambda: 1.5364                                  # 1/s, Table 4.2
    gamma1: [0.05319, 2.382e-3, 2.452e-3, 2.140e-3] # Table 4.2's 1.2805, rescaled
    k_d: [0.05023, 2.249e-3, 2.315e-3, 2.021e-3]    # Table 4.2's 1.2092, rescaled
    anti_windup: true
    projection:
      lower_factor: 0.25
      upper_factor: 5.0
    observer:
      enabled: true
      model: nominal
      poles: [-2.0, -3.0]
cost:
  kind: thesis
  weights: {sivcl: 1.0, sst: 1.0, slrs: 1.0}   # Table 4.2's first row: a = b = c = 1
  # Each term divided by its value at the initial gains (the tuning's start
  # point below) on this scenario: J(initial) = 3. A term that is 0 there
  # (SIVCL when no rotor leaves its limits) takes m g x 1 s instead
  # (docs/model.md, "Normalisation").
  references: auto
  settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
  unsettled_penalty: 1.0
tuning:
  optimizer: pso
  seed: 1
  threads: 0
  max_evaluations: 600
  requirements:
    - {metric: hover.min_damping, min: 0.3}
  pso:
    swarm_size: 20
  gains:
    - {name: Lambda, lower: 0.2, upper: 20.0, scale: log}
    - {name: Gamma1_z, lower: 2.0e-4, upper: 0.83, scale: log}
    - {name: K_D_z, lower: 8.3e-3, upper: 0.83, scale: log}
    - {name: K_D_phi, lower: 3.7e-6, upper: 3.7e-2, scale: log}
    - {name: K_D_theta, lower: 3.8e-6, upper: 3.8e-2, scale: log}
    - {name: K_D_psi, lower: 3.3e-6, upper: 3.3e-2, scale: log}
