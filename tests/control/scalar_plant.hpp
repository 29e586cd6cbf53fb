// SPDX-License-Identifier: MIT
#pragma once
// Test bench for the generic algorithms: the scalar plant s_dot = u + d(t) + rho1(t, s), with
// the matched perturbation d(t) = A sin(omega t), |d_dot| <= L = A omega.

#include <cmath>
#include <cstddef>

namespace aug_test {

template <class Scalar>
struct Sine {
  Scalar A = Scalar(0.5);
  Scalar omega = Scalar(2);
  Scalar operator()(Scalar t) const { return A * std::sin(omega * t); }
  Scalar rate(Scalar t) const { return A * omega * std::cos(omega * t); }
  /// Exact integral over [t, t + h] (the sampled plant needs no integrator).
  Scalar integral(Scalar t, Scalar h) const {
    return A * (std::cos(omega * t) - std::cos(omega * (t + h))) / omega;
  }
  Scalar lipschitz() const { return A * omega; }
};

/// Summary of a run: max |s| after t_band, and when |s| last left tol (0 if never above).
template <class Scalar>
struct RunSummary {
  Scalar band = Scalar(0);
  Scalar last_above_tol = Scalar(0);
  Scalar s_final = Scalar(0);
  Scalar max_abs_z = Scalar(0);
  bool finite = true;
};

/// Sampled loop with zero-order hold: u_k = update(s_k, h), then the plant is integrated exactly.
template <class Scalar, class Update, class Z>
RunSummary<Scalar> run_sampled(Update&& update, Z&& z_of, Scalar s0, Scalar h, Scalar T,
                               Scalar t_band, Scalar tol, const Sine<Scalar>& d) {
  RunSummary<Scalar> r;
  Scalar s = s0;
  const auto n = static_cast<std::size_t>(std::llround(T / h));
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar t = static_cast<Scalar>(k) * h;
    const Scalar u = update(s, h);
    s = s + h * u + d.integral(t, h);
    const Scalar t1 = t + h;
    if (!std::isfinite(s)) r.finite = false;
    if (t1 >= t_band && std::abs(s) > r.band) r.band = std::abs(s);
    if (std::abs(s) > tol) r.last_above_tol = t1;
    if (std::abs(z_of()) > r.max_abs_z) r.max_abs_z = std::abs(z_of());
  }
  r.s_final = s;
  return r;
}

/// Continuous loop: [s, z] integrated together by fixed-step RK4, as a simulator would.
/// deriv(t, s, z) returns {s_dot, z_dot}.
template <class Scalar>
struct Rate {
  Scalar s_dot;
  Scalar z_dot;
};

template <class Scalar, class Deriv>
RunSummary<Scalar> run_continuous(Deriv&& deriv, Scalar s0, Scalar z0, Scalar h, Scalar T,
                                  Scalar t_band, Scalar tol) {
  RunSummary<Scalar> r;
  Scalar s = s0;
  Scalar z = z0;
  const auto n = static_cast<std::size_t>(std::llround(T / h));
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar t = static_cast<Scalar>(k) * h;
    const Rate<Scalar> a = deriv(t, s, z);
    const Rate<Scalar> b = deriv(t + h / 2, s + h / 2 * a.s_dot, z + h / 2 * a.z_dot);
    const Rate<Scalar> c = deriv(t + h / 2, s + h / 2 * b.s_dot, z + h / 2 * b.z_dot);
    const Rate<Scalar> e = deriv(t + h, s + h * c.s_dot, z + h * c.z_dot);
    s += h / 6 * (a.s_dot + 2 * b.s_dot + 2 * c.s_dot + e.s_dot);
    z += h / 6 * (a.z_dot + 2 * b.z_dot + 2 * c.z_dot + e.z_dot);
    const Scalar t1 = t + h;
    if (!std::isfinite(s)) r.finite = false;
    if (t1 >= t_band && std::abs(s) > r.band) r.band = std::abs(s);
    if (std::abs(s) > tol) r.last_above_tol = t1;
    if (std::abs(z) > r.max_abs_z) r.max_abs_z = std::abs(z);
  }
  r.s_final = s;
  return r;
}

}  // namespace aug_test
