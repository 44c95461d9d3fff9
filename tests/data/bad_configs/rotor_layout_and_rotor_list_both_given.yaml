# A layout and an explicit rotor list: two placements of the rotors.
# expect: ^{FILE}:4:11: vehicle\.layout = x: places the rotors, and so does vehicle\.rotors
vehicle:
  layout: x
  rotors:
    - {position: [0.1, 0.1, 0], spin: 1}
    - {position: [0.1, -0.1, 0], spin: -1}
    - {position: [-0.1, -0.1, 0], spin: 1}
    - {position: [-0.1, 0.1, 0], spin: -1}
