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
# Two settings differ from configs/nano_tune.yaml, both for the 72 ms lag
# (results/vehicles/README.md has the measurements):
# - The NDO's poles are -2 and -3 rad/s, not the thesis's -10 and -15. The
#   observer models the plant with the commanded wrench, so it reads the
#   motor lag as a disturbance and cancels it. At -10/-15, about the
#   motor's 1/tau_m = 13.9 rad/s, that loop is unstable: 8 unstable modes
#   at hover, a 16.5 rad/s altitude limit cycle bounded by rotor
#   saturation, and no gain of the box met hover.min_damping >= 0.3.
# - The attitude K_D and Gamma1_z boxes reach 100 x and 10 x lower: the
#   slow attitude loop the lagging motor can follow lies there.
# With those, nano_tune's requirement hover.min_damping >= 0.3 is back.
# The tuning is kept small: PSO, 600 evaluations, 20 particles, about 1 s
# on one thread.
#
# What it gives (seed 1): J 3 -> 0.1644 (SIVCL 0, SST 0.125, SLRS 0.039)
# with Lambda 5.052, Gamma1_z 3.87e-4, K_D 0.0672 / 1.44e-5 / 5.74e-5 /
# 4.99e-5 (z, phi, theta, psi). The loop linearised at hover has min
# damping 0.341 and no unstable modes, and a 30 s flight ends in hover.
# The cost references at the start gains are SIVCL 0.141 N s, SST 41.3 s
# and SLRS 3.00 N s. Tuned with an ideal motor instead (same references),
# the gains give J 0.113 there and 0.315 flown with the lag, with hover
# damping 0.034. nano_tune's gains, flown here with its NDO, leave the
# envelope at t = 7.1 s (results/vehicles/README.md).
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
