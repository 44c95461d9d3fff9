# The thesis's vehicle (Table 4.1), the toolkit's default: a config that
# names no vehicle flies this one. A '+' frame with ideal motors and no drag,
# as the thesis models it.
#
# Use a preset with one line at the top of a config, `extends:
# ../vehicles/thesis.yaml` (the path is relative to the config), and override
# any key below in the config's own vehicle: section (maps merge key by key;
# docs/model.md section 1).
vehicle:
  g: 9.81               # m/s^2; Table 4.1 prints "9.8°", a typo for 9.81 (docs/model.md section 12)
  mass: 0.650           # kg, Table 4.1
  Ixx: 7.5e-3           # kg m^2, Table 4.1
  Iyy: 7.5e-3           # kg m^2, Table 4.1
  Izz: 1.3e-2           # kg m^2, Table 4.1
  Jr: 6.0e-5            # rotor inertia, kg m^2, Table 4.1
  layout: plus          # rotors 1 and 3 on body x, 2 and 4 on y: the mixer (2.21)
  arm_length: 0.23      # m, Table 4.1
  thrust_coeff: 3.13e-5 # N s^2, Table 4.1
  drag_coeff: 7.5e-7    # N m s^2, Table 4.1
  # Not in the thesis: quadtune's defaults (core/vehicle.h). w_max leaves
  # headroom to hover at twice the mass (319 rad/s), as section 4.2.1 needs.
  w_min: 0.0            # rad/s
  w_max: 400.0          # rad/s
  motor_time_constant: 0.0   # s: the thesis's motors are ideal
  aero:                 # the thesis's plant has no drag
    body_drag: [0.0, 0.0, 0.0]
    rotor_drag: 0.0
    induced_drag: 0.0
