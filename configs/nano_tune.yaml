# The nano-quadrotor of configs/nano_setpoint.yaml tuned under a requirement a
# control engineer would state before trusting any gains: no mode of the
# closed loop linearised at hover below damping 0.3. The cost is the same
# normalised J (cost.references: auto, J(initial) = 3); the requirement is an
# inequality constraint the optimiser must meet (PSO: Deb's rules, so a
# feasible candidate always beats an infeasible one).
#
# result.json lists the requirement under `constraints` with its value at
# the tuned gains, the limit and the margin (value - limit; > 0 when met);
# results/requirements/ compares the tuning with and without it.
extends: nano_setpoint.yaml
name: nano_tune
tuning:
  requirements:
    - {metric: hover.min_damping, min: 0.3}
