# The smallest optimiser comparison tests/cli/compare_command_test.cc needs:
# configs/compare_small.yaml's three optimisers and two seeds, on a shorter
# horizon and budget (12 evaluations: three PSO generations of four, and
# more than COBYLA's n + 1 = 5 starting points; a small swarm also keeps the
# robustness check after each run small, 32 simulations a candidate). The test's assertions (a row per
# optimiser, the data profile, runs_at_bound) do not depend on the size; the
# debug preset runs it under the sanitizers, ~150x slower per evaluation.
compare:
  base: ../../configs/baseline_tune.yaml
  optimizers: [pso, random, "nlopt:LN_COBYLA"]
  seeds: [1, 2]
  max_evaluations: 12
  set: ["simulation.horizon=0.5", "tuning.pso.swarm_size=4", "tuning.threads=1"]
