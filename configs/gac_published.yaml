# GAC, the published case: thesis section 4.3 / Kulumani & Lee's text
# (docs/model.md section 8.4).
#
# Interpretations (each one a choice the sources leave open):
# - Plant: the attitude-only rigid body of the papers, J Omega' + Omega x J
#   Omega = u + Delta, with unlimited torque. The rotors could not make it:
#   at hover thrust the largest yaw torque is about 0.15 N m, and the constant
#   Delta needs 0.2 N m about yaw (see configs/gac_thesis.yaml for the full plant).
# - Inertia: the thesis's quadrotor (Table 4.1, vehicle defaults), not the
#   hexrotor of the authors' public code.
# - Delta = [0.2 0.2 0.2] N m, constant, as the papers' text (their code
#   differs). With W = I it is a body torque: disturbance kind force_torque,
#   channels d2..d4 about the body axes.
# - Cone axes are the printed ones; each is normalised as read (the first has
#   norm 0.951, and the reader warns about it).
# - R_0 = exp(225 deg hat(e3)) is a pure yaw of 225 deg: ZYX Euler [0, 0, 225].
# - Psi(R_0) = 2.25 > h1 = 1.9, so the start lies outside every admissible
#   domain D of the Lyapunov bound: the reported margin is labelled as not a
#   certificate (lyapunov.in_domain = false).
name: gac_published
plant:
  model: rigid_body
disturbance:
  kind: force_torque   # N m: Delta with W = I
  d2: 0.2
  d3: 0.2
  d4: 0.2
initial:
  euler_deg: [0.0, 0.0, 225.0]   # R_0 = exp(225 deg hat(e3))
  body_rates_deg: [0.0, 0.0, 0.0]  # Omega_0 = 0
simulation:
  time_step: 0.001   # s, RK4
  horizon: 10.0      # s, as the papers
  record_every: 10   # 10 ms rows
  envelope:
    max_tilt_deg: 180.0  # an attitude-only body may point anywhere; tilt is no failure here
controller:
  type: gac
  gac:
    k_R: 0.4
    k_Omega: 0.296
    c: 1.0
    k_Delta: 0.5
    G: [0.9, 1.1, 1.0]
    alpha: 15.0
    sensor: [1.0, 0.0, 0.0]   # r, body x axis
    constraints:              # thesis Table 4.3, as printed
      - {v: [0.174, -0.934, -0.034], theta_deg: 40.0}
      - {v: [0.0, 0.7071, 0.7071], theta_deg: 40.0}
      - {v: [-0.853, 0.436, -0.286], theta_deg: 40.0}
      - {v: [-0.122, -0.140, -0.983], theta_deg: 20.0}
    desired_attitude:
      euler_deg: [0.0, 0.0, 0.0]  # R_d = I
    # W = I (default): Delta_bar estimates the torque Delta itself.
    domain:
      # For the report only (the control law does not use it). psi_bar < h1
      # = 1.9; beta_i = cos(theta_i + 2 deg). The trajectory starts at Psi =
      # 2.25, outside D, so no choice here makes a certificate.
      psi_bar: 1.85
      beta_margin_deg: 2.0
      include_positivity_limit: true
