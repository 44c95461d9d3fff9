#include "quadtune/core/roac_controller.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {
void RoacBounds::Validate() const {
  for (int i = 0; i < 4; ++i) {
    CheckPositive("RoacBounds", Indexed("a_min", i), a_min[i]);
    CheckFiniteGt("RoacBounds", Indexed("a_max", i), a_max[i], a_min[i], Indexed("a_min", i));
    CheckPositive("RoacBounds", Indexed("d_max", i), d_max[i]);
  }
}

void RoacObserverOptions::SetPoles(const std::array<double, 8>& poles) {
  for (int j = 0; j < 4; ++j) {
    const double p1 = poles[2 * j], p2 = poles[2 * j + 1];
    l1[j] = -(p1 + p2);
    l2[j] = p1 * p2 - frequency[j] * frequency[j];
  }
}

std::array<std::complex<double>, 2> RoacObserverOptions::Poles(int block) const {
  // lambda^2 + l1 lambda + (w^2 + l2) = 0.
  const double b = l1[block], c = frequency[block] * frequency[block] + l2[block];
  const std::complex<double> root = std::sqrt(std::complex<double>(b * b - 4.0 * c, 0.0));
  return {(-b + root) * 0.5, (-b - root) * 0.5};
}

void RoacObserverOptions::Validate() const {
  for (int j = 0; j < 4; ++j) {
    CheckNonNegative("RoacObserverOptions", Indexed("frequency", j), frequency[j]);
    // Hurwitz test of lambda^2 + l1 lambda + (w^2 + l2).
    CheckFinite("RoacObserverOptions", Indexed("l1", j), l1[j]);
    CheckThat(l1[j] > 0.0, "RoacObserverOptions", Indexed("l1", j), l1[j],
              "must be > 0 (the error must decay)");
    CheckFinite("RoacObserverOptions", Indexed("l2", j), l2[j]);
    if (!(frequency[j] * frequency[j] + l2[j] > 0.0))
      CheckFail("RoacObserverOptions", Indexed("l2", j), CheckValueText(l2[j]),
                "must be > -w^2 = " + CheckValueText(-frequency[j] * frequency[j]) +
                    " (the error must decay)");
  }
}

void RoacOptions::Validate() const {
  bounds.Validate();
  observer.Validate();
  CheckIn("RoacOptions", "min_tilt_cosine", min_tilt_cosine, 0.0, 1.0, Ends::kOpenClosed);
  for (int i = 0; i < 4; ++i)
    CheckFinite("RoacOptions", Indexed("initial_rates", i), initial_rates[i]);
}

}  // namespace quadtune
