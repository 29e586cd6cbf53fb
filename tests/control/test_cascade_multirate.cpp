// SPDX-License-Identifier: MIT
// Multi-rate cascade (docs/cascade.md "Multi-rate"): the outer pitch loop, the buoyancy loop and
// xi run at every N-th update and hold r_c, u_b and xi in between; the command filter and the
// inner mass loop run at every update; N = 1 is the single-rate controller, bit for bit.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"
#include "glider_rk4.hpp"

using namespace aug;
using namespace aug::control;

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

struct Sample {
  double r_c, u_b, xi, w1, r_ref;
};

// The paper's manoeuvre (-25 deg dive to +25 deg climb), `n` updates of 1 ms, RK4 plant.
std::vector<Sample> fly(const CascadeParams<double>& p, long n) {
  GliderModel<double> plant;
  auto c = CascadeController<double>::create(p).value();
  const auto from = compute_trim(GliderParameters<double>{}, -25 * deg, 0.3).value();
  const auto to = compute_trim(GliderParameters<double>{}, 25 * deg, 0.3).value();
  GliderReference<double> ref;
  ref.pitch.theta_d = to.theta;
  ref.buoyancy.m_b_d = to.m_b;
  GliderState<double> x = from.state();
  std::vector<Sample> out;
  const double dt = 1e-3;
  for (long k = 0; k < n; ++k) {
    const ControlSample<double> cs = c.update(x, ref, dt);
    REQUIRE_FALSE(cs.held);
    out.push_back({c.mass_command(), cs.u[input::u_b], c.compensation(), cs.u[input::w1],
                   c.mass_reference().r});
    x = aug::test::rk4_step(plant, x, cs.u, dt);
  }
  return out;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_CASE("multi-rate cascade: r_c, u_b and xi change only at outer samples",
          "[control][cascade][multirate]") {
  const int N = 50;
  auto p = designed_cascade<double>(Algorithm::generalized);
  p.outer_decimation = N;
  const auto s = fly(p, 2000);
  int r_c_changes = 0, w1_changes = 0, r_ref_changes = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const bool outer = k % N == 0;
    INFO("update " << k);
    if (!outer) {
      CHECK(s[k].r_c == s[k - 1].r_c);
      CHECK(s[k].u_b == s[k - 1].u_b);
    } else {
      r_c_changes += s[k].r_c != s[k - 1].r_c;
    }
    // xi advances at the last update of each interval (used from the next outer sample on).
    if (k % N != N - 1) CHECK(s[k].xi == s[k - 1].xi);
    // The filter and the inner loop run at every update.
    w1_changes += s[k].w1 != s[k - 1].w1;
    r_ref_changes += s[k].r_ref != s[k - 1].r_ref;
  }
  CHECK(r_c_changes >= 3);  // (at the rail during the big step the command stays there)
  CHECK(w1_changes > int(s.size()) - 10);
  CHECK(r_ref_changes > int(s.size()) - 10);
}

TEST_CASE("multi-rate cascade: N = 1 is the single-rate controller, bit for bit",
          "[control][cascade][multirate]") {
  // After 3 s: r_c, w1, u_b, xi of a single-rate controller without the multi-rate code (g++ -O2;
  // the stored reference metrics of every shipped scenario are reproduced byte for byte with
  // N = 1). Checked to 1e-12 here, since other flags may contract differently.
  const double before[2][4] = {
      {-0x1.70a3d70a3d70ap-4, 0x1.caf62ccc21db3p-7, -0x1.999999999999ap-6, -0x1.110f00ce613a9p-9},
      {-0x1.70a3d70a3d70ap-4, -0x1.16122d5db8fecp-9, -0x1.999999999999ap-6, -0x1.110f9b8956d6fp-9}};
  int i = 0;
  for (const auto kind : {Algorithm::stw, Algorithm::generalized}) {
    const auto base = designed_cascade<double>(kind);
    CHECK(base.outer_decimation == 1);
    auto p1 = base;
    p1.outer_decimation = 1;
    auto p2 = base;
    p2.outer_decimation = 2;
    const auto a = fly(base, 3000), b = fly(p1, 3000), c = fly(p2, 3000);
    bool equal = true, differs = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
      equal = equal && same_bits(a[k].r_c, b[k].r_c) && same_bits(a[k].w1, b[k].w1) &&
              same_bits(a[k].u_b, b[k].u_b) && same_bits(a[k].xi, b[k].xi);
      differs = differs || a[k].w1 != c[k].w1;
    }
    CHECK(equal);
    CHECK(differs);  // N = 2 is a different controller
    const Sample& last = b.back();
    CHECK(last.r_c == Approx(before[i][0]).epsilon(1e-12));
    CHECK(last.w1 == Approx(before[i][1]).epsilon(1e-12));
    CHECK(last.u_b == Approx(before[i][2]).epsilon(1e-12));
    // xi integrates D (r_p1 - r_c): the stored xi has D as a 1 mm central difference, whose
    // truncation error is 6.5e-7 relative; D in closed form moves xi by 7e-7 relative.
    CHECK(last.xi == Approx(before[i][3]).epsilon(2e-6));
    CHECK_FALSE(last.xi == Approx(before[i][3]).epsilon(1e-8));  // D in closed form is exact
    ++i;
  }
}

TEST_CASE("multi-rate cascade: the outer step is N dt", "[control][cascade][multirate]") {
  // The first outer sample integrates z1 over N dt: z1 after it is N times the single-rate one.
  const auto from = compute_trim(GliderParameters<double>{}, -25 * deg, 0.3).value();
  GliderReference<double> ref;
  ref.pitch.theta_d = from.theta + 1 * deg;  // small: the command stays off the rail
  ref.buoyancy.m_b_d = from.m_b;
  auto p = designed_cascade<double>(Algorithm::stw);
  auto c1 = CascadeController<double>::create(p).value();
  p.outer_decimation = 10;
  auto c10 = CascadeController<double>::create(p).value();
  (void)c1.update(from.state(), ref, 1e-3);
  const ControlSample<double> s10 = c10.update(from.state(), ref, 1e-3);
  CHECK_FALSE(s10.held);
  CHECK(c1.integrals()[0] != 0.0);
  CHECK(c10.integrals()[0] == Approx(10 * c1.integrals()[0]).epsilon(1e-12));
}

TEST_CASE("multi-rate cascade: outer_decimation must be >= 1", "[control][cascade][multirate]") {
  auto p = designed_cascade<double>(Algorithm::stw);
  p.outer_decimation = 0;
  const auto c = CascadeController<double>::create(p);
  REQUIRE_FALSE(c);
  CHECK(std::string(c.error().field) == "outer_decimation");
}
