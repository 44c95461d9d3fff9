# A standard deviation below zero: MeasurementNoise::Validate's rule, at the degree key.
# expect: ^{FILE}:4:21: measurement\.attitude_std_deg = -1: must be >= 0$
measurement:
  attitude_std_deg: -1
