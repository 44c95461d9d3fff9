# The PD-on-SO(3) set-point case (pd_so3_setpoint.yaml) made tunable: the
# four gains on log scales over two decades around their defaults, with the
# optimiser, budget and cost of gac_setpoint_tune.yaml.
#   quadtune tune configs/pd_so3_setpoint_tune.yaml --out results/pd_so3_tuned
extends: pd_so3_setpoint.yaml
name: pd_so3_setpoint_tune
tuning:
  optimizer: pso
  seed: 1
  threads: 0
  max_evaluations: 3000
  pso:
    swarm_size: 30
  gains:
    - {name: k_R, lower: 1.6, upper: 160.0, scale: log}
    - {name: k_Omega, lower: 0.72, upper: 72.0, scale: log}
    - {name: kp_z, lower: 0.4, upper: 40.0, scale: log}
    - {name: kd_z, lower: 0.36, upper: 36.0, scale: log}
