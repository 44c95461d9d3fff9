# The altitude loop's integral gain may be 0 (no integral state) but not negative (GacGains::Validate).
# expect: ^{FILE}:7:13: controller\.gac\.altitude\.ki_z = -0\.5: must be >= 0$
controller:
  type: gac
  gac:
    altitude:
      ki_z: -0.5
