#include "quadtune/optim/result.h"

namespace quadtune::optim {

std::string ToString(Status status) {
  switch (status) {
    case Status::kConverged: return "converged";
    case Status::kMaxEvaluations: return "max_evaluations";
    case Status::kMaxIterations: return "max_iterations";
    case Status::kStalled: return "stalled";
    case Status::kTargetReached: return "target_reached";
    case Status::kStoppedByCallback: return "stopped_by_callback";
    case Status::kInterrupted: return "interrupted";
    case Status::kFailure: return "failure";
    case Status::kInfeasible: return "infeasible";
  }
  return "unknown";
}

}  // namespace quadtune::optim
