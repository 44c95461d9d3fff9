#include "quadtune/jobs/tuning_progress.h"

namespace quadtune::jobs {

TuneReport RunTuningWithProgress(const config::RunConfig& rc, TuneOptions options,
                                 const TuningProgress& progress) {
  const TuningSetup setup(rc, options.setup);
  if (progress.begin) progress.begin(setup);
  options.on_progress = progress.update;
  TuneReport report = RunTuning(setup, options);
  if (progress.end) progress.end();
  return report;
}

TuneOptions ManyTuningsOptions::EachTuning() const {
  TuneOptions o;
  o.setup.lanes = lanes;
  o.setup.lanes_label = lanes_label;
  o.early_stop = early_stop;
  o.interrupt = interrupt;
  return o;
}

}  // namespace quadtune::jobs
