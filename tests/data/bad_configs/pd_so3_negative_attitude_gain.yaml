# The PD-on-SO(3) attitude gains are > 0 (PdSo3Gains::Validate), reported at the key.
# expect: ^{FILE}:6:10: controller\.pd_so3\.k_R = -16: must be > 0$
controller:
  type: pd_so3
  pd_so3:
    k_R: -16
