# GAC on the set-point case (gac_setpoint.yaml) with its altitude loop tuned
# together with its attitude gains, for the fair Table 4.4
# (compare_roac_gac.yaml): ROAC tunes its altitude and attitude together, so
# GAC does too. gac_setpoint_tune.yaml's attitude box (k_R, k_Omega, c,
# k_Delta) plus the altitude loop's kp_z, kd_z and ki_z, each on a log scale
# over about three decades around the PD's 4, 3.6 (natural frequency 2 rad/s,
# damping 0.9) and ki_z = 1. Every candidate has ki_z > 0, so the loop's
# integral state is on (with the default anti-windup clamp of 5 m/s^2, room
# for twice the 1.25 x plant's (f - 1) g = 2.45 m/s^2), and regulate_z makes z
# a second regulated output beside attitude_error, so that the cost's
# settling term sees the altitude it tunes (without it the altitude gains
# would only move the effort terms). The config's own gains (the published
# row of the comparison) keep ki_z = 0: the PD loop that never reaches 1 m.
#   quadtune tune configs/gac_setpoint_altitude_tune.yaml --out results/gac_altitude_tuned
extends: gac_setpoint_tune.yaml
name: gac_setpoint_altitude_tune
controller:
  gac:
    altitude:
      regulate_z: true
tuning:
  gains:
    - {name: k_R, lower: 0.04, upper: 40.0, scale: log}
    - {name: k_Omega, lower: 0.03, upper: 30.0, scale: log}
    - {name: c, lower: 0.01, upper: 10.0, scale: log}
    - {name: k_Delta, lower: 0.05, upper: 50.0, scale: log}
    - {name: kp_z, lower: 0.4, upper: 40.0, scale: log}
    - {name: kd_z, lower: 0.36, upper: 36.0, scale: log}
    - {name: ki_z, lower: 0.01, upper: 20.0, scale: log}
