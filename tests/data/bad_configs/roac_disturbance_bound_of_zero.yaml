# Each |D_hat_i| bound must be positive: RoacBounds::Validate's rule, at the list item.
# expect: ^{FILE}:7:23: controller\.roac\.projection\.d_max\[2\] = 0: must be > 0$
controller:
  type: roac
  roac:
    projection:
      d_max: [3, 0.5, 0, 0.1]
