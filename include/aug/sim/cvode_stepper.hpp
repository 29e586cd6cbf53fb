// SPDX-License-Identifier: MIT
#pragma once
// CvodeStepper<N>: SUNDIALS CVODE (6.4, double precision) behind the same system shape as Rk4:
// `sys(const State& x, State& dxdt, double t)` with State = Eigen::Matrix<double, N, 1>.
//
// Host-side only (heap, SUNDIALS, may rethrow what `sys` throws); link aug::cvode (CMake option
// AUG_WITH_SUNDIALS). The stepper knows nothing of sign(): keeping discontinuities out of the
// right-hand side is the caller's job. Integrate between control samples (zero-order hold captured
// inside `sys`) and let each integrate() call restart CVODE (docs/control.md, "Discretisation
// and simulation"). Newton iteration uses the stepper's own forward-difference Jacobian of `sys`
// (CVodeSetJacFn, no allocation per restart, optionally reused across restarts); fixed-point
// iteration needs none (CvodeOptions::iteration; docs/benchmarks.md "CVODE settings").

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "aug/core/result.hpp"
#include "aug/sim/cvode_options.hpp"

namespace aug {
namespace sim {

/// What one integrate() call did. On failure x holds CVODE's solution at `t` (the last time it
/// reached), so a caller can report where the trouble started.
struct CvodeResult {
  int flag = CV_SUCCESS;       ///< CVODE's return flag (CV_SUCCESS or CV_TSTOP_RETURN when ok)
  char flag_name[32] = {};     ///< CVodeGetReturnFlagName(flag), e.g. "CV_TOO_MUCH_WORK"
  char message[256] = {};      ///< CVODE's (or the stepper's) last error message, "" if none
  double t = 0.0;              ///< time reached (== t1 exactly on success)
  long steps = 0;              ///< internal steps taken by this call
  bool reinitialised = false;  ///< whether this call restarted CVODE (CVodeReInit)
  bool rhs_nonfinite = false;  ///< the right-hand side produced a non-finite value in this call

  bool ok() const noexcept { return flag >= 0; }
  explicit operator bool() const noexcept { return ok(); }
};

/// Counters since construction.
struct CvodeStats {
  long reinits = 0;     ///< CVodeReInit calls
  long steps = 0;       ///< internal steps over all integrate() calls
  long rhs_evals = 0;   ///< right-hand side evaluations over all calls (incl. difference Jacobians)
  long jac_evals = 0;   ///< Jacobians computed (difference quotients of the system, N evaluations)
  long jac_reuses = 0;  ///< restarts that reused the previous sample's Jacobian (jacobian_reuse)
};

template <int N>
class CvodeStepper {
  static_assert(N > 0, "CvodeStepper: N must be a positive compile-time dimension");

 public:
  using State = Eigen::Matrix<double, N, 1>;
  using Scalar = double;

  /// Builds every SUNDIALS object. Invalid options or a SUNDIALS set-up failure leave the stepper
  /// not ok(): status() says why and every integrate() returns CV_ILL_INPUT or CV_MEM_FAIL.
  explicit CvodeStepper(const CvodeOptions& options = CvodeOptions{})
      : impl_(std::make_unique<Impl>()) {
    impl_->setup(options);
  }

  CvodeStepper(const CvodeStepper&) = delete;
  CvodeStepper& operator=(const CvodeStepper&) = delete;
  CvodeStepper(CvodeStepper&&) noexcept = default;  ///< the moved-from stepper is unusable
  CvodeStepper& operator=(CvodeStepper&&) noexcept = default;
  ~CvodeStepper() = default;

  bool ok() const noexcept { return impl_ && impl_->setup_status.ok(); }
  /// Ok, or why construction failed (the options field, or "SUNDIALS" for an allocation failure).
  Status status() const noexcept {
    if (!impl_) return Error{"CvodeStepper", "moved from"};
    return impl_->setup_status;
  }
  const CvodeOptions& options() const noexcept {
    static const CvodeOptions defaults{};
    return impl_ ? impl_->options : defaults;
  }
  CvodeStats stats() const noexcept { return impl_ ? impl_->stats : CvodeStats{}; }

  /// Forces the next integrate() call to restart CVODE (only needed with reinit_each_call=false,
  /// when the right-hand side changed discontinuously without x or t0 changing).
  void request_reinit() noexcept {
    if (impl_) impl_->need_reinit = true;
  }

