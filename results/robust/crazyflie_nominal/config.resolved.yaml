name: crazyflie_tune
description: ""
vehicle:
  g: 9.81
  mass: 0.027
  Ixx: 1.395e-05
  Iyy: 1.436e-05
  Izz: 2.173e-05
  Jr: 0
  thrust_coeff: 2.88e-08
  drag_coeff: 7.24e-10
  w_min: 0
  w_max: 2500
  motor_time_constant: 0.072
  rotors:
    - position: [0.03252691193458119, 0.03252691193458119, 0]
      spin: 1
    - position: [0.03252691193458119, -0.03252691193458119, 0]
      spin: -1
    - position: [-0.03252691193458119, -0.03252691193458119, 0]
      spin: 1
    - position: [-0.03252691193458119, 0.03252691193458119, 0]
      spin: -1
  aero:
    body_drag: [0, 0, 0]
    rotor_drag: 1.02506e-06
    induced_drag: 7.553e-07
plant:
  model: full
  mass_factor: 1.25
  inertia_factor: [1.25, 1.25, 1.25]
  changes:
    []
disturbance:
  kind: acceleration
  start_time: 0
  end_time: 1e+300
  d1: 0
  d2: 0
  d3: 0
  d4: 0
  wind: [0, 0, 0]
initial:
  position: [0, 0, 0]
  velocity: [0, 0, 0]
  euler_deg: [10, 10, 10]
  body_rates_deg: [0, 0, 0]
reference:
  z: 1
  phi_deg: 0
  theta_deg: 0
  psi_deg: 0
simulation:
  time_step: 0.001
  horizon: 10
  record_every: 10
  integrator: rk4
  cvode:
    method: bdf
    relative_tolerance: 1e-08
    absolute_tolerance: 1e-10
    max_step: 0
  control:
    mode: continuous
    rate_hz: 500
  envelope:
    max_tilt_deg: 85
    max_body_rate: 40
    min_altitude: -50
    max_altitude: 50
    max_horizontal: 100
measurement:
  position_std: 0
  velocity_std: 0
  attitude_std_deg: 0
  body_rate_std_deg: 0
  delay_steps: 0
  seed: 1
controller:
  type: roac
  roac:
    observer:
      enabled: true
      model: nominal
      frequencies: [2, 3, 2, 1]
      poles: [-2, -3]
    lambda: [1.5364, 1.5364, 1.5364, 1.5364]
    gamma1: [0.05319, 0.002382, 0.002452, 0.00214]
    k_d: [0.05023, 0.002249, 0.002315, 0.002021]
    adapt_parameters: true
    adapt_disturbance: false
    adaptation:
      normalised: false
    anti_windup: true
    min_tilt_cosine: 0.2
    projection:
      lower_factor: [0.25, 0.25, 0.25, 0.25]
      upper_factor: [5, 5, 5, 5]
      d_max: [3, 0.5, 0.5, 0.1]
    metrics_window: [5, 10]
cost:
  kind: thesis
  weights:
    sivcl: 1
    sst: 1
    slrs: 1
  channel_weights:
    sivcl: []
    sst: []
    slrs: []
  references: auto
  unsettled_penalty: 1
  settling:
    relative: 0.02
    floor_position: 0.01
    floor_angle_deg: 0.5
scenarios:
  samples: 0
  seed: 1
  include_nominal: true
  mass_factor: 1
  inertia_factor: 1
  disturbance_amplitude: 1
  disturbance_phase_deg: 0
  initial_euler_offset_deg: 0
  noise:
    position_std: 0
    velocity_std: 0
    attitude_std_deg: 0
    body_rate_std_deg: 0
    delay_steps: 0
  aggregation: mean
  cvar_level: 0.8
  weights: []
tuning:
  optimizer: pso
  seed: 1
  threads: 0
  max_evaluations: 600
  max_iterations: 0
  cost_kind: auto
  gains:
    - name: Lambda
      lower: 0.2
      upper: 20
      scale: log
    - name: Gamma1_z
      lower: 0.0002
      upper: 0.83
      scale: log
    - name: K_D_z
      lower: 0.0083
      upper: 0.83
      scale: log
    - name: K_D_phi
      lower: 3.7e-06
      upper: 0.037
      scale: log
    - name: K_D_theta
      lower: 3.8e-06
      upper: 0.038
      scale: log
    - name: K_D_psi
      lower: 3.3e-06
      upper: 0.033
      scale: log
  requirements:
    - metric: hover.min_damping
      min: 0.3
  pso:
    swarm_size: 20
    velocity_rule: constriction
    inertia_start: 0.9
    inertia_end: 0.4
    cognitive: 2.05
    social: 2.05
    topology: global
    ring_neighbours: 1
    max_velocity_fraction: 0.5
    boundary: reflect
    initialization: latin_hypercube
    stall_iterations: 100
    stall_relative_tolerance: 1e-12
limits:
  max_swarm_size: 10000
  max_steps_per_simulation: 10000000
  max_recorded_rows: 1000000
  max_threads: 1024
