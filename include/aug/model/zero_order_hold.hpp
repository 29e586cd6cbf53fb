// SPDX-License-Identifier: MIT
#pragma once
// Zero-order-hold discretisation of a continuous linear system x_dot = A x + B u at sample time T
// (docs/autopilot-rate.md): with u held over [kT, kT + T),
//   x[k+1] = Ad x[k] + Bd u[k],   [[Ad, Bd], [0, I]] = exp([[A, B], [0, 0]] T),
// so one matrix exponential of the augmented matrix gives both blocks (Van Loan 1978). The
// exponential is scaling and squaring with a diagonal (6, 6) Pade approximant (Golub and Van
// Loan, Algorithm 11.3.1): fixed sizes, no allocation, float or double.

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "aug/core/result.hpp"

namespace aug {

/// exp(M) for a fixed-size square matrix. M / 2^s has 1-norm <= 1/2, where the (6, 6) Pade
/// approximant's relative error bound is about 2e-17, then the result is squared s times. Refuses
/// a non-finite M or a 1-norm so large that the scaling would exceed 2^60.
template <class Scalar, int N>
Result<Eigen::Matrix<Scalar, N, N>> matrix_exponential(
    const Eigen::Matrix<Scalar, N, N>& M) noexcept {
  using Mat = Eigen::Matrix<Scalar, N, N>;
  static_assert(N != Eigen::Dynamic, "fixed sizes only");
  if (!M.allFinite()) return Error{"M", "matrix must be finite", 0.0};
  // 1-norm: the largest absolute column sum.
  const Scalar norm = M.cwiseAbs().colwise().sum().maxCoeff();
  int s = 0;
  if (norm > Scalar(0.5))
    s = static_cast<int>(std::ceil(std::log2(static_cast<double>(norm) / 0.5)));
  if (s > 60)
    return Error{"M", "1-norm too large for the exponential", static_cast<double>(norm), true,
                 0.5 * std::ldexp(1.0, 60)};
  const Mat X = M * static_cast<Scalar>(std::ldexp(1.0, -s));
  // Pade (q, q) coefficients c_k = (2q - k)! q! / ((2q)! k! (q - k)!), q = 6, by recurrence.
  constexpr int q = 6;
  Scalar c = Scalar(1);
  Mat Xk = Mat::Identity();
  Mat num = Mat::Identity(), den = Mat::Identity();
  for (int k = 1; k <= q; ++k) {
    c = c * Scalar(q - k + 1) / Scalar(k * (2 * q - k + 1));
    Xk = (Xk * X).eval();
    num += c * Xk;
    den += ((k % 2) ? -c : c) * Xk;  // den = num(-X)
  }
  Mat E = den.partialPivLu().solve(num);
  for (int i = 0; i < s; ++i)
    E = (E * E).eval();
  if (!E.allFinite()) return Error{"M", "exponential overflows", static_cast<double>(norm)};
  return E;
}

/// The sampled system x[k+1] = Ad x[k] + Bd u[k]: N states, M inputs, sample time T [s].
template <class Scalar, int N, int M>
struct DiscreteSystem {
  Eigen::Matrix<Scalar, N, N> Ad = Eigen::Matrix<Scalar, N, N>::Identity();
  Eigen::Matrix<Scalar, N, M> Bd = Eigen::Matrix<Scalar, N, M>::Zero();
  Scalar T{};  ///< sample time [s]
};

/// (Ad, Bd) of the zero-order hold at T > 0 (finite) from the blocks of exp([[A, B], [0, 0]] T).
template <class Scalar, int N, int M>
Result<DiscreteSystem<Scalar, N, M>> zero_order_hold(const Eigen::Matrix<Scalar, N, N>& A,
                                                     const Eigen::Matrix<Scalar, N, M>& B,
                                                     Scalar T) noexcept {
  if (!aug::detail::is_finite(T) || !(T > Scalar(0)))
    return Error{"T", "sample time must be positive and finite [s]", static_cast<double>(T)};
  if (!A.allFinite()) return Error{"A", "must be finite", 0.0};
  if (!B.allFinite()) return Error{"B", "must be finite", 0.0};
  Eigen::Matrix<Scalar, N + M, N + M> Z = Eigen::Matrix<Scalar, N + M, N + M>::Zero();
  Z.template topLeftCorner<N, N>() = A * T;
  Z.template topRightCorner<N, M>() = B * T;
  const auto E = matrix_exponential<Scalar, N + M>(Z);
  if (!E) return E.error();
  DiscreteSystem<Scalar, N, M> d;
  d.Ad = E.value().template topLeftCorner<N, N>();
  d.Bd = E.value().template topRightCorner<N, M>();
  d.T = T;
  return d;
}

}  // namespace aug
