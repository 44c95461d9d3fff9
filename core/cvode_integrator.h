// SUNDIALS CVODE as the reference integrator for smooth ODEs x' = f(t, x).
//
// The SUNDIALS handles (context, vector, matrix, linear solver, integrator
// memory) are owned here and released in the destructor; every SUNDIALS
// error code becomes a std::runtime_error naming the call. An exception
// thrown by the right-hand side is captured, CVODE is told the evaluation
// failed unrecoverably, and the exception is rethrown from AdvanceTo.
// SUNDIALS types stay inside cvode_integrator.cc.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadtune {

// CVODE gave up on the solution itself: CV_TOO_MUCH_WORK, CV_TOO_MUCH_ACC,
// CV_ERR_FAILURE, CV_CONV_FAILURE, CV_LSETUP_FAIL, CV_LSOLVE_FAIL,
// CV_FIRST_RHSFUNC_ERR, CV_REPTD_RHSFUNC_ERR (the right-hand side stayed
// non-finite), CV_NLS_SETUP_FAIL or CV_NLS_FAIL. flag() is the CVODE flag.
class CvodeConvergenceError : public std::runtime_error {
 public:
  CvodeConvergenceError(const std::string& what, int flag)
      : std::runtime_error(what), flag_(flag) {}
  int flag() const { return flag_; }

 private:
  int flag_;
};

struct CvodeOptions {
  enum class Method { kBdf, kAdams };
  Method method = Method::kBdf;  // BDF (stiff-safe) or Adams-Moulton (non-stiff)
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  double max_step = 0.0;  // 0: no limit
  long max_steps_per_call = 100000;

  void Validate() const;
};
std::string ToString(CvodeOptions::Method method);

class CvodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* x, double* xdot)>;

  CvodeIntegrator(int size, Rhs rhs, const CvodeOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Starts (or restarts, after a discontinuity) at (t0, x0).
  void Reset(double t0, const double* x0);
  // Integrates to t_out, never stepping past it, and writes x(t_out).
  // Throws CvodeConvergenceError when CVODE cannot reach t_out, rethrows
  // what the right-hand side threw, std::runtime_error for other failures.
  void AdvanceTo(double t_out, double* x);
  // Work done so far.
  long steps() const;
  long rhs_evaluations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quadtune
