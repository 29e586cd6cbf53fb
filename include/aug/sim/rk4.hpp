// SPDX-License-Identifier: MIT
#pragma once
// Rk4<State>: the classic fixed-step fourth-order Runge-Kutta stepper (the Simulink-style
// reproduction of the continuous closed loop, docs/control.md "Discretisation and
// simulation").
//
// A system is any callable `sys(const State& x, State& dxdt, Scalar t)` (boost::odeint shape);
// CvodeStepper (aug/sim/cvode_stepper.hpp) takes the same shape. State is a fixed-size Eigen
// column vector, so a step allocates nothing; Scalar may be float or double. Eigen + std only.

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "aug/core/result.hpp"

namespace aug {
namespace sim {

template <class State>
class Rk4 {
  static_assert(State::ColsAtCompileTime == 1 && State::RowsAtCompileTime != Eigen::Dynamic,
                "Rk4: State must be a fixed-size Eigen column vector");

 public:
  using state_type = State;
  using Scalar = typename State::Scalar;

  /// True when calling `sys` cannot throw; every member below is then noexcept.
  template <class System>
  static constexpr bool nothrow_system = noexcept(std::declval<System&>()(
      std::declval<const State&>(), std::declval<State&>(), std::declval<Scalar>()));

  /// One step of size dt from (t, x); x is overwritten with the value at t + dt.
  template <class System>
  void do_step(System&& sys, State& x, Scalar t, Scalar dt) const
      noexcept(nothrow_system<std::remove_reference_t<System>>) {
    const Scalar half = dt / Scalar(2);
    State k1, k2, k3, k4, xt;
    sys(static_cast<const State&>(x), k1, t);
    xt = x + half * k1;
    sys(static_cast<const State&>(xt), k2, t + half);
    xt = x + half * k2;
    sys(static_cast<const State&>(xt), k3, t + half);
    xt = x + dt * k3;
    sys(static_cast<const State&>(xt), k4, t + dt);
    x += (dt / Scalar(6)) * (k1 + Scalar(2) * (k2 + k3) + k4);
  }

  /// Advances x from t0 to t1 in n equal steps (substep times are t0 + i (t1 - t0) / n, not
  /// accumulated). Refuses n < 1, non-finite times and t1 < t0 (x is then left untouched).
  template <class System>
  Status integrate_n(System&& sys, State& x, Scalar t0, Scalar t1, int n) const
      noexcept(nothrow_system<std::remove_reference_t<System>>) {
    if (n < 1) return Error{"n", "number of RK4 substeps must be >= 1", double(n)};
    const Status span = check_span(t0, t1);
    if (!span.ok()) return span;
    const Scalar dt = (t1 - t0) / Scalar(n);
    for (int i = 0; i < n; ++i)
      do_step(sys, x, t0 + Scalar(i) * dt, dt);
    return Ok{};
  }

  /// Advances x from t0 to t1 with the fewest equal steps no longer than max_dt (up to rounding:
  /// a span that is an integer multiple of max_dt is not split into one extra sliver).
  /// Returns the number of steps taken (0 when t1 == t0).
  template <class System>
  Result<int> integrate(System&& sys, State& x, Scalar t0, Scalar t1, Scalar max_dt) const
      noexcept(nothrow_system<std::remove_reference_t<System>>) {
    if (!aug::detail::is_finite(max_dt) || !(max_dt > Scalar(0))) {
      return Error{"max_dt", "RK4 maximum step must be finite and > 0", double(max_dt)};
    }
    const Status span = check_span(t0, t1);
    if (!span.ok()) return span.error();
    if (t1 == t0) return 0;
    const Scalar ratio = (t1 - t0) / max_dt;
    if (!(ratio < Scalar(1e9))) {
      return Error{"max_dt", "too small for the interval (more than 1e9 RK4 steps)", double(max_dt),
                   true, double((t1 - t0) / Scalar(1e9))};
    }
    // Shave a few ulps so that e.g. 1.0 / 0.1 = 10.000000000000002 gives 10 steps, not 11.
    const Scalar shaved = ratio * (Scalar(1) - Scalar(16) * std::numeric_limits<Scalar>::epsilon());
    int n = static_cast<int>(std::ceil(shaved));
    if (n < 1) n = 1;
    const Status done = integrate_n(sys, x, t0, t1, n);
    if (!done.ok()) return done.error();
    return n;
  }

 private:
  static Status check_span(Scalar t0, Scalar t1) noexcept {
    if (!aug::detail::is_finite(t0)) return Error{"t0", "start time must be finite", double(t0)};
    if (!aug::detail::is_finite(t1)) return Error{"t1", "end time must be finite", double(t1)};
    if (t1 < t0) {
      return Error{"t1", "end time must not precede the start time t0", double(t1), true,
                   double(t0)};
    }
    return Ok{};
  }
};

}  // namespace sim
}  // namespace aug
