// SPDX-License-Identifier: MIT
#pragma once
// Options of the CVODE stepper (aug/sim/cvode_stepper.hpp), kept apart so that scenario data can
// hold them without including SUNDIALS.

#include "aug/core/result.hpp"

namespace aug::sim {

enum class CvodeMethod {
  bdf,    ///< backward differentiation formulas (stiff problems; the default)
  adams,  ///< Adams-Moulton (non-stiff problems)
};

/// How CVODE solves each step's implicit equations.
enum class CvodeIteration {
  newton,       ///< Newton with the dense linear solver and the stepper's Jacobian (the default)
  fixed_point,  ///< functional iteration: no Jacobian, no linear algebra (non-stiff problems)
};

struct CvodeOptions {
  CvodeMethod method = CvodeMethod::bdf;
  double rtol = 1e-8;         ///< relative tolerance, finite and > 0
  double atol = 1e-10;        ///< absolute tolerance (every component), finite and > 0
  long max_steps = 100000;    ///< internal steps allowed per integrate() call, > 0
  double initial_step = 0.0;  ///< first step after each (re)initialisation; 0 = CVODE's estimate
  double max_step = 0.0;      ///< largest internal step; 0 = unbounded
  double min_step = 0.0;      ///< smallest internal step; 0 = none (must be <= max_step if set)
  int max_order = 0;          ///< 0 = method default (BDF 5, Adams 12); else 1..5 / 1..12
  /// true (default): every integrate() call restarts CVODE with CVodeReInit, as a sampled-data
  /// loop needs (the zero-order-held input inside sys may have changed at t0, and CVODE's history
  /// would straddle the jump). false: restart only when x was changed from outside, t0 differs from
  /// where the last call stopped, or the last call failed; for a right-hand side that is smooth
  /// across calls (e.g. dense output of one continuous trajectory).
  bool reinit_each_call = true;
  /// A right-hand side value that is not finite stops CVODE with CV_RHSFUNC_FAIL (the callback
  /// returns -1) when false (default). When true the callback returns 1 (recoverable): CVODE
  /// retries with smaller steps, which rescues a trial step that overflowed, but crawls towards a
  /// genuine singularity until CV_TOO_MUCH_WORK or CV_REPTD_RHSFUNC_ERR (at t = t0:
  /// CV_FIRST_RHSFUNC_ERR). Either way CvodeResult::rhs_nonfinite and message say what happened.
  bool nonfinite_rhs_recoverable = false;
  /// A restart (CVodeReInit) reuses the stepper's last difference Jacobian while it was computed
  /// fewer than this many integrate() calls ago (0: a fresh Jacobian at every restart). Newton's
  /// convergence test still sets the accuracy; a convergence failure recomputes it at once.
  int jacobian_reuse = 0;
  CvodeIteration iteration = CvodeIteration::newton;
};

/// Checks every field; the Error names the first offending one.
inline Status validate(const CvodeOptions& o) noexcept {
  if (!aug::detail::is_finite(o.rtol) || !(o.rtol > 0.0)) {
    return Error{"rtol", "relative tolerance must be finite and > 0", o.rtol};
  }
  if (!aug::detail::is_finite(o.atol) || !(o.atol > 0.0)) {
    return Error{"atol", "absolute tolerance must be finite and > 0", o.atol};
  }
  if (o.max_steps <= 0) {
    return Error{"max_steps", "maximum number of steps must be > 0", double(o.max_steps)};
  }
  if (!aug::detail::is_finite(o.initial_step) || o.initial_step < 0.0) {
    return Error{"initial_step", "initial step must be finite and >= 0 (0: CVODE's estimate)",
                 o.initial_step};
  }
  if (!aug::detail::is_finite(o.max_step) || o.max_step < 0.0) {
    return Error{"max_step", "maximum step must be finite and >= 0 (0: unbounded)", o.max_step};
  }
  if (!aug::detail::is_finite(o.min_step) || o.min_step < 0.0) {
    return Error{"min_step", "minimum step must be finite and >= 0 (0: none)", o.min_step};
  }
  if (o.max_step > 0.0 && o.min_step > o.max_step) {
    return Error{"min_step", "minimum step must not exceed max_step", o.min_step, true, o.max_step};
  }
  const int order_limit = o.method == CvodeMethod::bdf ? 5 : 12;
  if (o.max_order < 0 || o.max_order > order_limit) {
    return Error{"max_order", "maximum order must be 0 (default) or 1..5 (BDF) / 1..12 (Adams)",
                 double(o.max_order), true, double(order_limit)};
  }
  if (o.jacobian_reuse < 0) {
    return Error{"jacobian_reuse", "must be >= 0 (0: a fresh Jacobian at every restart)",
                 double(o.jacobian_reuse)};
  }
  return Ok{};
}

}  // namespace aug::sim
