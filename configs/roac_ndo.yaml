# ROAC with the nonlinear disturbance observer holding hover under the
# thesis's four disturbances (section 4.2.2, Figures 4.3 to 4.5). Runs on the
# full plant. configs/roac_ndo_off.yaml is the same run without the observer.
#
# Interpretations of what the thesis leaves open:
# - The disturbances (3.28) are accelerations (m/s^2 on z, rad/s^2 on the
#   three body axes), applied on [0, 7.5) s; the run goes on to 10 s to show
#   the release.
# - Hover at 1 m, level, at rest, references constant; the true vehicle is
#   the nominal one (no parameter uncertainty in this section).
# - The observer's exosystem frequencies are those of (3.28): 2, 3, 2, 1 rad/s;
#   chi_hat(0) = 0 (the thesis's chi_0 is the true exosystem's start).
# - The thesis gives no observer gains. Two gains per block place each
#   block's error poles at -10 and -15 rad/s (1 % in about 0.6 s): slower
#   poles leave the parameter adaptation time to take up the disturbance
#   first, which the observer then fights (docs/roac.md).
# - The observer and the compensation U_c = U - H d_hat use the nominal H
#   (observer.model: nominal).
# - With the observer on, Gamma2 = 0: the NDO's compensation replaces the
#   adaptive D_hat (docs/model.md section 7.4).
# - The tracking metrics are taken while the disturbance acts, [0, 7.5] s.
# - Gains: Table 4.2's best solution; rotor limits the toolkit's defaults.
name: roac_ndo
vehicle:
  w_min: 0.0      # rad/s
  w_max: 400.0    # rad/s (hover needs 225.7)
plant:
  model: full
initial:
  position: [0.0, 0.0, 1.0]
  euler_deg: [0.0, 0.0, 0.0]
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
    lambda: 1.5364
    gamma1: 1.2805
    k_d: 1.2092
    observer:
      enabled: true
      model: nominal
      frequencies: [2.0, 3.0, 2.0, 1.0]
      poles: [-10.0, -15.0]
    metrics_window: [0.0, 7.5]
