# A PD gain of zero leaves that axis undamped: BaselineGains::Validate's rule, at the item.
# expect: ^{FILE}:6:24: controller\.baseline\.kd_attitude\[1\] = 0: must be > 0$
controller:
  type: baseline
  baseline:
    kd_attitude: [7.2, 0, 7.2]
