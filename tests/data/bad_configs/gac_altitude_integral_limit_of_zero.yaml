# The anti-windup clamp of the altitude integral must leave it some room (GacAltitudeLoop::Validate).
# expect: ^{FILE}:8:23: controller\.gac\.altitude\.integral_limit = 0: must be > 0$
controller:
  type: gac
  gac:
    altitude:
      ki_z: 1.0
      integral_limit: 0
