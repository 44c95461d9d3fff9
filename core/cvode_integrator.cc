#include "quadtune/core/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "quadtune/core/check.h"

namespace quadtune {
namespace {

// CvodeOptions::Validate's ranges (docs/troubleshooting.md): the relative
// tolerance in [1e-14, 1e-3], the absolute one in [1e-16, 1e-3].
constexpr double kMinRelativeTolerance = 1e-14;
constexpr double kMinAbsoluteTolerance = 1e-16;
constexpr double kMaxTolerance = 1e-3;

void Check(int flag, const char* call) {
  if (flag < 0) {
    throw std::runtime_error(std::string("CVODE: ") + call + " failed with flag " +
                             std::to_string(flag));
  }
}

// CVODE's flags for "the integration itself failed" (see
// CvodeConvergenceError); the rest are misuse or internal errors.
bool IsConvergenceFailure(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK:
    case CV_TOO_MUCH_ACC:
    case CV_ERR_FAILURE:
    case CV_CONV_FAILURE:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_NLS_SETUP_FAIL:
    case CV_NLS_FAIL: return true;
    default: return false;
  }
}

// CVodeGetReturnFlagName's string is malloc'ed; this copies and frees it.
std::string FlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string copy = name ? name : "flag " + std::to_string(flag);
  std::free(name);
  return copy;
}

template <typename P>
P* CheckNotNull(P* p, const char* call) {
  if (p == nullptr) throw std::runtime_error(std::string("CVODE: ") + call + " returned null");
  return p;
}

}  // namespace

void CvodeOptions::Validate() const {
  CheckGt("CvodeOptions", "relative_tolerance", relative_tolerance, 0.0);
  CheckGt("CvodeOptions", "absolute_tolerance", absolute_tolerance, 0.0);
  // The SUNDIALS guide's advice made a rule (docs/troubleshooting.md): a
  // relative tolerance no looser than 1e-3 and not near the unit round-off
  // (2.2e-16); an absolute one, the noise level of a state near 0 (m, rad,
  // rad/s: all of order 1), not below the round-off of such a state, where
  // CVODE asks for an error no double arithmetic attains (1e-300: every run
  // ended in a convergence failure), and no coarser than 1e-3.
  if (!(relative_tolerance >= kMinRelativeTolerance && relative_tolerance <= kMaxTolerance))
    CheckFail("CvodeOptions", "relative_tolerance", CheckValueText(relative_tolerance),
              "must be in [" + CheckValueText(kMinRelativeTolerance) + ", " +
                  CheckValueText(kMaxTolerance) +
                  "]: looser is no reference solution, tighter is round-off (about 2.2e-16)");
  if (!(absolute_tolerance >= kMinAbsoluteTolerance && absolute_tolerance <= kMaxTolerance))
    CheckFail("CvodeOptions", "absolute_tolerance", CheckValueText(absolute_tolerance),
              "must be in [" + CheckValueText(kMinAbsoluteTolerance) + ", " +
                  CheckValueText(kMaxTolerance) +
                  "]: the error allowed on a state near 0, whose round-off is about 1e-16");
  CheckGe("CvodeOptions", "max_step", max_step, 0.0);
  CheckGt("CvodeOptions", "max_steps_per_call", max_steps_per_call, 0L);
}

std::string ToString(CvodeOptions::Method method) {
  return method == CvodeOptions::Method::kBdf ? "bdf" : "adams";
}

struct CvodeIntegrator::Impl {
  int size = 0;
  Rhs rhs;
  CvodeOptions options;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  bool initialised = false;
  std::exception_ptr error;

  static int Callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    try {
      self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      for (int i = 0; i < self->size; ++i) {
        if (!std::isfinite(NV_Ith_S(ydot, i))) return 1;  // recoverable: CVODE retries smaller
      }
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;  // unrecoverable
    }
  }

  ~Impl() {
    if (memory) CVodeFree(&memory);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

CvodeIntegrator::CvodeIntegrator(int size, Rhs rhs, const CvodeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.Validate();
  if (size <= 0) throw std::invalid_argument("CvodeIntegrator: size must be > 0");
  impl_->size = size;
  impl_->rhs = std::move(rhs);
  impl_->options = options;
  Check(SUNContext_Create(nullptr, &impl_->context), "SUNContext_Create");
  impl_->y = CheckNotNull(N_VNew_Serial(size, impl_->context), "N_VNew_Serial");
  const int lmm = options.method == CvodeOptions::Method::kBdf ? CV_BDF : CV_ADAMS;
  impl_->memory = CheckNotNull(CVodeCreate(lmm, impl_->context), "CVodeCreate");
  impl_->matrix = CheckNotNull(SUNDenseMatrix(size, size, impl_->context), "SUNDenseMatrix");
  impl_->solver =
      CheckNotNull(SUNLinSol_Dense(impl_->y, impl_->matrix, impl_->context), "SUNLinSol_Dense");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::Reset(double t0, const double* x0) {
  for (int i = 0; i < impl_->size; ++i) NV_Ith_S(impl_->y, i) = x0[i];
  void* mem = impl_->memory;
  if (!impl_->initialised) {
    Check(CVodeInit(mem, &Impl::Callback, t0, impl_->y), "CVodeInit");
    Check(CVodeSetUserData(mem, impl_.get()), "CVodeSetUserData");
    Check(CVodeSStolerances(mem, impl_->options.relative_tolerance,
                            impl_->options.absolute_tolerance),
          "CVodeSStolerances");
    Check(CVodeSetLinearSolver(mem, impl_->solver, impl_->matrix), "CVodeSetLinearSolver");
    Check(CVodeSetMaxNumSteps(mem, impl_->options.max_steps_per_call), "CVodeSetMaxNumSteps");
    if (impl_->options.max_step > 0.0)
      Check(CVodeSetMaxStep(mem, impl_->options.max_step), "CVodeSetMaxStep");
    impl_->initialised = true;
  } else {
    Check(CVodeReInit(mem, t0, impl_->y), "CVodeReInit");
  }
}

void CvodeIntegrator::AdvanceTo(double t_out, double* x) {
  if (!impl_->initialised) throw std::logic_error("CvodeIntegrator::AdvanceTo before Reset");
  Check(CVodeSetStopTime(impl_->memory, t_out), "CVodeSetStopTime");
  sunrealtype t_reached = 0.0;
  const int flag = CVode(impl_->memory, t_out, impl_->y, &t_reached, CV_NORMAL);
  if (impl_->error) {
    std::exception_ptr e = impl_->error;
    impl_->error = nullptr;
    std::rethrow_exception(e);
  }
  if (flag < 0 && IsConvergenceFailure(flag)) {
    std::ostringstream os;
    os << "CVODE could not integrate to t = " << t_out << " (stopped at t = " << t_reached
       << "): " << FlagName(flag);
    throw CvodeConvergenceError(os.str(), flag);
  }
  Check(flag, "CVode");
  for (int i = 0; i < impl_->size; ++i) x[i] = NV_Ith_S(impl_->y, i);
}

long CvodeIntegrator::steps() const {
  long n = 0;
  CVodeGetNumSteps(impl_->memory, &n);
  return n;
}

long CvodeIntegrator::rhs_evaluations() const {
  long n = 0;
  CVodeGetNumRhsEvals(impl_->memory, &n);
  return n;
}

}  // namespace quadtune
