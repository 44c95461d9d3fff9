name: thesis_tune
description: ""
vehicle:
  g: 9.81
  mass: 0.65
  Ixx: 0.0075
  Iyy: 0.0075
  Izz: 0.013
  Jr: 6e-05
  thrust_coeff: 3.13e-05
  drag_coeff: 7.5e-07
  w_min: 0
  w_max: 400
  motor_time_constant: 0
  rotors:
    - position: [0.23, 0, 0]
      spin: 1
    - position: [0, -0.23, 0]
      spin: -1
    - position: [-0.23, 0, 0]
      spin: 1
    - position: [0, 0.23, 0]
      spin: -1
  aero:
    body_drag: [0, 0, 0]
    rotor_drag: 0
    induced_drag: 0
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
      poles: [-10, -15]
    lambda: [2.2453022934948246, 2.2453022934948246, 2.2453022934948246, 2.2453022934948246]
    gamma1: [0.21970914375181744, 1.2805, 1.2805, 1.2805]
    k_d: [3.0654130261895287, 1.4524579579025787, 0.42402369630407133, 0.24311397509309715]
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
  references:
    sivcl: 0.0121655501644067
    sst: 15.779458750230086
    slrs: 33.90016516605731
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
      lower: 0.05
      upper: 20
      scale: log
    - name: K_D_z
      lower: 0.2
      upper: 20
      scale: log
    - name: K_D_phi
      lower: 0.2
      upper: 20
      scale: log
    - name: K_D_theta
      lower: 0.2
      upper: 20
      scale: log
    - name: K_D_psi
      lower: 0.2
      upper: 20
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
