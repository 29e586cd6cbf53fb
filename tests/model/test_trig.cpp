#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "aug/model/trig.hpp"

namespace {
// Distance in units in the last place between two finite doubles of the same sign.
std::int64_t ulps(double a, double b) {
  std::int64_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  if ((ia < 0) != (ib < 0)) return a == b ? 0 : std::numeric_limits<std::int64_t>::max();
  return ia > ib ? ia - ib : ib - ia;
}
}  // namespace

TEST_CASE("sincos: within 2 ulp of libm over the pitch range and beyond", "[model][trig]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> wide(-10.0, 10.0), expo(-12.0, 0.0);
  std::int64_t worst_s = 0, worst_c = 0;
  for (int k = 0; k < 200000; ++k) {
    const double x = k % 2 ? wide(rng) : (k % 4 ? 1 : -1) * std::pow(10.0, expo(rng));
    double s = 0, c = 0;
    aug::detail::sincos(x, s, c);
    // Near a zero of sin or cos the relative error of any libm grows; compare absolutely there.
    if (std::abs(std::sin(x)) > 1e-3)
      worst_s = std::max(worst_s, ulps(s, std::sin(x)));
    else
      CHECK(std::abs(s - std::sin(x)) < 1e-19 + 4e-16 * std::abs(x));
    if (std::abs(std::cos(x)) > 1e-3)
      worst_c = std::max(worst_c, ulps(c, std::cos(x)));
    else
      CHECK(std::abs(c - std::cos(x)) < 1e-18);
  }
  CHECK(worst_s <= 2);
  CHECK(worst_c <= 2);
  // Exact points, signs and the <cmath> fallbacks (large, infinite, NaN).
  double s = 1, c = 0;
  aug::detail::sincos(0.0, s, c);
  CHECK((s == 0 && c == 1));
  aug::detail::sincos(-0.0, s, c);
  CHECK((s == 0 && std::signbit(s) && c == 1));
  aug::detail::sincos(1e6, s, c);
  CHECK((s == std::sin(1e6) && c == std::cos(1e6)));
  aug::detail::sincos(std::numeric_limits<double>::infinity(), s, c);
  CHECK((std::isnan(s) && std::isnan(c)));
  float sf = 0, cf = 0;  // float: <cmath> itself
  aug::detail::sincos(0.5f, sf, cf);
  CHECK((sf == std::sin(0.5f) && cf == std::cos(0.5f)));
}

TEST_CASE("atan2: within 1 ulp of libm, every quadrant and edge", "[model][trig]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(-1.0, 1.0), expo(-10.0, 3.0), pos(1e-3, 10.0);
  std::int64_t worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double y = mant(rng) * std::pow(10.0, expo(rng));
    const double x = pos(rng) * (k % 8 == 0 ? -1 : 1);  // x < 0: the <cmath> path
    const double a = aug::detail::atan2(y, x), b = std::atan2(y, x);
    worst = std::max(worst, ulps(a, b));
  }
  CHECK(worst <= 1);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(aug::detail::atan2(0.0, 1.0) == 0.0);
  CHECK(aug::detail::atan2(1.0, 0.0) == std::atan2(1.0, 0.0));
  CHECK(aug::detail::atan2(-1.0, -1.0) == std::atan2(-1.0, -1.0));
  CHECK(aug::detail::atan2(1.0, 1e-300) == std::atan2(1.0, 1e-300));  // y / x overflows
  CHECK(aug::detail::atan2(inf, 1.0) == std::atan2(inf, 1.0));
  CHECK(std::isnan(aug::detail::atan2(std::nan(""), 1.0)));
  CHECK(aug::detail::atan2(1.0, 1.0) == Approx(std::atan(1.0)).epsilon(1e-16));
  CHECK(aug::detail::atan2(0.5f, 2.0f) == std::atan2(0.5f, 2.0f));
}
