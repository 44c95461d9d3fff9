// Shared test helpers: matrix comparison with relative and absolute
// tolerance, and an EXPECT_THROW_MESSAGE for errors whose text matters.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>

namespace quadtune::testing {

// Passes when every |a_ij - b_ij| <= abs_tol + rel_tol * max(|a_ij|, |b_ij|).
template <typename DerivedA, typename DerivedB>
::testing::AssertionResult CompareMatrices(const Eigen::MatrixBase<DerivedA>& a,
                                           const Eigen::MatrixBase<DerivedB>& b, double abs_tol,
                                           double rel_tol = 0.0) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "size mismatch: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  }
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      const double x = a(i, j), y = b(i, j);
      const double tol = abs_tol + rel_tol * std::max(std::abs(x), std::abs(y));
      if (!(std::abs(x - y) <= tol)) {
        std::ostringstream os;
        os << "entry (" << i << "," << j << "): " << x << " vs " << y << ", |diff| "
           << std::abs(x - y) << " > tol " << tol << "\nA =\n"
           << a << "\nB =\n"
           << b;
        return ::testing::AssertionFailure() << os.str();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace quadtune::testing

// Expects `statement` to throw a std::exception whose what() matches `regex`
// `pattern` (ECMAScript, searched anywhere in the message).
#define EXPECT_THROW_MESSAGE(statement, pattern)                                          \
  do {                                                                                    \
    bool quadtune_thrown = false;                                                         \
    try {                                                                                 \
      statement;                                                                          \
    } catch (const std::exception& quadtune_e) {                                          \
      quadtune_thrown = true;                                                             \
      EXPECT_TRUE(std::regex_search(std::string(quadtune_e.what()), std::regex(pattern))) \
          << "message: " << quadtune_e.what() << "\nexpected to match: " << pattern;      \
    }                                                                                     \
    EXPECT_TRUE(quadtune_thrown) << #statement " did not throw";                          \
  } while (0)
