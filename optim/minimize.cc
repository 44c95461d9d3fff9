#include "quadtune/optim/minimize.h"

#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune::optim {
namespace {
constexpr char kNloptPrefix[] = "nlopt:";

bool IsNlopt(const std::string& name) { return name.rfind(kNloptPrefix, 0) == 0; }

std::string JoinNames() {
  std::ostringstream os;
  os << "pso, cmaes, random, ipopt, nlopt:<ALG> with ALG one of";
  for (const std::string& a : NloptAlgorithmNames()) os << " " << a;
  return os.str();
}
}  // namespace

std::vector<std::string> OptimizerNames() {
  std::vector<std::string> names = {"pso", "cmaes", "random", "ipopt"};
  for (const std::string& a : NloptAlgorithmNames()) names.push_back(kNloptPrefix + a);
  return names;
}

void OptimizerOptions::Validate() const { Validate(1); }

void OptimizerOptions::Validate(int dimension) const {
  RunOptions::Validate();
  if (dimension < 1) {
    CheckFail("OptimizerOptions", "dimension", CheckValueText(dimension),
              "must be >= 1 (the problem's dimension)");
  }
  if (optimizer == "pso") {
    pso.Validate();
    if (max_evaluations < pso.swarm_size) {
      CheckFail("PsoOptions", "swarm_size", CheckValueText(pso.swarm_size),
                "larger than max_evaluations = " + std::to_string(max_evaluations) +
                    " (the first generation alone would exceed the budget); lower swarm_size or "
                    "raise max_evaluations");
    }
  } else if (optimizer == "cmaes") {
    cmaes.Validate();
    const int lambda = cmaes.PopulationFor(dimension);
    if (max_evaluations < lambda) {
      CheckFail("CmaesOptions", "population", CheckValueText(lambda),
                "larger than max_evaluations = " + std::to_string(max_evaluations) +
                    " (the first generation alone would exceed the budget; " +
                    (cmaes.population == 0 ? "the default for " + std::to_string(dimension) +
                                                 " parameters is 4 + floor(3 ln n)); "
                                           : std::string("); ")) +
                    "lower population or raise max_evaluations");
    }
  } else if (optimizer == "random") {
    random.Validate();
  } else if (optimizer == "ipopt") {
    ipopt.Validate(max_evaluations, dimension);
  } else if (IsNlopt(optimizer)) {
    NloptOptions copy = nlopt;
    copy.algorithm = optimizer.substr(sizeof(kNloptPrefix) - 1);
    copy.Validate(max_evaluations);
  } else {
    CheckFail("OptimizerOptions", "optimizer", "'" + optimizer + "'",
              "must be one of " + JoinNames());
  }
}

void OptimizerOptions::Validate(const Problem& problem) const {
  Validate(problem.Dimension());
  RunOptions::Validate(problem);
  if (IsNlopt(optimizer)) {
    NloptOptions copy = nlopt;
    copy.algorithm = optimizer.substr(sizeof(kNloptPrefix) - 1);
    copy.Validate(max_evaluations, problem);
  }
}

Result Minimize(const Problem& problem, const OptimizerOptions& options) {
  options.Validate(problem.Dimension());
  const RunOptions& run = options;
  if (options.optimizer == "pso") return MinimizePso(problem, run, options.pso, options.optimizer);
  if (options.optimizer == "cmaes") {
    return MinimizeCmaes(problem, run, options.cmaes, options.optimizer);
  }
  if (options.optimizer == "random") {
    return MinimizeRandomSearch(problem, run, options.random, options.optimizer);
  }
  if (options.optimizer == "ipopt") {
    return MinimizeIpopt(problem, run, options.ipopt, options.optimizer);
  }
  NloptOptions nlopt = options.nlopt;
  nlopt.algorithm = options.optimizer.substr(sizeof(kNloptPrefix) - 1);
  return MinimizeNlopt(problem, run, nlopt, options.optimizer);
}

}  // namespace quadtune::optim
