// Parameter transforms between a parameter's own ("natural") units and the
// optimiser's search coordinates, one scale per parameter:
//
//   linear:  s = x                x = s
//   log10:   s = log10(x)         x = 10^s        (needs 0 < lower)
//
// Gains that span decades (0.01 to 100) are searched on log10 so a swarm or
// a finite-difference step treats each decade alike. Bounds are always given
// in natural units; the search box is their image.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "quadtune/optim/problem.h"

namespace quadtune::optim {

enum class Scale { kLinear, kLog10 };
std::string ToString(Scale scale);

// The rule a scale sets on a parameter's natural lower bound: log10 needs
// lower > 0 (the search box is the bounds' log10). Returns "" when `lower`
// meets it, else why not ("a log10 parameter needs lower > 0"). This is the
// rule's one statement: ParameterTransform refuses bounds that break it, and
// the config reader asks it so that a gain's bounds are refused at their key
// before any run.
std::string ScaleBoundRule(Scale scale, double lower);

class ParameterTransform {
 public:
  // Bounds in natural units. Throws std::invalid_argument naming the index
  // when sizes differ, a bound is not finite, lower > upper, a lower bound
  // breaks its scale's rule (ScaleBoundRule), or the search interval is none
  // (SearchIntervalRule).
  ParameterTransform(Eigen::VectorXd natural_lower, Eigen::VectorXd natural_upper,
                     std::vector<Scale> scales);

  int Dimension() const { return static_cast<int>(scales_.size()); }
  const std::vector<Scale>& scales() const { return scales_; }
  const Eigen::VectorXd& NaturalLower() const { return natural_lower_; }
  const Eigen::VectorXd& NaturalUpper() const { return natural_upper_; }
  const Eigen::VectorXd& SearchLower() const { return search_lower_; }
  const Eigen::VectorXd& SearchUpper() const { return search_upper_; }

  // Natural -> search. Values outside the natural box map outside the search
  // box (a non-positive value of a log10 parameter gives NaN).
  Eigen::VectorXd ToSearch(const Eigen::VectorXd& natural) const;
  // Search -> natural, clamped to the natural box: 10^log10(upper) may round
  // one ulp past upper, and the inner problem must never see that.
  Eigen::VectorXd ToNatural(const Eigen::VectorXd& search) const;

 private:
  Eigen::VectorXd natural_lower_;
  Eigen::VectorXd natural_upper_;
  std::vector<Scale> scales_;
  Eigen::VectorXd search_lower_;
  Eigen::VectorXd search_upper_;
};

// Presents a problem posed in natural units to optimisers in search
// coordinates. The transform's natural bounds replace the inner problem's
// bounds. Holds a reference: `inner` must outlive it.
class TransformedProblem : public Problem {
 public:
  // Throws std::invalid_argument when the dimensions differ.
  TransformedProblem(const Problem& inner, ParameterTransform transform);
  // Convenience: the inner problem's own bounds with the given scales.
  TransformedProblem(const Problem& inner, std::vector<Scale> scales);

  const ParameterTransform& transform() const { return transform_; }

  int Dimension() const override { return transform_.Dimension(); }
  Eigen::VectorXd LowerBounds() const override { return transform_.SearchLower(); }
  Eigen::VectorXd UpperBounds() const override { return transform_.SearchUpper(); }
  std::vector<std::string> ParameterNames() const override { return inner_.ParameterNames(); }
  int NumConstraints() const override { return inner_.NumConstraints(); }
  std::vector<std::string> ConstraintNames() const override { return inner_.ConstraintNames(); }
  std::vector<std::string> ComponentNames() const override { return inner_.ComponentNames(); }
  std::vector<double> EvaluateConstraints(const Eigen::VectorXd& search) const override;
  void EvaluateBatch(std::span<const Eigen::VectorXd> search, std::span<Evaluation> out,
                     const EvaluateOptions& options) const override;

 private:
  const Problem& inner_;
  ParameterTransform transform_;
};

}  // namespace quadtune::optim
