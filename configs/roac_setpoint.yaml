# ROAC reaching a set point under rotor limits, disturbances and parameter
# uncertainty (thesis section 4.2.3): the tuning scenario of Table 4.2. Runs
# on the full plant. Once the tuner exists, a `tuning:` section (gains,
# bounds, optimiser) is added here by its owner.
#
# Interpretations of what the thesis leaves open:
# - x0 = [z z' phi phi' theta theta' psi psi'] = [0 0 10deg 0 10deg 0 10deg 0]:
#   the Euler angles start at 10 deg each, all rates zero (body rates zero is
#   the same thing at rest), at the origin.
# - Set points: z = 1 m and zero angles, constant from t = 0 (a step).
# - Rotor limits on: the toolkit's default w in [0, 400] rad/s (the thesis
#   states none). Hover at the true mass needs 252 rad/s; the initial
#   10 deg errors saturate the rotors for the first tens of milliseconds.
# - Disturbances on: the four of (3.28), as accelerations, for 7.5 s (as in
#   section 4.2.2).
# - Parameter uncertainty from the start: the true mass and inertias are 1.25
#   times the controller's nominal Table 4.1 values (the thesis gives no
#   figure); a_hat(0) = nominal, projection bounds [0.25, 5] x nominal.
# - The controller is the composite ROAC of chapter 3: adaptive law plus the
#   NDO (poles -10, -15 rad/s per block, nominal H; Gamma2 = 0 with the
#   observer on). With the NDO on, d_hat estimates the disturbance together
#   with the mass mismatch (about -2.4 m/s^2 on d1), so
#   rms_disturbance_estimate_error measures that lumped part too.
# - Gains: Table 4.2's best solution. With them and the NDO on, the altitude
#   shows a slow oscillation (the fast mass adaptation, Gamma1 Y^2 ~ 120 1/s^2,
#   and the observer both act on the same channel; docs/roac.md): this is what
#   the tuner is for.
name: roac_setpoint
vehicle:
  w_min: 0.0      # rad/s
  w_max: 400.0    # rad/s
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
disturbance:
  kind: acceleration
  start_time: 0.0
  end_time: 7.5
  d1: {sinusoids: [{amplitude: 2.0, frequency: 2.0, phase: 1.0}]}   # m/s^2
  d2: {sinusoids: [{amplitude: 0.25, frequency: 3.0, phase: 1.0}]}  # rad/s^2
  d3: {sinusoids: [{amplitude: 0.05, frequency: 2.0, phase: 1.0}]}  # rad/s^2
  d4: {sinusoids: [{amplitude: 0.05, frequency: 1.0, phase: 0.0}]}  # rad/s^2
simulation:
  time_step: 0.001
  horizon: 10.0
  record_every: 10
controller:
  type: roac
  roac:
    lambda: 1.5364   # Table 4.2 (a = b = c = 1), times identity
    gamma1: 1.2805
    k_d: 1.2092
    anti_windup: true
    projection:
      lower_factor: 0.25
      upper_factor: 5.0
    observer:
      enabled: true
      model: nominal
      poles: [-10.0, -15.0]
cost:
  kind: thesis          # J = SIVCL + SST + SLRS (docs/model.md section 9)
  weights: {sivcl: 1.0, sst: 1.0, slrs: 1.0}   # Table 4.2's first row: a = b = c = 1
  # Raw units, no normalisation: SIVCL in N s of thrust-equivalent rotor-limit
  # violation, SST in s (four outputs), SLRS in N s / N m s of effort from trim.
  settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
  unsettled_penalty: 1.0
tuning:
  # Table 4.2: one scalar each for Lambda, Gamma1 and K_D (times identity).
  # The thesis gives no bounds; these span a decade and a half around its
  # published solutions (Lambda 1.5-8.0, Gamma1 1.3-4.8, K_D 1.2-1.8), on a
  # log scale since gains act multiplicatively.
  optimizer: pso
  seed: 1
  threads: 0              # all cores; results do not depend on it
  max_evaluations: 3000   # 30 particles x 100 generations
  pso:
    swarm_size: 30
  gains:
    - {name: Lambda, lower: 0.2, upper: 20.0, scale: log}
    - {name: Gamma1, lower: 0.05, upper: 20.0, scale: log}
    - {name: K_D, lower: 0.2, upper: 20.0, scale: log}
