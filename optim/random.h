// Portable draws from the run's std::mt19937_64. The standard distributions
// may differ between library implementations; these are written out so a
// seed means the same numbers everywhere. The optimisers draw from them,
// and so do the gain-tolerance members (problems/) and evaluate's gain
// error (jobs/).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace quadtune::optim {

// Uniform on [0, 1) with 53 random bits.
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform on {0, ..., n-1}, n >= 1 (Lemire's multiply-shift; the bias is
// below 2^-64 n, far under anything a swarm could notice).
inline uint64_t UniformIndex(std::mt19937_64& rng, uint64_t n) {
  return static_cast<uint64_t>((static_cast<unsigned __int128>(rng()) * n) >> 64);
}

// A point drawn uniformly in the box [lower, upper].
inline Eigen::VectorXd UniformInBox(std::mt19937_64& rng, const Eigen::VectorXd& lower,
                                    const Eigen::VectorXd& upper) {
  Eigen::VectorXd x(lower.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    x[i] = lower[i] + (upper[i] - lower[i]) * Uniform01(rng);
  }
  return x;
}

}  // namespace quadtune::optim

namespace quadtune::optim {

// Start points of a multi-start local method: the given initial points
// first, then uniform draws in the box, `starts` in all (more given points
// than starts: the first `starts` are used).
inline std::vector<Eigen::VectorXd> DrawStartPoints(std::mt19937_64& rng,
                                                    const std::vector<Eigen::VectorXd>& given,
                                                    int starts, const Eigen::VectorXd& lower,
                                                    const Eigen::VectorXd& upper) {
  std::vector<Eigen::VectorXd> points;
  points.reserve(starts);
  for (int k = 0; k < starts; ++k) {
    points.push_back(k < static_cast<int>(given.size()) ? given[k]
                                                        : UniformInBox(rng, lower, upper));
  }
  return points;
}

}  // namespace quadtune::optim
