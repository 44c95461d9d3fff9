// The exponent of a power law y = c x^k, fitted by least squares on
// log y against log x: what `quadtune bench --scaling` reports for each
// factor it varies (k = 1: cost linear in the factor, k = 0: flat).
#pragma once

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace quadtune::bench {

struct LogLogFit {
  double exponent = 0.0;     // k, the slope of log y on log x
  double coefficient = 0.0;  // c, y at x = 1 on the fitted line
  double r_squared = 0.0;    // of the fit in log space; 1 when every log y is equal
  int points = 0;
};

// Throws std::invalid_argument for sizes that differ, fewer than two
// points, a value that is not positive and finite (no logarithm), or x all
// equal (no slope).
inline LogLogFit FitLogLog(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size())
    throw std::invalid_argument("FitLogLog: " + std::to_string(x.size()) + " x values but " +
                                std::to_string(y.size()) + " y values");
  if (x.size() < 2)
    throw std::invalid_argument("FitLogLog: " + std::to_string(x.size()) +
                                " points: needs at least 2");
  const double n = static_cast<double>(x.size());
  double mean_u = 0.0, mean_v = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0 && std::isfinite(x[i]) && y[i] > 0.0 && std::isfinite(y[i])))
      throw std::invalid_argument("FitLogLog: point " + std::to_string(i) +
                                  " is not positive and finite");
    mean_u += std::log(x[i]);
    mean_v += std::log(y[i]);
  }
  mean_u /= n;
  mean_v /= n;
  // Centred sums: the slope of an exact power law comes back to rounding,
  // where the raw normal equations would cancel digits.
  double suu = 0.0, suv = 0.0, svv = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double du = std::log(x[i]) - mean_u, dv = std::log(y[i]) - mean_v;
    suu += du * du;
    suv += du * dv;
    svv += dv * dv;
  }
  if (suu == 0.0) throw std::invalid_argument("FitLogLog: every x is equal: no slope");
  LogLogFit f;
  f.exponent = suv / suu;
  f.coefficient = std::exp(mean_v - f.exponent * mean_u);
  f.r_squared = svv == 0.0 ? 1.0 : (suv * suv) / (suu * svv);
  f.points = static_cast<int>(x.size());
  return f;
}

}  // namespace quadtune::bench
