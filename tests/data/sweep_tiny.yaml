# The smallest sweep the sweep tests need (tests/cli/sweep_command_test.cc,
# tests/cli/mpi_test.sh): configs/sweep_small.yaml's 2 weight sets x 2 seeds
# (four points, so that a resume can find two missing) on a shorter horizon
# and budget: four generations of four particles, 1 s simulated. The swarm's
# size sets the cost of the robustness check after each point (32
# simulations a particle, cli/commands/robustness.h), which dwarfs the
# tuning's own 16. Seeds 2 and 3: with seed 1 (or at 0.5 s, or fewer
# evaluations) the best gains never leave SIVCL's band, and the doubled-SIVCL
# check needs SIVCL > 0. What the tests assert does not depend on the size;
# the debug preset runs them under the sanitizers, where an evaluation costs
# ~150x its Release time.
sweep:
  base: ../../configs/baseline_tune.yaml
  set: ["simulation.horizon=1", "tuning.max_evaluations=16", "tuning.pso.swarm_size=4", "tuning.threads=1"]
  axes:
    - key: cost.weights
      label: weights
      values:
        - {sivcl: 1, sst: 1, slrs: 1}
        - {sivcl: 2, sst: 1, slrs: 1}
    - key: tuning.seed
      label: seed
      values: [2, 3]
