# A nano-quadrotor (Crazyflie 2.0 class, 27 g) on the thesis's section 4.2.3
# set-point case (configs/roac_setpoint.yaml mirrored: the same initial
# errors, set points, plant uncertainty and controller structure), with the
# disturbances off and the cost normalised (cost.references: auto), so that
# Table 4.2's weights a = b = c = 1 trade relative improvements here as on
# the thesis's 0.65 kg vehicle.
#
# Vehicle: the Crazyflie 2.x preset (vehicles/crazyflie_2x.yaml, which names
# the source of each number: Foerster's 2015 identification for mass,
# inertia, arm and rotor coefficients), flown here as that preset differs in
# three ways, each overridden below:
# - a '+' frame (layout: plus) where the real vehicle is an 'x';
# - ideal motors (motor_time_constant: 0) where the preset has the measured
#   72 ms lag;
# - no drag (aero all zero) where the preset has RotorPy's rotor drag.
# This keeps the vehicle that this config's and configs/nano_tune.yaml's
# published numbers were computed on (nano_tune, seed 1: J 0.3617), so they
# stay reproducible; configs/crazyflie_tune.yaml tunes the real 'x' vehicle
# with its lag and drag. With the preset's numbers, hover at the nominal mass
# needs sqrt(m g / 4 b) = 1516 rad/s, at the true mass (1.25 x nominal,
# below) 1695 rad/s, within w_max = 2500 rad/s: 47 % of thrust in hand.
#
# Gains: Table 4.2's best solution, rescaled to keep its closed-loop time
# constants: Lambda (1/s) is vehicle-independent and kept; K_D and Gamma1
# act through the mass and inertias (m s' = -K_D s; docs/roac.md), so each
# channel's is the thesis's times this vehicle's mass or inertia over the
# thesis's (0.027 / 0.65 for z; 1.395e-5 / 7.5e-3, 1.436e-5 / 7.5e-3,
# 2.173e-5 / 1.3e-2 for phi, theta, psi). One scalar K_D for all four
# channels, as configs/roac_setpoint.yaml tunes it, cannot be right here:
# the z channel needs ~0.05 and the attitude channels ~0.002.
extends: ../vehicles/crazyflie_2x.yaml
name: nano_setpoint
vehicle:
  layout: plus                # the preset: x (above)
  motor_time_constant: 0.0    # the preset: 0.072 s (above)
  aero: {body_drag: [0.0, 0.0, 0.0], rotor_drag: 0.0, induced_drag: 0.0}  # the preset: rotor drag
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
      poles: [-10.0, -15.0]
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
  # What a short tuning gives (`quadtune tune configs/nano_setpoint.yaml
  # --max-evals 300`, seed 1): J 3 -> 0.400 (SIVCL 0, SST 0.294, SLRS
  # 0.105) with Lambda 2.95, Gamma1_z 0.0070, K_D 0.108 / 0.0078 / 0.0008 /
  # 0.0029 (z, phi, theta, psi); the hover linearisation's slowest mode is
  # -2.0 1/s with min damping 0.40, no unstable modes, no gain at a bound.
  # The theta K_D falls to a third of its start: nothing in J asks for
  # damping, which is what the requirements (hover.min_damping) are
  # for. The auto
  # references at the start are SIVCL 4.9e-5 N s, SST 15.8 s, SLRS 1.38 N s.
  #
  # Lambda, the z channel's Gamma1 and each channel's K_D, on a log scale
  # over the same span around the rescaled start as configs/roac_setpoint.yaml
  # gives around Table 4.2's (x 1/6 to x 16); the attitude Gamma1 stay at
  # their rescaled values.
  optimizer: pso
  seed: 1
  threads: 0
  max_evaluations: 3000
  pso:
    swarm_size: 30
  gains:
    - {name: Lambda, lower: 0.2, upper: 20.0, scale: log}
    - {name: Gamma1_z, lower: 2.0e-3, upper: 0.83, scale: log}
    - {name: K_D_z, lower: 8.3e-3, upper: 0.83, scale: log}
    - {name: K_D_phi, lower: 3.7e-4, upper: 3.7e-2, scale: log}
    - {name: K_D_theta, lower: 3.8e-4, upper: 3.8e-2, scale: log}
    - {name: K_D_psi, lower: 3.3e-4, upper: 3.3e-2, scale: log}
