// SPDX-License-Identifier: MIT
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "aug/model/linearize.hpp"

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix4d& J) {
  const Eigen::Vector4cd ev = J.eigenvalues();
  std::vector<std::complex<double>> v(ev.data(), ev.data() + 4);
  std::sort(v.begin(), v.end(), [](auto a, auto b) { return a.real() < b.real(); });
  return v;
}
}  // namespace

TEST_CASE("numerical_jacobian is exact for a linear map", "[model][linearize]") {
  Eigen::Matrix3d A;
  A << 1, 2, 3, -4, 5, 6, 7, -8, 9;
  const auto J = aug::numerical_jacobian<3>(
      [&](const Eigen::Vector3d& x) { return (A * x).eval(); }, Eigen::Vector3d(0.3, -1, 2));
  CHECK((J - A).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("locked-mass linearisation has the eigenvalues quoted in the doc", "[model][linearize]") {
  const aug::GliderModel<double> m;
  for (double xi_deg : {-25.0, 25.0}) {
    const auto x0 = aug::compute_trim(m.parameters(), xi_deg * kDeg, 0.3).value().state();
    const auto ev = sorted_eigenvalues(aug::locked_mass_jacobian(m, x0));
    INFO("xi = " << xi_deg << " deg");
    for (const auto& e : ev)
      CHECK(std::abs(e.imag()) < 1e-9);
    CHECK(ev[0].real() == Approx(-4.03).margin(0.01));
    CHECK(ev[1].real() == Approx(-0.378).margin(0.001));
    CHECK(ev[2].real() == Approx(-0.087).margin(0.001));
    CHECK(ev[3].real() == Approx(-0.025).margin(0.0005));
  }
}

TEST_CASE("the pitch law's zero dynamics: a 14.7 rad/s mode, unstable on the dive",
          "[model][linearize]") {
  const aug::GliderModel<double> m;
  struct Case {
    double xi_deg, real_part;
  };
  for (const Case c : {Case{-25.0, +0.078}, Case{25.0, -0.082}}) {
    const auto x0 = aug::compute_trim(m.parameters(), c.xi_deg * kDeg, 0.3).value().state();
    const auto ev = sorted_eigenvalues(aug::pitch_zero_dynamics_jacobian(m, x0));
    INFO("xi = " << c.xi_deg << " deg");
    // The oscillatory pair is the one with the largest |imag|.
    const auto pair = *std::max_element(ev.begin(), ev.end(), [](auto a, auto b) {
      return std::abs(a.imag()) < std::abs(b.imag());
    });
    CHECK(std::abs(pair.imag()) == Approx(14.7).margin(0.05));
    CHECK(pair.real() == Approx(c.real_part).margin(0.005));
  }
}
