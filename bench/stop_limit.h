// How much exact early stopping could save on a tuning, by replay
// (`quadtune bench --stop-limit`, docs/performance.md "The limit of
// stopping"). The tuning runs as `tune` runs it; every batch that carries
// thresholds is recorded, and each of its candidates is then simulated again
// with a rule that never stops but logs the cost's lower bound, and each of
// its three terms, at every check. From the logs each stop rule below gives
// the step every candidate would end at, and two wall models turn those into
// time:
//   - lock-step (today's engine): consecutive candidates share a pack of
//     `lanes`, a pack costs its longest lane, and the threads take the
//     packs in order as they come free;
//   - ideal refill: every lane of every thread takes the batch's next
//     candidate as soon as its own ends, at no extra cost per step.
// Both count steps, not seconds, so they are exact and machine-independent;
// a step is taken to cost the same in both, which favours refill.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "quadtune/config/run_config.h"

namespace quadtune::bench {

// The steps one stop rule would take over the whole tuning.
struct StopRuleSteps {
  std::string rule;
  long candidate_steps = 0;  // the candidates' own steps
  long pack_steps = 0;       // lane-steps the lock-step packs take (CostEvaluator's pack_steps)
  long wall_lockstep = 0;    // makespan in steps, summed over batches
  long wall_refill = 0;
};

struct StopLimitFigures {
  int lanes = 0, threads = 0;
  long batches = 0;                 // of the tuning; those without thresholds run in full
  long candidates = 0;              // evaluated in batches with thresholds
  long candidates_at_or_above = 0;  // of them, ending at or above their threshold
  // The evaluator's own counts for the tuning: the replay's "bound" rule
  // must give the same (what ties the replay to the engine).
  long measured_lane_steps = 0, measured_pack_steps = 0;
  double best_J = 0.0;
  // In order: "none", "bound" (today's), "bound+final_sivcl",
  // "bound+final_sst", "bound+final_slrs" (each an oracle that knows one
  // term's final value), "clairvoyant" (a candidate ending at or above its
  // threshold stops at step 0).
  std::vector<StopRuleSteps> rules;
};

// Tunes `rc` as `tune` would (its cost kind, early stopping on) on `threads`
// (0: the config's, whose 0 is every core) and batches of `lanes`, then
// replays it. The config must tune with PSO, on one scenario with
// aggregation share 1, integrated with RK4: throws std::invalid_argument
// otherwise, and what Minimize throws.
StopLimitFigures MeasureStopLimit(const config::RunConfig& rc, int lanes, int threads);

// The wall models on one batch. Lock-step: `pack_steps[p]` is pack p's
// longest lane (the packs as CostEvaluator cuts them), the packs scheduled
// in order on `threads` (each to the thread free first). Refill:
// `steps[i]` is candidate i's end step, the candidates scheduled in order
// on threads x lanes workers. Both return the makespan.
long LockStepWall(std::span<const long> pack_steps, int threads);
long RefillWall(std::span<const long> steps, int lanes, int threads);

}  // namespace quadtune::bench
