# ROAC on the thesis's section 4.2.3 set-point case (configs/roac_setpoint.yaml),
# tuned for gains that hold: against a plant spread and against gain error,
# the workflow the README leads to after a nominal tuning.
#
# Why these spreads:
# - Plant: 8 sampled variants plus the scenario itself, drawn as `quadtune
#   evaluate` draws its default held-out set: mass and inertia factors
#   uniform in [0.8, 1.2], a random disturbance phase, +-5 deg on each
#   initial angle. The factors multiply the scenario's own plant (which is
#   already 1.25 x the nominal vehicle here), not the nominal vehicle: the
#   spread is centred on the plant the tuning is for. Tuning and evaluation
#   draw from different seeds, so `evaluate` scores plants the tuning never
#   saw.
# - Aggregation: CVaR at level 0.5, the mean of the worse half of the
#   members: it weighs the bad plants without letting one outlier decide.
# - Gains: every candidate is also scored with its gains moved by +-1 %
#   (tuning.robust: the 2^3 corners of the tuned gains, with the gains
#   themselves: 9 gain sets). 1 % is more than the 6 printed digits or a
#   firmware's float32 gains lose, and what a user who trims a gain by hand
#   moves it by; the nominal optimum (J 14.28) costs 14.95 at +-1 %.
#   Each candidate is 9 gain sets x 9 plants = 81 simulations, crossed
#   under the CVaR.
# - Budget: 1500 evaluations (30 particles x 50 generations), half the
#   nominal tuning's: the spread smooths the cost, and each evaluation is
#   81 runs.
#
#   quadtune tune configs/roac_setpoint_robust.yaml --out results/robust/roac_robust
#   quadtune evaluate configs/roac_setpoint_robust.yaml --gains results/robust/roac_robust/result.json \
#       --samples 100 --gain-tolerance 0.01
# results/robust/README.md compares this optimum with the nominal one.
extends: roac_setpoint.yaml
name: roac_setpoint_robust
scenarios:
  samples: 8
  seed: 1
  include_nominal: true
  mass_factor: {uniform: [0.8, 1.2]}
  inertia_factor: {uniform: [0.8, 1.2]}
  disturbance_phase_deg: {uniform: [-180.0, 180.0]}
  initial_euler_offset_deg: {uniform: [-5.0, 5.0]}
  aggregation: cvar
  cvar_level: 0.5
tuning:
  max_evaluations: 1500   # 30 particles x 50 generations
  robust:
    gain_tolerance: 0.01
    members: corners
