#include "quadtune/problems/gain_tolerance.h"

#include <random>

#include "quadtune/core/check.h"
#include "quadtune/optim/random.h"

namespace quadtune {

namespace {

bool UsesCorners(const GainTolerance& t, int dimension) {
  switch (t.members) {
    case GainTolerance::Members::kCorners: return true;
    case GainTolerance::Members::kSamples: return false;
    case GainTolerance::Members::kAuto: break;
  }
  return dimension <= GainTolerance::kMaxCornerDimension;
}

}  // namespace

std::string ToString(GainTolerance::Members m) {
  switch (m) {
    case GainTolerance::Members::kAuto: return "auto";
    case GainTolerance::Members::kCorners: return "corners";
    case GainTolerance::Members::kSamples: return "samples";
  }
  return "?";
}

std::string ToString(GainTolerance::Sample s) {
  return s == GainTolerance::Sample::kSign ? "sign" : "uniform";
}

void GainTolerance::Validate() const {
  CheckIn("GainTolerance", "gain_tolerance", gain_tolerance, 0.0, 0.5, Ends::kClosedOpen);
  CheckIn("GainTolerance", "samples", samples, 1, 4096, Ends::kClosed);
}

void GainTolerance::Validate(int dimension) const {
  Validate();
  if (active() && members == Members::kCorners && dimension > kMaxCornerDimension)
    CheckFail("GainTolerance", "members", "corners",
              "takes 2^d corners for d <= " + std::to_string(kMaxCornerDimension) +
                  " tuned gains, and this tuning has " + std::to_string(dimension) +
                  " (use members: samples)");
}

std::vector<Eigen::VectorXd> GainTolerance::RelativeOffsets(int dimension) const {
  std::vector<Eigen::VectorXd> offsets{Eigen::VectorXd::Zero(dimension)};
  if (!active()) return offsets;
  if (UsesCorners(*this, dimension)) {
    for (uint64_t k = 0; k < (uint64_t{1} << dimension); ++k) {
      Eigen::VectorXd o(dimension);
      for (int i = 0; i < dimension; ++i) o[i] = ((k >> i) & 1u) ? gain_tolerance : -gain_tolerance;
      offsets.push_back(o);
    }
    return offsets;
  }
  std::mt19937_64 rng(seed);
  for (int k = 0; k < samples; ++k) {
    Eigen::VectorXd o(dimension);
    for (int i = 0; i < dimension; ++i) {
      o[i] = sample == Sample::kSign ? ((rng() >> 63) ? gain_tolerance : -gain_tolerance)
                                     : gain_tolerance * (2.0 * optim::Uniform01(rng) - 1.0);
    }
    offsets.push_back(o);
  }
  return offsets;
}

}  // namespace quadtune
