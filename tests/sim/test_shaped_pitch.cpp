// ShapedPitch (aug/sim/mission.hpp): the pitch reference shaper without the steps that change
// nothing gives the shaper's reference at every sample, to the bit.
#include <catch2/catch.hpp>
#include <cstring>

#include "aug/sim/mission.hpp"

namespace {
bool same_bits(const aug::control::PitchReference<double>& a,
               const aug::control::PitchReference<double>& b) {
  return std::memcmp(&a.theta_d, &b.theta_d, sizeof(double)) == 0 &&
         std::memcmp(&a.theta_d_dot, &b.theta_d_dot, sizeof(double)) == 0 &&
         std::memcmp(&a.theta_d_ddot, &b.theta_d_ddot, sizeof(double)) == 0;
}
}  // namespace

TEST_CASE("ShapedPitch gives the shaper's reference to the bit, rests and switches included",
          "[sim][mission][shaper]") {
  using Shaper = aug::control::PitchReferenceShaper<double>;
  const Shaper shaper = Shaper::create({}).value();
  Shaper plain = shaper;
  aug::sim::ShapedPitch shaped(shaper);
  plain.reset(-0.6);
  shaped.reset(-0.6);
  // Legs long enough to come to rest (bitwise) at each target, a target changed mid-way, a
  // return to a target it rested at, and a different sample time.
  const struct {
    double target, dt;
    int samples;
  } legs[] = {{-0.6, 1e-3, 2000},  {0.6, 1e-3, 150000}, {-0.61, 1e-3, 120000}, {-0.6, 1e-3, 5000},
              {-0.6, 2e-3, 80000}, {0.6, 1e-3, 150000}, {0.6, 0.25, 400}};
  long rest = 0;
  for (const auto& leg : legs) {
    for (int k = 0; k < leg.samples; ++k) {
      const aug::control::PitchReference<double> before = plain.reference();
      (void)plain.step(leg.target, leg.dt);
      shaped.step(leg.target, leg.dt);
      rest += same_bits(before, plain.reference());
      REQUIRE(same_bits(plain.reference(), shaped.reference()));
    }
  }
  CHECK(rest > 100000);  // the steps left out were exercised
}
