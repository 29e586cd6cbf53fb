// SPDX-License-Identifier: MIT
#pragma once
// Discrete algebraic Riccati equation (DARE) of the LQ regulator x[k+1] = A x[k] + B u[k],
// cost sum x' Q x + u' R u (docs/autopilot-rate.md):
//   P = A' P A - A' P B (R + B' P B)^-1 B' P A + Q,   K = (R + B' P B)^-1 B' P A,  u = -K x.
// Solved by the structured doubling algorithm (Chu, Fan and Lin 2005): with G = B R^-1 B',
//   W = I + G_k H_k,  A_k+1 = A_k W^-1 A_k,  G_k+1 = G_k + A_k W^-1 G_k A_k',
//   H_k+1 = H_k + A_k' H_k W^-1 A_k,
// from A_0 = A, G_0 = G, H_0 = Q; H_k -> P quadratically (the k-th step adds the horizon's
// next 2^k samples) when (A, B) is stabilisable and (A, Q) detectable. Otherwise it diverges or
// stalls and the solver says so. The result is checked: a finite, symmetric P whose closed loop
// A - B K lies strictly inside the unit circle. Design-time code (Eigen's eigenvalue solver is
// used for the check); fixed sizes, float or double.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "aug/core/result.hpp"

namespace aug::control {

template <class Scalar, int N, int M>
struct RiccatiSolution {
  Eigen::Matrix<Scalar, N, N> P = Eigen::Matrix<Scalar, N, N>::Zero();  ///< cost-to-go matrix
  Eigen::Matrix<Scalar, M, N> K = Eigen::Matrix<Scalar, M, N>::Zero();  ///< u = -K x
  Scalar spectral_radius{};  ///< max |eig(A - B K)| (< 1)
  Scalar residual{};         ///< ||P - (A'PA - A'PB K + Q)||_1 / ||P||_1
  int iterations = 0;        ///< doubling steps taken
};

struct RiccatiOptions {
  int max_iterations = 64;  ///< doubling steps; 2^64 samples of horizon is ample
  /// Stop when the step's change of H is below tol ||H||_1; 0: 16 N epsilon of the Scalar.
  double tol = 0.0;
};

namespace detail {
template <class Scalar, int R, int C>
Scalar norm1(const Eigen::Matrix<Scalar, R, C>& X) noexcept {
  return X.cwiseAbs().colwise().sum().maxCoeff();
}
}  // namespace detail

/// Solves the DARE for (A, B, Q, R). Refuses: non-finite inputs; Q not symmetric (Q must be
/// positive semi-definite); R not symmetric positive definite; a singular I + G H during the
/// iteration; no convergence (named: (A, B) not stabilisable or (A, Q) not detectable, e.g. an
/// unstable mode the input cannot reach); a closed loop not strictly inside the unit circle.
template <class Scalar, int N, int M>
Result<RiccatiSolution<Scalar, N, M>> solve_discrete_riccati(
    const Eigen::Matrix<Scalar, N, N>& A, const Eigen::Matrix<Scalar, N, M>& B,
    const Eigen::Matrix<Scalar, N, N>& Q, const Eigen::Matrix<Scalar, M, M>& R,
    const RiccatiOptions& opt = {}) noexcept {
  using MatN = Eigen::Matrix<Scalar, N, N>;
  using std::abs;
  constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
  if (!A.allFinite()) return Error{"A", "must be finite", 0.0};
  if (!B.allFinite()) return Error{"B", "must be finite", 0.0};
  if (!Q.allFinite()) return Error{"Q", "must be finite", 0.0};
  if (!R.allFinite()) return Error{"R", "must be finite", 0.0};
  const Scalar q_asym = detail::norm1(MatN(Q - Q.transpose()));
  if (q_asym > Scalar(16) * eps * detail::norm1(Q))
    return Error{"Q", "must be symmetric (positive semi-definite)", static_cast<double>(q_asym)};
  const Eigen::LLT<Eigen::Matrix<Scalar, M, M>> r_llt(R);
  if (r_llt.info() != Eigen::Success || !(R - R.transpose()).isZero())
    return Error{"R", "must be symmetric positive definite", static_cast<double>(R(0, 0))};
  if (!(opt.max_iterations >= 1))
    return Error{"max_iterations", "must be >= 1", static_cast<double>(opt.max_iterations)};
  const Scalar tol = opt.tol > 0.0 ? static_cast<Scalar>(opt.tol) : Scalar(16) * Scalar(N) * eps;

  MatN Ak = A, H = Q;
  MatN G = B * r_llt.solve(B.transpose());
  G = (Scalar(0.5) * (G + G.transpose())).eval();
  RiccatiSolution<Scalar, N, M> sol;
  bool converged = false;
  for (int k = 1; k <= opt.max_iterations && !converged; ++k) {
    const Eigen::PartialPivLU<MatN> W(MatN(MatN::Identity() + G * H));
    // A singular W means -1 is an eigenvalue of G H: the pencil has no stable deflating subspace.
    if (!(abs(W.determinant()) > eps))
      return Error{"A", "Riccati iteration broke down (I + G H singular)", static_cast<double>(k)};
    const MatN WA = W.solve(Ak), WG = W.solve(G);
    const MatN dH = Ak.transpose() * H * WA;
    MatN Gn = G + Ak * WG * Ak.transpose();
    MatN Hn = H + dH;
    Ak = (Ak * WA).eval();
    G = Scalar(0.5) * (Gn + Gn.transpose());
    H = Scalar(0.5) * (Hn + Hn.transpose());
    sol.iterations = k;
    if (!H.allFinite() || !G.allFinite() || !Ak.allFinite())
      return Error{"A",
                   "Riccati iteration diverged: (A, B) not stabilisable or (A, Q) not detectable",
                   static_cast<double>(k)};
    // The next increment is of order ||A_k||^2 ||H||: converged once either is negligible.
    converged = detail::norm1(dH) <= tol * detail::norm1(H) || detail::norm1(Ak) <= eps;
  }
  if (!converged)
    return Error{"A",
                 "Riccati iteration did not converge: (A, B) not stabilisable or (A, Q) not "
                 "detectable (or a closed-loop pole on the unit circle)",
                 static_cast<double>(sol.iterations), true,
                 static_cast<double>(opt.max_iterations)};
  sol.P = H;
  const Eigen::Matrix<Scalar, M, M> S = R + B.transpose() * H * B;
  sol.K = S.ldlt().solve(B.transpose() * H * A);
  const MatN Acl = A - B * sol.K;
  const MatN rhs = A.transpose() * H * Acl + Q;  // A'PA - A'PB K + Q
  const Scalar pn = detail::norm1(H);
  sol.residual = pn > Scalar(0) ? detail::norm1(MatN(H - rhs)) / pn : detail::norm1(MatN(H - rhs));
  if (!sol.K.allFinite()) return Error{"R", "R + B' P B is singular", 0.0};
  const Eigen::EigenSolver<MatN> es(Acl, false);
  if (es.info() != Eigen::Success) return Error{"A", "closed-loop eigenvalues not found", 0.0};
  sol.spectral_radius = es.eigenvalues().cwiseAbs().maxCoeff();
  if (!(sol.spectral_radius < Scalar(1)))
    return Error{"A",
                 "closed loop A - B K not inside the unit circle: (A, B) not stabilisable or "
                 "(A, Q) not detectable",
                 static_cast<double>(sol.spectral_radius), true, 1.0};
  return sol;
}

}  // namespace aug::control
