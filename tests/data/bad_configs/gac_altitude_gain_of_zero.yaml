# The GAC altitude loop needs a positive stiffness (GacGains::Validate).
# expect: ^{FILE}:7:13: controller\.gac\.altitude\.kp_z = 0: must be > 0$
controller:
  type: gac
  gac:
    altitude:
      kp_z: 0
