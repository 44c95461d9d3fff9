# AscTec Hummingbird (0.5 kg, mid-size research quadrotor), as RotorPy
# ships it.
#
# Use it with one line at the top of a config, `extends:
# ../vehicles/asctec_hummingbird.yaml` (relative to the config), and
# override any key in the config's own vehicle: section.
#
# Source of every number below: [R] RotorPy (S. Folk et al., University of
# Pennsylvania), rotorpy/vehicles/hummingbird_params.py, which names as its
# sources https://digitalrepository.unm.edu/cgi/viewcontent.cgi?article=1189&context=ece_etds
# and https://ieeexplore.ieee.org/stamp/stamp.jsp?arnumber=7991501. [R]'s
# note: its k_d and k_z are an order of magnitude below what it started
# from, which it found too large.
vehicle:
  mass: 0.500              # kg [R]
  Ixx: 3.65e-3             # kg m^2 [R]
  Iyy: 3.68e-3             # kg m^2 [R]
  Izz: 7.03e-3             # kg m^2 [R]
  Jr: 0.0                  # kg m^2: [R] models no rotor inertia
  # [R] places the rotors as an 'x' (rotor 1 front-left, docs/model.md
  # section 3); the same frame flown with an arm forward is layout: plus at
  # the same arm length.
  layout: x                # [R]
  arm_length: 0.17         # m, centre to motor [R]
  thrust_coeff: 5.57e-6    # N/(rad/s)^2 [R] (k_eta)
  drag_coeff: 1.36e-7      # N m/(rad/s)^2 [R] (k_m)
  w_min: 0.0               # rad/s [R]
  w_max: 1500.0            # rad/s [R]; hover needs 469
  motor_time_constant: 0.005   # s [R] (tau_m)
  aero:
    body_drag: [0.5e-2, 0.5e-2, 1.0e-2]   # N/(m/s)^2 [R] (c_Dx, c_Dy, c_Dz)
    rotor_drag: 1.19e-4                   # kg/rad [R] (k_d)
    induced_drag: 2.32e-4                 # kg/rad [R] (k_z)
