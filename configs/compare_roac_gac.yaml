# Thesis Table 4.4, fairly: ROAC against GAC on the set-point case of
# section 4.2.3 (same initial and final conditions, each controller's
# vehicle and disturbance as in its config). `tune:` first tunes each
# controller with the same optimiser, budget, swarm, seeds and cost kind
# (each on its own config's gains and box), then tabulates settling,
# overshoot, J, SIVCL, SST, SLRS and run time per simulation as median
# [min, max] over the seeds; a second block gives both controllers at their
# published gains (the configs' own). overlay.csv holds z and the attitude
# error angle of both at the best seed's tuned gains (Fig. 4.18's kind).
# GAC tunes its altitude loop (kp_z, kd_z and an integral gain ki_z, z
# regulated) with its attitude gains, as ROAC tunes both
# (gac_setpoint_altitude_tune.yaml).
#   quadtune compare configs/compare_roac_gac.yaml --out results/table_4_4 --force
#   quadtune plot results/table_4_4
compare:
  repetitions: 5
  settling: {relative: 0.02, floor_position: 0.01, floor_angle_deg: 0.5}
  tune:
    optimizer: pso
    seeds: [1, 2, 3, 4, 5]
    max_evaluations: 600   # 20 particles x 30 generations per seed
    swarm_size: 20
    cost_kind: thesis
  controllers:
    - {name: ROAC, config: roac_setpoint.yaml}
    - {name: GAC, config: gac_setpoint_altitude_tune.yaml}
