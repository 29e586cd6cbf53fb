// SPDX-License-Identifier: MIT
#pragma once
// The cascade's minimum-phase condition (docs/cascade.md "The condition on k_xi"). The sliding
// outer loop acts on s1_bar = s1 - xi with v; the compensation makes v -> s1_bar of relative
// degree one (high-frequency gain 1), and a super-twisting loop on it also needs that transfer
// minimum phase. xi is a filtered copy of -v (D (r_p1 - r_c) = q - v), so k_xi moves the zeros:
// past an edge a zero pair crosses into the right half-plane and the outer loop's limit cycle
// returns. Linearised at a trim, with the controller's model equal to the plant, the command
// filter in its linear range and the inner loop sliding (s_r = 0, so r_p1_dot = r_ref_dot -
// c_r (r_p1 - r_ref) and w1 its nominal u_eq), the closed loop has the states
//   z = [theta, omega2, v1, v3, r_p1, r_ref, r_ref_dot, xi],  input v,  output s1_bar,
// and, as C B = 1, its zeros are the eigenvalues of (I - B C) A on the kernel of C.
// Design-time code (double, not for an MCU's update path).

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <complex>

#include "aug/control/cascade_params.hpp"
#include "aug/model/linearize.hpp"
#include "aug/model/pitch_sensitivity.hpp"

namespace aug::control {

constexpr int kCascadeZeroStates = 8;

struct CascadeZeros {
  Eigen::Matrix<std::complex<double>, kCascadeZeroStates - 1, 1> zeros;
  double high_frequency_gain = 0;  ///< C B (1 by construction)
  double max_real = 0;             ///< the rightmost zero's real part [1/s]
};

namespace detail {
// The closed loop's derivative at z for the outer output v (the reference held at the trim).
inline Eigen::Matrix<double, kCascadeZeroStates, 1> cascade_linear_rhs(
    const CascadeParams<double>& p, const GliderModel<double>& m, const Trim<double>& trim,
    const Eigen::Matrix<double, kCascadeZeroStates, 1>& z, double v) {
  GliderState<double> x = trim.state();
  x[state::theta] = z[0];
  x[state::omega2] = z[1];
  x[state::v1] = z[2];
  x[state::v3] = z[3];
  x[state::r_p1] = z[4];
  const double r_ref = z[5], r_ref_dot = z[6], xi = z[7];
  x[state::r_p1_dot] = r_ref_dot - p.c_r * (z[4] - r_ref);
  const PitchSensitivity<double> ps = pitch_sensitivity(m, x, GliderModel<double>::flow(x));
  const double q = ps.omega2_dot + p.c1 * x[state::omega2];
  const double r_c = x[state::r_p1] + (v - q) / ps.D;
  const double w = p.filter.omega_f;
  const double a_f = w * w * (r_c - r_ref) - 2 * p.filter.zeta * w * r_ref_dot;
  const double u_eq = a_f - p.c_r * (x[state::r_p1_dot] - r_ref_dot);
  const GliderState<double> dx = m.derivative(0, x, GliderInput<double>(u_eq, 0.0));
  Eigen::Matrix<double, kCascadeZeroStates, 1> d;
  d << dx[state::theta], dx[state::omega2], dx[state::v1], dx[state::v3], x[state::r_p1_dot],
      r_ref_dot, a_f, -p.k_xi * xi + ps.D * (x[state::r_p1] - r_c) - ps.g1 * u_eq;
  return d;
}
}  // namespace detail

/// The zeros of v -> s1_bar for the cascade p (its model p.nominal) at `trim`.
inline CascadeZeros cascade_zeros(const CascadeParams<double>& p, const Trim<double>& trim) {
  constexpr int n = kCascadeZeroStates;
  using Vec = Eigen::Matrix<double, n, 1>;
  using Mat = Eigen::Matrix<double, n, n>;
  const GliderModel<double> m(p.nominal);
  Vec z0;
  z0 << trim.theta, 0, trim.v1, trim.v3, trim.r_p1, trim.r_p1, 0, 0;
  const Mat A = numerical_jacobian<n>(
      [&](const Vec& z) { return detail::cascade_linear_rhs(p, m, trim, z, 0.0); }, z0);
  const double h = 1e-6;
  const Vec B = (detail::cascade_linear_rhs(p, m, trim, z0, h) -
                 detail::cascade_linear_rhs(p, m, trim, z0, -h)) /
                (2 * h);
  Eigen::Matrix<double, 1, n> C = Eigen::Matrix<double, 1, n>::Zero();
  C << p.c1, 1, 0, 0, 0, 0, 0, -1;
  CascadeZeros out;
  out.high_frequency_gain = C.dot(B);
  // (I - B C / (C B)) A maps into ker C; on an orthonormal basis N of ker C its eigenvalues are
  // the zeros.
  const Mat M = (Mat::Identity() - B * C / out.high_frequency_gain) * A;
  const Eigen::HouseholderQR<Vec> qr(C.transpose());
  const Mat Q = qr.householderQ();
  const Eigen::Matrix<double, n, n - 1> N = Q.rightCols<n - 1>();
  const Eigen::Matrix<double, n - 1, n - 1> Z = N.transpose() * M * N;
  const Eigen::EigenSolver<Eigen::Matrix<double, n - 1, n - 1>> es(Z, false);
  out.zeros = es.eigenvalues();
  out.max_real = out.zeros.real().maxCoeff();
  return out;
}

/// The smallest k_xi in (0, k_max] at which a zero of v -> s1_bar reaches the imaginary axis
/// (to 1e-3 relative), or 0 when none does up to k_max.
inline double cascade_k_xi_edge(CascadeParams<double> p, const Trim<double>& trim,
                                double k_max = 1000) {
  double lo = 0.1, hi = lo;
  p.k_xi = lo;
  if (cascade_zeros(p, trim).max_real >= 0) return lo;
  while (true) {
    hi = lo * 1.5;
    if (hi > k_max) return 0;
    p.k_xi = hi;
    if (cascade_zeros(p, trim).max_real >= 0) break;
    lo = hi;
  }
  while (hi - lo > 1e-3 * hi) {
    const double mid = 0.5 * (lo + hi);
    p.k_xi = mid;
    (cascade_zeros(p, trim).max_real >= 0 ? hi : lo) = mid;
  }
  return hi;
}

/// Ok when v -> s1_bar is minimum phase at `trim`; otherwise an error on k_xi whose limit is the
/// edge at this trim.
inline Status check_minimum_phase(const CascadeParams<double>& p, const Trim<double>& trim) {
  if (cascade_zeros(p, trim).max_real < 0) return Ok{};
  return Error{"k_xi",
               "puts a zero of v -> s1_bar in the right half-plane at this trim: the outer loop's "
               "limit cycle returns (docs/cascade.md); keep k_xi below the edge",
               p.k_xi, true, cascade_k_xi_edge(p, trim)};
}

}  // namespace aug::control
