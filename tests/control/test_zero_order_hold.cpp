// SPDX-License-Identifier: MIT
// Zero-order-hold discretisation and the Pade matrix exponential (aug/model/zero_order_hold.hpp):
// analytic cases, and values computed once with scipy 1.10.1 (scipy.signal.cont2discrete,
// method "zoh") written in below.

#include <catch2/catch.hpp>
#include <cmath>

#include "aug/model/zero_order_hold.hpp"

using namespace aug;

// Own namespace: the executable is a unity build (tests/control/CMakeLists.txt).
namespace test_zero_order_hold {

namespace {
template <class S, int R, int C>
double max_abs_diff(const Eigen::Matrix<S, R, C>& a, const Eigen::Matrix<double, R, C>& b) {
  return (a.template cast<double>() - b).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("zero-order hold of a scalar system", "[zoh]") {
  const double a = -0.7, b = 2.0, T = 1.3;
  const auto d = zero_order_hold<double, 1, 1>(Eigen::Matrix<double, 1, 1>(a),
                                               Eigen::Matrix<double, 1, 1>(b), T);
  REQUIRE(d.ok());
  CHECK(d.value().Ad(0, 0) == Approx(std::exp(a * T)).epsilon(1e-14));
  CHECK(d.value().Bd(0, 0) == Approx((std::exp(a * T) - 1) / a * b).epsilon(1e-14));
  // a = 0: an integrator, Bd = b T.
  const auto i = zero_order_hold<double, 1, 1>(Eigen::Matrix<double, 1, 1>(0.0),
                                               Eigen::Matrix<double, 1, 1>(b), T);
  REQUIRE(i.ok());
  CHECK(i.value().Ad(0, 0) == 1.0);
  CHECK(i.value().Bd(0, 0) == Approx(b * T).epsilon(1e-15));
}

TEST_CASE("zero-order hold of a double integrator", "[zoh]") {
  Eigen::Matrix2d A;
  A << 0, 1, 0, 0;
  const Eigen::Vector2d B(0, 1);
  for (const double T : {0.25, 3.0, 40.0}) {
    const auto d = zero_order_hold<double, 2, 1>(A, B, T);
    REQUIRE(d.ok());
    Eigen::Matrix2d Ad;
    Ad << 1, T, 0, 1;
    CHECK(max_abs_diff(d.value().Ad, Ad) <= 1e-14 * T);
    CHECK(d.value().Bd[0] == Approx(T * T / 2).epsilon(1e-14));
    CHECK(d.value().Bd[1] == Approx(T).epsilon(1e-14));
  }
}

TEST_CASE("zero-order hold of a rotation (scaling and squaring)", "[zoh]") {
  const double w = 2.0, T = 5.0;  // ||A T||_1 = 10: 5 squarings
  Eigen::Matrix2d A;
  A << 0, w, -w, 0;
  const Eigen::Vector2d B(0, 1);
  const auto d = zero_order_hold<double, 2, 1>(A, B, T);
  REQUIRE(d.ok());
  const double c = std::cos(w * T), s = std::sin(w * T);
  Eigen::Matrix2d Ad;
  Ad << c, s, -s, c;
  CHECK(max_abs_diff(d.value().Ad, Ad) <= 1e-13);
  CHECK(d.value().Bd[0] == Approx((1 - c) / w).epsilon(1e-13));
  CHECK(d.value().Bd[1] == Approx(s / w).epsilon(1e-12));
  // Orthogonal to rounding: the exponential of a skew matrix.
  CHECK((d.value().Ad.transpose() * d.value().Ad - Eigen::Matrix2d::Identity()).norm() < 1e-13);
}

TEST_CASE("zero-order hold agrees with scipy's cont2discrete", "[zoh]") {
  SECTION("2 states, 1 input, T = 0.7") {
    Eigen::Matrix2d A, Ad;
    A << -0.5, 2.0, -1.0, -0.3;
    const Eigen::Vector2d B(0.1, 1.0);
    Ad << 0.3715706514708772, 0.8943306036489037, -0.4471653018244518, 0.4610037118357675;
    const Eigen::Vector2d Bd(0.4269671330486316, 0.5224856176601536);
    const auto d = zero_order_hold<double, 2, 1>(A, B, 0.7);
    REQUIRE(d.ok());
    CHECK(max_abs_diff(d.value().Ad, Ad) < 1e-14);
    CHECK(max_abs_diff(d.value().Bd, Bd) < 1e-14);
    // float: to its own precision.
    const auto f = zero_order_hold<float, 2, 1>(A.cast<float>(), B.cast<float>(), 0.7f);
    REQUIRE(f.ok());
    CHECK(max_abs_diff(f.value().Ad, Ad) < 2e-6);
    CHECK(max_abs_diff(f.value().Bd, Bd) < 2e-6);
  }
  SECTION("3 states, 2 inputs, T = 2.5") {
    Eigen::Matrix3d A, Ad;
    A << 0, 1, 0, 0, 0, 1, -2, -3, -4;
    Eigen::Matrix<double, 3, 2> B, Bd;
    B << 0, 1, 0, 0, 1, 0.5;
    Ad << 0.26461385245346514, 0.7145604229634696, 0.19382394784034285, -0.38764789568068586,
        -0.3168579910675638, -0.06073536839790185, 0.12147073679580372, -0.2054417904869802,
        -0.0739165174759564;
    Bd << 0.36769307377326743, 2.001486181169906, 0.1938239478403429, -0.6384741736263637,
        -0.060735368397901834, -0.4180155798796367;
    const auto d = zero_order_hold<double, 3, 2>(A, B, 2.5);
    REQUIRE(d.ok());
    CHECK(max_abs_diff(d.value().Ad, Ad) < 1e-14);
    CHECK(max_abs_diff(d.value().Bd, Bd) < 1e-14);
    const auto f = zero_order_hold<float, 3, 2>(A.cast<float>(), B.cast<float>(), 2.5f);
    REQUIRE(f.ok());
    CHECK(max_abs_diff(f.value().Ad, Ad) < 1e-5);
    CHECK(max_abs_diff(f.value().Bd, Bd) < 1e-5);
  }
}

TEST_CASE("zero-order hold and the exponential refuse bad input", "[zoh]") {
  const Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d B(0, 1);
  for (const double T : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    const auto d = zero_order_hold<double, 2, 1>(A, B, T);
    REQUIRE_FALSE(d.ok());
    CHECK(std::string(d.error().field) == "T");
  }
  Eigen::Matrix2d bad = A;
  bad(0, 1) = std::nan("");
  CHECK(std::string(zero_order_hold<double, 2, 1>(bad, B, 1.0).error().field) == "A");
  const auto huge = matrix_exponential<double, 2>(Eigen::Matrix2d::Constant(1e30));
  REQUIRE_FALSE(huge.ok());
  CHECK(huge.error().has_limit);
  // exp(1000) overflows a double: refused, not returned as infinity.
  const auto over = matrix_exponential<double, 2>(Eigen::Matrix2d::Identity() * 1000.0);
  CHECK_FALSE(over.ok());
}

}  // namespace test_zero_order_hold
