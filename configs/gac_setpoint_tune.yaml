# GAC on the set-point case of section 4.2.3 (gac_setpoint.yaml), made
# tunable: the attitude gains k_R, k_Omega, c and k_Delta, on log scales over
# two decades around the papers' values (0.4, 0.296, 1.0, 0.5), with the same
# optimiser, budget and cost settings as roac_setpoint.yaml's tuning. The
# altitude loop (kp_z, kd_z) is a fixed PD here and is not tuned, and GAC's
# cost regulates its attitude error angle only; gac_setpoint_altitude_tune.yaml
# (Table 4.4's GAC, compare_roac_gac.yaml) extends this config and tunes the
# altitude loop too, with an integral term and z regulated.
#   quadtune tune configs/gac_setpoint_tune.yaml --out results/gac_tuned
extends: gac_setpoint.yaml
name: gac_setpoint_tune
tuning:
  optimizer: pso
  seed: 1
  threads: 0
  max_evaluations: 3000
  pso:
    swarm_size: 30
  gains:
    - {name: k_R, lower: 0.04, upper: 40.0, scale: log}
    - {name: k_Omega, lower: 0.03, upper: 30.0, scale: log}
    - {name: c, lower: 0.01, upper: 10.0, scale: log}
    - {name: k_Delta, lower: 0.05, upper: 50.0, scale: log}
