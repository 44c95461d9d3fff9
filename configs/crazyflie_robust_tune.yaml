# ROAC on the real Crazyflie 2.x (configs/crazyflie_tune.yaml: the 'x' frame,
# the measured 72 ms motor lag, rotor drag, the section 4.2.3-style set-point
# case, hover.min_damping >= 0.3), tuned for gains that hold:
# - Plant: 6 sampled variants plus the scenario itself, mass and inertia
#   factors uniform in [0.8, 1.2] of the scenario's plant (already 1.25 x
#   the preset: the factors multiply the scenario's plant, not the nominal
#   vehicle) and +-5 deg on each initial angle, as `quadtune evaluate`'s
#   default held-out set draws them. A 27 g vehicle's mass moves by more
#   than 20 % with a battery or a deck; its inertia was identified to a few
#   per cent (vehicles/crazyflie_2x.yaml).
# - Gains: +-1 % on every tuned gain. Six gains have 64 corners, so 4
#   seeded sign vectors stand for them (tuning.robust: members: samples):
#   5 gain sets, 35 members a candidate, under CVaR(0.5). 1 % covers the
#   firmware's float32 gains and a hand trim.
# - Budget: the nominal config's 600 evaluations (20 particles x 30).
#
#   quadtune tune configs/crazyflie_robust_tune.yaml --out results/robust/crazyflie_robust
# results/robust/README.md compares it with configs/crazyflie_tune.yaml's optimum.
extends: crazyflie_tune.yaml
name: crazyflie_robust_tune
scenarios:
  samples: 6
  seed: 1
  include_nominal: true
  mass_factor: {uniform: [0.8, 1.2]}
  inertia_factor: {uniform: [0.8, 1.2]}
  initial_euler_offset_deg: {uniform: [-5.0, 5.0]}
  aggregation: cvar
  cvar_level: 0.5
tuning:
  robust:
    gain_tolerance: 0.01
    members: samples
    samples: 4
    sample: sign
    seed: 1
