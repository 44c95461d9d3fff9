# The tilt guard is a cosine: RoacOptions::Validate's rule, placed at the key.
# expect: ^{FILE}:6:22: controller\.roac\.min_tilt_cosine = 1\.5: must be in \(0, 1\]$
controller:
  type: roac
  roac:
    min_tilt_cosine: 1.5
