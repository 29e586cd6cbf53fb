// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "aug/model/actuator_reach.hpp"

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

TEST_CASE("a trim is within reach when its mass and ballast are inside the range",
          "[model][actuator_reach]") {
  const aug::GliderParameters<double> p;
  const auto t = aug::compute_trim(p, -25 * kDeg, 0.3).value();
  aug::ActuatorReach<double> a;
  a.r_p1_max = std::abs(t.r_p1);  // the ends are inside
  a.m_b_min = t.m_b;
  a.m_b_max = t.m_b;
  CHECK(aug::within_reach(t, a));
  CHECK(aug::glide_within_reach(p, -25 * kDeg, 0.3, a));
  a.r_p1_max = 0.99 * std::abs(t.r_p1);
  CHECK_FALSE(aug::within_reach(t, a));
  a.r_p1_max = 1;
  a.m_b_max = 0.99 * t.m_b;
  CHECK_FALSE(aug::within_reach(t, a));
  // No trim (a level glide) is never within reach.
  CHECK_FALSE(aug::glide_within_reach(p, 0.0, 0.3, aug::ActuatorReach<double>{1, 0, 100}));
}

TEST_CASE("the reachable glide angles: a dive and a climb interval, nearest to the asked angle",
          "[model][actuator_reach]") {
  const aug::GliderParameters<double> p;
  const aug::ActuatorReach<double> a{0.09, 0, 2};
  const auto r = aug::reachable_glide_angles(p, 80 * kDeg, 0.3, a);
  REQUIRE(r.count == 2);
  CHECK_FALSE(r.truncated);
  const auto& dive = r.intervals[0];
  const auto& climb = r.intervals[1];
  CHECK(dive.lo < dive.hi);
  CHECK(dive.hi < 0);
  CHECK(climb.lo > 0);
  CHECK(climb.lo < climb.hi);
  // The ends and the inside are reachable; one grid step beyond is not.
  const double step = aug::ReachScan<double>::step;
  for (std::size_t k = 0; k < r.count; ++k) {
    const auto& i = r.intervals[k];
    CHECK(aug::glide_within_reach(p, i.lo, 0.3, a));
    CHECK(aug::glide_within_reach(p, i.hi, 0.3, a));
    CHECK(aug::glide_within_reach(p, 0.5 * (i.lo + i.hi), 0.3, a));
    CHECK_FALSE(aug::glide_within_reach(p, i.lo - step, 0.3, a));
    CHECK_FALSE(aug::glide_within_reach(p, i.hi + step, 0.3, a));
  }
  CHECK(r.nearest == climb.hi);  // 80 deg is beyond the steepest climb
  CHECK(aug::reachable_glide_angles(p, -80 * kDeg, 0.3, a).nearest == dive.lo);
}

TEST_CASE("no reachable glide angle: no interval and a NaN nearest", "[model][actuator_reach]") {
  const aug::GliderParameters<double> p;
  const auto r =
      aug::reachable_glide_angles(p, 20 * kDeg, 0.3, aug::ActuatorReach<double>{0, 5, 6});
  CHECK(r.count == 0);
  CHECK(std::isnan(r.nearest));
}

TEST_CASE("more intervals than the array holds are counted as truncated",
          "[model][actuator_reach]") {
  const aug::GliderParameters<double> p;
  const auto r = aug::reachable_glide_angles<double, 1>(p, 0.0, 0.3, {0.09, 0, 2});
  CHECK(r.count == 1);
  CHECK(r.truncated);
}