  /// Advances x from t0 to t1 (t1 >= t0) with CV_NORMAL and stop time t1, so CVODE never
  /// evaluates sys beyond t1. Restarts CVODE as described at CvodeOptions::reinit_each_call.
  /// An exception thrown by sys is rethrown here (after CVODE has been stopped cleanly).
  template <class System>
  CvodeResult integrate(System&& sys, State& x, double t0, double t1) {
    CvodeResult r;
    r.t = t0;
    if (!impl_) return fail(r, CV_MEM_NULL, "CvodeStepper was moved from");
    Impl& im = *impl_;
    if (!im.setup_status.ok()) {
      const Error& e = im.setup_status.error();
      return fail(r, validate(im.options).ok() ? CV_MEM_FAIL : CV_ILL_INPUT, e.field, e.reason);
    }
    if (!aug::detail::is_finite(t0)) return fail(r, CV_ILL_INPUT, "t0", "must be finite");
    if (!aug::detail::is_finite(t1)) return fail(r, CV_ILL_INPUT, "t1", "must be finite");
    if (t1 < t0) return fail(r, CV_ILL_INPUT, "t1", "must not precede t0");
    for (int i = 0; i < N; ++i) {
      if (!aug::detail::is_finite(x[i]))
        return fail(r, CV_ILL_INPUT, "x", "initial state not finite");
    }
    if (t1 == t0) {
      set_flag_name(r);
      return r;
    }

    im.message[0] = '\0';
    im.nonfinite = false;
    im.jac_this_call = 0;
    if (im.jac_age < im.options.jacobian_reuse) ++im.jac_age;
    im.pending = nullptr;
    double* y = N_VGetArrayPointer(im.y);
    const bool restart =
        im.need_reinit || im.options.reinit_each_call || t0 != im.t_last || x != im.x_last;
    if (restart) {
      Eigen::Map<State> y0(y);
      y0 = x;
      if (int f = CVodeReInit(im.mem, t0, im.y); f != CV_SUCCESS) return finish(r, f, x);
      ++im.stats.reinits;
      im.need_reinit = false;
      r.reinitialised = true;
    }
    if (int f = CVodeSetStopTime(im.mem, t1); f != CV_SUCCESS) return finish(r, f, x);

    long steps_before = 0, rhs_before = 0;
    CVodeGetNumSteps(im.mem, &steps_before);
    CVodeGetNumRhsEvals(im.mem, &rhs_before);

    using Sys = std::remove_reference_t<System>;
    im.sys = const_cast<void*>(static_cast<const void*>(std::addressof(sys)));
    im.call = &Impl::template call_system<Sys>;

    double t_reached = t0;
    const int flag = CVode(im.mem, t1, im.y, &t_reached, CV_NORMAL);

    im.sys = nullptr;
    im.call = nullptr;
    long steps_after = 0, rhs_after = 0;
    CVodeGetNumSteps(im.mem, &steps_after);
    CVodeGetNumRhsEvals(im.mem, &rhs_after);
    r.steps = steps_after - steps_before;
    im.stats.steps += r.steps;
    im.stats.rhs_evals += rhs_after - rhs_before;
    r.rhs_nonfinite = im.nonfinite;
    r.t = t_reached;
    x = Eigen::Map<const State>(y);
    finish(r, flag, x);

    if (im.pending) {
      std::exception_ptr e = std::move(im.pending);
      im.pending = nullptr;
      std::rethrow_exception(e);
    }
    return r;
  }

 private:
  struct Impl {
    CvodeOptions options{};
    Status setup_status = Ok{};
    SUNContext ctx = nullptr;
    N_Vector y = nullptr;
    SUNMatrix A = nullptr;
    SUNLinearSolver LS = nullptr;
    SUNNonlinearSolver NLS = nullptr;  // fixed-point iteration only
    void* mem = nullptr;
    N_Vector ewt = nullptr;  // CVODE's error weights, for the difference Jacobian's increments

    // the system of the integrate() call in progress, type-erased
    void* sys = nullptr;
    int (*call)(Impl&, double, const double*, double*) = nullptr;
    std::exception_ptr pending;
    bool nonfinite = false;
    char message[256] = {};

    bool need_reinit = true;
    double t_last = 0.0;
    State x_last = State::Zero();
    State x_tmp = State::Zero();
    State dx_tmp = State::Zero();
    CvodeStats stats{};
    // The last difference Jacobian, reused at a restart while younger than jacobian_reuse calls.
    Eigen::Matrix<double, N, N> jac_saved = Eigen::Matrix<double, N, N>::Zero();
    bool jac_valid = false;
    int jac_age = 0;        // integrate() calls since jac_saved was computed
    int jac_this_call = 0;  // Jacobian requests in the integrate() call in progress

    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
      if (mem) CVodeFree(&mem);
      if (LS) SUNLinSolFree(LS);
      if (NLS) SUNNonlinSolFree(NLS);
      if (ewt) N_VDestroy(ewt);
      if (A) SUNMatDestroy(A);
      if (y) N_VDestroy(y);
      if (ctx) SUNContext_Free(&ctx);
    }

