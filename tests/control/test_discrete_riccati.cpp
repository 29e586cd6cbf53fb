// SPDX-License-Identifier: MIT
// The discrete Riccati solver (aug/control/discrete_riccati.hpp): residual, closed loop inside the
// unit circle, values computed once with scipy 1.10.1 (scipy.linalg.solve_discrete_are, K =
// (R + B'PB)^-1 B'PA) written in below, and the refused cases.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "aug/control/discrete_riccati.hpp"

using namespace aug;
using namespace aug::control;

// Own namespace: the executable is a unity build (tests/control/CMakeLists.txt).
namespace test_discrete_riccati {

namespace {
template <class S, int R, int C>
double rel_diff(const Eigen::Matrix<S, R, C>& a, const Eigen::Matrix<double, R, C>& b) {
  return (a.template cast<double>() - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("DARE: a sampled double integrator (scipy values)", "[dare]") {
  Eigen::Matrix2d A, Q, P;
  A << 1, 0.1, 0, 1;
  const Eigen::Vector2d B(0.005, 0.1);
  Q << 1, 0, 0, 0.1;
  const Eigen::Matrix<double, 1, 1> R(0.5);
  P << 12.816927667160032, 7.072835357902672, 7.072835357902672, 8.761560150502037;
  const Eigen::RowVector2d K(1.2963977949089387, 1.6615836765213845);
  const auto s = solve_discrete_riccati<double, 2, 1>(A, B, Q, R);
  REQUIRE(s.ok());
  CHECK(rel_diff(s.value().P, P) < 1e-12);
  CHECK(rel_diff(s.value().K, K) < 1e-12);
  CHECK(s.value().residual < 1e-13);
  CHECK(s.value().spectral_radius == Approx(0.9166916718954122).epsilon(1e-10));
  CHECK(s.value().iterations <= 12);  // quadratic convergence
  // float: to its own precision.
  const auto f = solve_discrete_riccati<float, 2, 1>(A.cast<float>(), B.cast<float>(),
                                                     Q.cast<float>(), R.cast<float>());
  REQUIRE(f.ok());
  CHECK(rel_diff(f.value().P, P) < 1e-4);
  CHECK(rel_diff(f.value().K, K) < 1e-4);
  CHECK(f.value().spectral_radius < 1.0f);
}

TEST_CASE("DARE: an unstable plant with two inputs (scipy values)", "[dare]") {
  Eigen::Matrix3d A, P;
  A << 1.2, 0.3, 0, 0, 0.9, 0.5, 0.1, 0, 1.05;
  Eigen::Matrix<double, 3, 2> B;
  B << 0, 1, 1, 0, 0.5, 0.2;
  const Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  const Eigen::Matrix2d R = Eigen::Vector2d(1, 2).asDiagonal();
  P << 2.6284188881165993, 0.6048886861732975, -0.18128341505414047, 0.6048886861732975,
      2.235976733325109, -0.7904878778051772, -0.18128341505414047, -0.7904878778051772,
      3.3602922497662027;
  Eigen::Matrix<double, 2, 3> K;
  K << 0.07531858920585169, 0.5141743158934411, 0.5483083022513097, 0.6625432974694228,
      0.1756512728819652, 0.07657948008664853;
  const auto s = solve_discrete_riccati<double, 3, 2>(A, B, Q, R);
  REQUIRE(s.ok());
  CHECK(rel_diff(s.value().P, P) < 1e-12);
  CHECK(rel_diff(s.value().K, K) < 1e-12);
  CHECK(s.value().residual < 1e-13);
  CHECK(s.value().spectral_radius == Approx(0.8000493083416529).epsilon(1e-10));
  // The closed loop, checked independently of the solver's own figure.
  const Eigen::Matrix3d Acl = A - B * s.value().K;
  CHECK(Eigen::EigenSolver<Eigen::Matrix3d>(Acl).eigenvalues().cwiseAbs().maxCoeff() < 1.0);
}

TEST_CASE("DARE: a singular Q that still detects the unstable mode (scipy values)", "[dare]") {
  Eigen::Matrix2d A, Q, P;
  A << 1.1, 1, 0, 0.8;
  const Eigen::Vector2d B(0, 1);
  Q << 1, 0, 0, 0;
  const Eigen::Matrix<double, 1, 1> R(1.0);
  P << 3.024984245732111, 2.347505094769965, 2.347505094769965, 3.0776991263167033;
  const Eigen::RowVector2d K(0.6332629074032387, 1.1795044820209166);
  const auto s = solve_discrete_riccati<double, 2, 1>(A, B, Q, R);
  REQUIRE(s.ok());
  CHECK(rel_diff(s.value().P, P) < 1e-12);
  CHECK(rel_diff(s.value().K, K) < 1e-12);
  CHECK(s.value().spectral_radius == Approx(0.46455137194957274).epsilon(1e-10));
}

TEST_CASE("DARE: refused cases name the reason", "[dare]") {
  const Eigen::Matrix<double, 1, 1> R(1.0);
  SECTION("an unstable mode the input cannot reach: not stabilisable") {
    const Eigen::Matrix2d A = Eigen::Vector2d(2.0, 0.5).asDiagonal();
    const Eigen::Vector2d B(0, 1);
    const auto s = solve_discrete_riccati<double, 2, 1>(A, B, Eigen::Matrix2d::Identity(), R);
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.error().field) == "A");
    CHECK(std::string(s.error().reason).find("not stabilisable") != std::string::npos);
  }
  SECTION("a mode on the unit circle that Q does not see: no stabilising solution") {
    const Eigen::Matrix2d A = Eigen::Vector2d(1.0, 0.5).asDiagonal();
    const Eigen::Vector2d B(1, 1);
    const Eigen::Matrix2d Q = Eigen::Vector2d(0.0, 1.0).asDiagonal();
    const auto s = solve_discrete_riccati<double, 2, 1>(A, B, Q, R);
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.error().reason).find("not detectable") != std::string::npos);
  }
  SECTION("R not positive definite, Q not symmetric, non-finite input") {
    const Eigen::Matrix2d A = Eigen::Matrix2d::Identity() * 0.5;
    const Eigen::Vector2d B(0, 1);
    const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
    CHECK(
        std::string(solve_discrete_riccati<double, 2, 1>(A, B, Q, Eigen::Matrix<double, 1, 1>(0.0))
                        .error()
                        .field) == "R");
    Eigen::Matrix2d Qa = Q;
    Qa(0, 1) = 0.3;
    CHECK(std::string(solve_discrete_riccati<double, 2, 1>(A, B, Qa, R).error().field) == "Q");
    Eigen::Matrix2d An = A;
    An(1, 1) = std::nan("");
    CHECK(std::string(solve_discrete_riccati<double, 2, 1>(An, B, Q, R).error().field) == "A");
  }
}

}  // namespace test_discrete_riccati
