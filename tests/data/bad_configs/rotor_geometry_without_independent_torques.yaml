# Four rotors whose spins tie yaw to pitch: no independent thrust and torques.
# expect: ^{FILE}:5:5: vehicle\.rotors.*cannot produce independent thrust and roll, pitch and yaw torques
vehicle:
  rotors:
    - {position: [0.1, 0.1, 0], spin: 1}
    - {position: [0.1, -0.1, 0], spin: 1}
    - {position: [-0.1, -0.1, 0], spin: -1}
    - {position: [-0.1, 0.1, 0], spin: -1}