    void setup(const CvodeOptions& o) {
      options = o;
      setup_status = validate(o);
      if (!setup_status.ok()) return;
      const Error alloc{"SUNDIALS", "could not create the CVODE solver objects"};
      if (SUNContext_Create(nullptr, &ctx) != 0 || !ctx) {
        setup_status = alloc;
        return;
      }
      y = N_VNew_Serial(N, ctx);
      ewt = y ? N_VNew_Serial(N, ctx) : nullptr;
      A = ewt ? SUNDenseMatrix(N, N, ctx) : nullptr;
      LS = A ? SUNLinSol_Dense(y, A, ctx) : nullptr;
      if (!LS) {
        setup_status = alloc;
        return;
      }
      N_VConst(0.0, y);
      void* m = CVodeCreate(o.method == CvodeMethod::bdf ? CV_BDF : CV_ADAMS, ctx);
      if (!m) {
        setup_status = alloc;
        return;
      }
      bool good = CVodeInit(m, &Impl::rhs, 0.0, y) == CV_SUCCESS;
      mem = m;  // owned from here on (CVodeFree in the destructor), even if CVodeInit failed
      good = good && CVodeSetUserData(mem, this) == CV_SUCCESS;
      good = good && CVodeSetErrHandlerFn(mem, &Impl::on_error, this) == CV_SUCCESS;
      good = good && CVodeSStolerances(mem, o.rtol, o.atol) == CV_SUCCESS;
      if (o.iteration == CvodeIteration::fixed_point) {
        NLS = SUNNonlinSol_FixedPoint(y, 0, ctx);
        good = good && NLS && CVodeSetNonlinearSolver(mem, NLS) == CV_SUCCESS;
      } else {
        good = good && CVodeSetLinearSolver(mem, LS, A) == CV_SUCCESS;
        good = good && CVodeSetJacFn(mem, &Impl::jac) == CV_SUCCESS;
      }
      good = good && CVodeSetMaxNumSteps(mem, o.max_steps) == CV_SUCCESS;
      good = good && CVodeSetInitStep(mem, o.initial_step) == CV_SUCCESS;
      good = good && CVodeSetMaxStep(mem, o.max_step) == CV_SUCCESS;
      good = good && CVodeSetMinStep(mem, o.min_step) == CV_SUCCESS;
      if (o.max_order > 0) good = good && CVodeSetMaxOrd(mem, o.max_order) == CV_SUCCESS;
      if (!good) setup_status = Error{"SUNDIALS", "CVODE refused the solver settings"};
    }

    template <class Sys>
    static int call_system(Impl& im, double t, const double* yv, double* ydot) {
      im.x_tmp = Eigen::Map<const State>(yv);
      (*static_cast<Sys*>(im.sys))(static_cast<const State&>(im.x_tmp), im.dx_tmp, t);
      for (int i = 0; i < N; ++i) {
        if (!aug::detail::is_finite(im.dx_tmp[i])) {
          if (!im.nonfinite) {
            std::snprintf(im.message, sizeof im.message,
                          "right-hand side component %d is not finite at t = %.17g", i, t);
          }
          im.nonfinite = true;
          return im.options.nonfinite_rhs_recoverable ? 1 : -1;
        }
      }
      Eigen::Map<State> out(ydot);
      out = im.dx_tmp;
      return 0;
    }

    static int rhs(realtype t, N_Vector yv, N_Vector ydot, void* user_data) {
      Impl& im = *static_cast<Impl*>(user_data);
      if (!im.call) return -1;  // CVODE only calls back from inside integrate()
      try {
        return im.call(im, t, N_VGetArrayPointer(yv), N_VGetArrayPointer(ydot));
      } catch (...) {
        im.pending = std::current_exception();
        return -1;  // unrecoverable: CVODE stops with CV_RHSFUNC_FAIL, integrate() rethrows
      }
    }

