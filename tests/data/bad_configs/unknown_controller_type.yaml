# A controller type that does not exist.
# expect: ^{FILE}:4:9: controller\.type = pid: must be one of: baseline, roac, gac, pd_so3$
controller:
  type: pid
