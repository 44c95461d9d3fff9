#include "quadtune/optim/transform.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace quadtune::optim {

std::string ToString(Scale scale) { return scale == Scale::kLog10 ? "log10" : "linear"; }

std::string ScaleBoundRule(Scale scale, double lower) {
  return scale == Scale::kLog10 && !(lower > 0.0) ? "a log10 parameter needs lower > 0" : "";
}

ParameterTransform::ParameterTransform(Eigen::VectorXd natural_lower, Eigen::VectorXd natural_upper,
                                       std::vector<Scale> scales)
    : natural_lower_(std::move(natural_lower)),
      natural_upper_(std::move(natural_upper)),
      scales_(std::move(scales)) {
  const size_t n = scales_.size();
  if (natural_lower_.size() != static_cast<Eigen::Index>(n) ||
      natural_upper_.size() != static_cast<Eigen::Index>(n)) {
    std::ostringstream os;
    os << "Invalid ParameterTransform: " << n << " scales but bounds of sizes "
       << natural_lower_.size() << " and " << natural_upper_.size();
    throw std::invalid_argument(os.str());
  }
  search_lower_.resize(n);
  search_upper_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double lo = natural_lower_[i];
    const double hi = natural_upper_[i];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
      std::ostringstream os;
      os << "Invalid ParameterTransform bounds[" << i << "] = [" << lo << ", " << hi
         << "]: must be finite with lower <= upper";
      throw std::invalid_argument(os.str());
    }
    if (const std::string rule = ScaleBoundRule(scales_[i], lo); !rule.empty()) {
      std::ostringstream os;
      os << "Invalid ParameterTransform bounds[" << i << "] lower = " << lo << ": " << rule;
      throw std::invalid_argument(os.str());
    }
    search_lower_[i] = scales_[i] == Scale::kLog10 ? std::log10(lo) : lo;
    search_upper_[i] = scales_[i] == Scale::kLog10 ? std::log10(hi) : hi;
    // The optimisers move in the search box (log10 bounds are always
    // representable; a linear box near the doubles' end is not).
    if (const std::string rule = SearchIntervalRule(search_lower_[i], search_upper_[i]);
        !rule.empty()) {
      std::ostringstream os;
      os << "Invalid ParameterTransform bounds[" << i << "] = [" << lo << ", " << hi
         << "], searched as [" << search_lower_[i] << ", " << search_upper_[i] << "]: " << rule;
      throw std::invalid_argument(os.str());
    }
  }
}

Eigen::VectorXd ParameterTransform::ToSearch(const Eigen::VectorXd& natural) const {
  Eigen::VectorXd s(natural.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    s[i] = scales_[i] == Scale::kLog10 ? std::log10(natural[i]) : natural[i];
  }
  return s;
}

Eigen::VectorXd ParameterTransform::ToNatural(const Eigen::VectorXd& search) const {
  Eigen::VectorXd x(search.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double v = scales_[i] == Scale::kLog10 ? std::pow(10.0, search[i]) : search[i];
    x[i] = std::clamp(v, natural_lower_[i], natural_upper_[i]);
  }
  return x;
}

TransformedProblem::TransformedProblem(const Problem& inner, ParameterTransform transform)
    : inner_(inner), transform_(std::move(transform)) {
  if (transform_.Dimension() != inner_.Dimension()) {
    throw std::invalid_argument("Invalid TransformedProblem: transform of dimension " +
                                std::to_string(transform_.Dimension()) + " for a problem of " +
                                std::to_string(inner_.Dimension()));
  }
}

TransformedProblem::TransformedProblem(const Problem& inner, std::vector<Scale> scales)
    : TransformedProblem(
          inner, ParameterTransform(inner.LowerBounds(), inner.UpperBounds(), std::move(scales))) {}

std::vector<double> TransformedProblem::EvaluateConstraints(const Eigen::VectorXd& search) const {
  return inner_.EvaluateConstraints(transform_.ToNatural(search));
}

void TransformedProblem::EvaluateBatch(std::span<const Eigen::VectorXd> search,
                                       std::span<Evaluation> out,
                                       const EvaluateOptions& options) const {
  std::vector<Eigen::VectorXd> natural(search.size());
  for (size_t i = 0; i < search.size(); ++i) natural[i] = transform_.ToNatural(search[i]);
  inner_.EvaluateBatch(natural, out, options);
}

}  // namespace quadtune::optim