    // Forward-difference Jacobian of the system, column by column into J, without allocation
    // (SUNDIALS' own difference quotient clones an N_Vector, 3 mallocs, at every restart). The
    // increments are SUNDIALS' (cvLsDenseDQJac): sigma_j = max(sqrt(uround) |y_j|, min_inc /
    // ewt_j). At a restart (no step taken yet) the previous Jacobian is reused while it is
    // younger than options.jacobian_reuse calls: Newton's convergence test still decides the
    // accuracy, and a second request in the same call (a convergence failure) recomputes it.
    static int jac(realtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void* user_data, N_Vector,
                   N_Vector, N_Vector) {
      Impl& im = *static_cast<Impl*>(user_data);
      if (!im.call) return -1;
      long nst = 0;
      CVodeGetNumSteps(im.mem, &nst);
      double* const Jd = SM_DATA_D(J);  // column-major, N x N
      Eigen::Map<Eigen::Matrix<double, N, N>> Jm(Jd);
      const bool first_request = im.jac_this_call++ == 0;
      if (nst == 0 && first_request && im.jac_valid && im.jac_age < im.options.jacobian_reuse) {
        Jm = im.jac_saved;
        ++im.stats.jac_reuses;
        return 0;
      }
      const double* y = N_VGetArrayPointer(yv);
      const double* f = N_VGetArrayPointer(fy);
      double h = 0.0;
      CVodeGetCurrentStep(im.mem, &h);
      CVodeGetErrWeights(im.mem, im.ewt);
      const double* w = N_VGetArrayPointer(im.ewt);
      const double uround = std::numeric_limits<double>::epsilon(), srur = std::sqrt(uround);
      double fnorm = 0.0;
      for (int i = 0; i < N; ++i)
        fnorm += (f[i] * w[i]) * (f[i] * w[i]);
      fnorm = std::sqrt(fnorm / N);
      const double min_inc = fnorm != 0.0 ? 1000.0 * std::abs(h) * uround * N * fnorm : 1.0;
      State yp = Eigen::Map<const State>(y);
      try {
        for (int j = 0; j < N; ++j) {
          const double yj = yp[j];
          const double inc = std::max(srur * std::abs(yj), min_inc / w[j]);
          yp[j] = yj + inc;
          double* col = Jd + std::size_t(j) * N;
          const int r = im.call(im, t, yp.data(), col);
          yp[j] = yj;
          if (r != 0) return r;
          for (int i = 0; i < N; ++i)
            col[i] = (col[i] - f[i]) / inc;
        }
      } catch (...) {
        im.pending = std::current_exception();
        return -1;
      }
      im.stats.rhs_evals += N;
      ++im.stats.jac_evals;
      im.jac_saved = Jm;
      im.jac_valid = true;
      im.jac_age = 0;
      return 0;
    }

    static void on_error(int error_code, const char* module, const char* function, char* msg,
                         void* user_data) {
      Impl& im = *static_cast<Impl*>(user_data);
      if (error_code > 0) return;  // warnings (e.g. t + h == t) do not replace an error message
      if (im.nonfinite) return;    // keep the more useful "not finite" message
      std::snprintf(im.message, sizeof im.message, "%s %s: %s", module ? module : "",
                    function ? function : "", msg ? msg : "");
    }
  };

  static void set_flag_name(CvodeResult& r) noexcept {
    // The common successes without CVodeGetReturnFlagName, which mallocs (no heap per sample).
    if (r.flag == CV_SUCCESS || r.flag == CV_TSTOP_RETURN) {
      std::snprintf(r.flag_name, sizeof r.flag_name, "%s",
                    r.flag == CV_SUCCESS ? "CV_SUCCESS" : "CV_TSTOP_RETURN");
      return;
    }
    char* name = CVodeGetReturnFlagName(r.flag);  // malloc'ed by SUNDIALS 6: ours to free
    if (name) {
      std::snprintf(r.flag_name, sizeof r.flag_name, "%s", name);
      std::free(name);
    } else {
      std::snprintf(r.flag_name, sizeof r.flag_name, "%d", r.flag);
    }
  }

  static CvodeResult& fail(CvodeResult& r, int flag, const char* what, const char* reason = "") {
    r.flag = flag;
    std::snprintf(r.message, sizeof r.message, "%s%s%s", what, reason[0] ? ": " : "", reason);
    set_flag_name(r);
    return r;
  }

  // Records the flag and the state CVODE stopped in; a failed call makes the next one restart.
  CvodeResult& finish(CvodeResult& r, int flag, const State& x) {
    Impl& im = *impl_;
    r.flag = flag;
    set_flag_name(r);
    std::memcpy(r.message, im.message, sizeof r.message);
    im.t_last = r.t;
    im.x_last = x;
    if (flag < 0) im.need_reinit = true;
    return r;
  }

  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
}  // namespace aug
