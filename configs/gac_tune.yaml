# GAC tuning problem: a 90 degree yaw, R_0 = I -> R_d = exp(90 deg
# hat(e3)), past one 12 degree cone, against the papers' constant
# Delta = [0.2 0.2 0.2] N m, on the attitude-only rigid body.
#
# Meant to be tuned: k_R, k_Omega, c (and optionally k_Delta), under the
# Lyapunov constraint c <= c_max(k_R, k_Omega) computed by
# ComputeGacLyapunovBound (core/gac_lyapunov_bound.h) with the domain below.
# G, alpha, the sensor, the cone, R_d and the domain are fixed.
#
# Interpretations:
# - The cone's axis lies at azimuth 45 deg, elevation 8 deg: the sensor's
#   straight yaw path (the horizon from +x to +y) would pass 8 deg from it,
#   inside the 12 deg cone, so the barrier must steer the sensor around it
#   (at the published gains it passes 6.2 deg outside the edge).
# - The start is inside the bound's domain: Psi(R_0) = A(R_0) B(R_0) with
#   A(R_0) = (g1 + g2)/2 = 1.0 and B(R_0) = 1.13, below psi_bar = 1.8 <
#   h1 = 1.9, and the domain stops 5 deg short of the cone (beta = cos 17
#   deg). At the published gains the whole trajectory stays in D and c_max =
#   0.68 < c = 1: not certified, so the tuner has work to do. The run's
#   report says whether a trajectory stays in D (lyapunov.in_domain) and only
#   then calls a positive margin a certificate; a tuned trajectory that comes
#   closer than 5 deg to the cone leaves D.
# - Delta is a body torque (W = I); torque unlimited, as in the papers.
name: gac_tune
plant:
  model: rigid_body
disturbance:
  kind: force_torque
  d2: 0.2
  d3: 0.2
  d4: 0.2
initial:
  euler_deg: [0.0, 0.0, 0.0]   # R_0 = I
simulation:
  time_step: 0.001
  horizon: 10.0
  record_every: 10
  envelope:
    max_tilt_deg: 180.0   # attitude-only body
controller:
  type: gac
  gac:
    k_R: 0.4        # tuned
    k_Omega: 0.296  # tuned
    c: 1.0          # tuned, subject to c <= c_max(k_R, k_Omega)
    k_Delta: 0.5    # optionally tuned
    G: [0.9, 1.1, 1.0]
    alpha: 15.0
    sensor: [1.0, 0.0, 0.0]
    constraints:
      # azimuth 45 deg, elevation 8 deg: [cos8 cos45, cos8 sin45, sin8]
      - {v: [0.700225, 0.700225, 0.139173], theta_deg: 12.0}
    desired_attitude:
      axis: [0.0, 0.0, 1.0]
      angle_deg: 90.0
    domain:
      psi_bar: 1.8          # < h1 = 1.9
      beta_margin_deg: 5.0  # beta = cos(17 deg)
      include_positivity_limit: true
cost:
  kind: thesis
  # GAC regulates one output, the attitude error angle (rad) of R_d^T R; its
  # settling band is 2 % of the 90 degree step with a 0.5 degree floor.
  weights: {sivcl: 1.0, sst: 1.0, slrs: 1.0}
tuning:
  optimizer: pso
  seed: 1
  threads: 0
  max_evaluations: 1200
  pso:
    swarm_size: 24
  # The constraint lyapunov_c: c - c_max(k_R, k_Omega) <= 0 with the corrected
  # bound of docs/model.md section 8.3 over the domain above. PSO handles it by Deb's
  # feasibility rules (an infeasible candidate is never simulated); the
  # alternative is to tune c_fraction in (0, 1) instead of c, which makes the
  # bound a box.
  gains:
    - {name: k_R, lower: 0.05, upper: 5.0, scale: log}
    - {name: k_Omega, lower: 0.05, upper: 5.0, scale: log}
    - {name: c, lower: 0.01, upper: 2.0, scale: log}
