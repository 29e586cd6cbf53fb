// SPDX-License-Identifier: MIT
// The command-filter compensation of the cascade (docs/cascade.md): no steady limit cycle on the
// glider model (nominal, matched disturbance, hydrodynamics x1.3), xi at a jammed mass, k_xi
// validation, float. Plant: GliderModel::derivative, RK4 with the command held over the sample.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/cascade_zeros.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"
#include "glider_rk4.hpp"

using namespace aug;
using namespace aug::control;

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

using aug::test::rk4_step;

Trim<double> trim(double xi_deg) {
  return compute_trim(GliderParameters<double>{}, xi_deg * deg, 0.3).value();
}

struct Tail {
  double travel_per_min = 0;  ///< moving-mass travel over the tail, per minute [m/min]
  double s1_band = 0;         ///< max |s1| over the tail [rad/s]
  double e1_max = 0;          ///< max |theta - theta_d| over the tail [rad]
  double r_max = 0;           ///< max |r_p1| over the whole run [m]
  double settle = 0;          ///< last time |e1| > 2 % of the step [s]
};

/// The paper's manoeuvre (-25 deg dive to +25 deg climb) with the designed cascade, 60 s,
/// Ts = 1 ms; optional delta1 = 5 theta sin(pi t) on w1, plant hydrodynamics x `hydro` at 30 s.
template <class S>
Tail manoeuvre(Algorithm kind, bool disturbance, double hydro) {
  const double T = 60, tail = 20, dt = 1e-3;
  GliderModel<double> plant;
  auto c = CascadeController<S>::create(designed_cascade<S>(kind)).value();
  const Trim<double> from = trim(-25), to = trim(25);
  GliderReference<S> ref;
  ref.pitch.theta_d = S(to.theta);
  ref.buoyancy.m_b_d = S(to.m_b);
  GliderState<double> x = from.state();
  Tail r;
  const long n = long(T / dt);
  for (long k = 0; k <= n; ++k) {
    const double t = double(k) * dt;
    if (k == n / 2 && hydro != 1.0)  // t = 30 s
      plant.set_hydrodynamics(GliderParameters<double>{}.hydro.scaled(hydro));
    const ControlSample<S> cs = c.update(x.cast<S>(), ref, S(dt));
    const double e1 = x[state::theta] - to.theta;
    if (std::abs(e1) > 0.02 * 50 * deg) r.settle = t;
    r.r_max = std::max(r.r_max, std::abs(x[state::r_p1]));
    if (t >= T - tail) {
      r.s1_band = std::max(r.s1_band, std::abs(double(cs.s1)));
      r.e1_max = std::max(r.e1_max, std::abs(e1));
    }
    GliderInput<double> u = cs.u.template cast<double>();
    if (disturbance) u[input::w1] += 5 * x[state::theta] * std::sin(3.14159265358979323846 * t);
    const double r_before = x[state::r_p1];
    x = rk4_step(plant, x, u, dt);
    if (t >= T - tail) r.travel_per_min += std::abs(x[state::r_p1] - r_before) * 60 / tail;
  }
  return r;
}

const char* name(Algorithm k) {
  return k == Algorithm::stw ? "STW" : "VGSTW";
}

}  // namespace

TEST_CASE("Compensated cascade: no limit cycle after settling (nominal, x1.3 hydrodynamics)",
          "[control][glider][cascade]") {
  for (const Algorithm kind : {Algorithm::stw, Algorithm::generalized}) {
    for (const double hydro : {1.0, 1.3}) {
      const Tail r = manoeuvre<double>(kind, false, hydro);
      INFO(name(kind) << " hydro x" << hydro << ": travel " << r.travel_per_min * 1e3
                      << " mm/min, s1 band " << r.s1_band << " rad/s, |e1| " << r.e1_max / deg
                      << " deg, settled at " << r.settle << " s");
      // The uncompensated cascade hunted at 0.83 Hz: 540-600 mm/min, s1 band 2.4e-3 rad/s.
      CHECK(r.travel_per_min <= 1e-3);
      CHECK(r.s1_band <= 1e-4);
      CHECK(r.e1_max <= 0.01 * deg);
      CHECK(r.settle <= 10);
      CHECK(r.r_max <= 0.1);
    }
  }
}

TEST_CASE("Compensated cascade: matched disturbance delta1 rejected, mass on the rail",
          "[control][glider][cascade]") {
  for (const Algorithm kind : {Algorithm::stw, Algorithm::generalized}) {
    const Tail r = manoeuvre<double>(kind, true, 1.0);
    INFO(name(kind) << ": travel " << r.travel_per_min * 1e3 << " mm/min, s1 band " << r.s1_band
                    << ", settled at " << r.settle << " s, |r_p1| <= " << r.r_max);
    CHECK(r.s1_band <= 1e-4);
    CHECK(r.settle <= 10);
    CHECK(r.r_max <= 0.1);
  }
}

TEST_CASE("Compensated cascade in float: no limit cycle", "[control][glider][cascade][float]") {
  const Tail r = manoeuvre<float>(Algorithm::generalized, false, 1.0);
  INFO("float VGSTW: travel " << r.travel_per_min * 1e3 << " mm/min, s1 band " << r.s1_band
                              << ", |e1| " << r.e1_max / deg << " deg");
  CHECK(r.travel_per_min <= 1e-3);
  CHECK(r.s1_band <= 1e-4);
  CHECK(r.e1_max <= 0.01 * deg);
}

TEST_CASE("Compensation at a jammed mass: xi takes the lag, z1 does not wind up",
          "[control][glider][cascade]") {
  // The mass is held at its dive position for the first 5 s (the inner loop's w1 is ignored),
  // then released. xi takes up D (r_p1 - r_c), the outer integral stays bounded (the rail limits
  // on v stop it too), and after the release the pitch settles within 10 s.
  GliderModel<double> plant;
  auto c = CascadeController<double>::create(designed_cascade<double>(Algorithm::stw)).value();
  const Trim<double> from = trim(-25), to = trim(25);
  GliderReference<double> ref;
  ref.pitch.theta_d = to.theta;
  ref.buoyancy.m_b_d = to.m_b;
  GliderState<double> x = from.state();
  const double dt = 1e-3;
  double s1_jam = 0, z1_jam = 0, xi_jam = 0, settle = 0, z1_free = 0;
  for (long k = 0; k <= 40000; ++k) {
    const double t = double(k) * dt;
    const ControlSample<double> cs = c.update(x, ref, dt);
    GliderInput<double> u = cs.u;
    if (t < 5) {
      s1_jam = std::max(s1_jam, std::abs(cs.s1));
      z1_jam = std::max(z1_jam, std::abs(cs.z1));
      xi_jam = std::max(xi_jam, std::abs(c.compensation()));
      u[input::w1] = 0;
      x[state::r_p1_dot] = 0;
    } else {
      z1_free = std::max(z1_free, std::abs(cs.z1));
    }
    if (std::abs(x[state::theta] - to.theta) > 0.02 * 50 * deg) settle = t;
    x = rk4_step(plant, x, u, dt);
  }
  INFO("jammed: max |s1| " << s1_jam << ", |xi| " << xi_jam << ", |z1| " << z1_jam
                           << "; after release |z1| " << z1_free << ", settled at " << settle);
  CHECK(s1_jam > 0.5);       // the pitch error is large: the mass cannot move
  CHECK(xi_jam > 0.1);       // xi carries the lag D (r_p1 - r_c)
  CHECK(z1_jam <= z1_free);  // the jam does not wind z1 beyond what the free flight uses
  CHECK(settle <= 5 + 10);   // settles within 10 s of the release
  CHECK(std::abs(c.compensation()) <= 1e-4);
}

TEST_CASE("k_xi is validated", "[control][glider][cascade]") {
  for (const double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    CascadeParams<double> p = designed_cascade<double>(Algorithm::generalized);
    p.k_xi = bad;
    const auto r = CascadeController<double>::create(p);
    REQUIRE_FALSE(r);
    CHECK(std::string(r.error().field) == "k_xi");
  }
  CascadeParams<float> p = designed_cascade<float>(Algorithm::stw);
  CHECK(p.k_xi == 5.0f);
  CHECK(CascadeController<float>::create(p));
}

TEST_CASE("the cascade's zeros: v -> s1_bar minimum phase below the k_xi edge",
          "[control][glider][cascade]") {
  CascadeParams<double> p;
  p.c1 = 0.8;
  p.c_r = 10;
  p.filter.omega_f = 4;
  p.k_xi = 5;
  const auto climb = compute_trim(p.nominal, 25 * 3.14159265358979323846 / 180, 0.3).value();
  const CascadeZeros z = cascade_zeros(p, climb);
  CHECK(z.high_frequency_gain == Approx(1).epsilon(1e-6));
  // At k_xi = 5: -6.84, -2.12 +- 1.78j, -1.21, -0.34, the speed mode -0.025 and the inner
  // loop's -c_r, all in the left half-plane.
  const std::complex<double> expected[] = {{-6.839, 0}, {-2.119, 1.782}, {-2.119, -1.782},
                                           {-1.211, 0}, {-0.338, 0},     {-0.025, 0},
                                           {-10.0, 0}};
  for (const auto& e : expected) {
    double nearest = 1e9;
    for (int i = 0; i < z.zeros.size(); ++i)
      nearest = std::min(nearest, std::abs(z.zeros[i] - e));
    CAPTURE(e.real(), e.imag());
    CHECK(nearest < 2e-3);
  }
  CHECK(z.max_real < 0);
  CHECK(check_minimum_phase(p, climb).ok());
  // The edge: a zero pair crosses at k_xi ~ 36 1/s on the climb, a little lower on the dive, and
  // it moves with the command filter's bandwidth.
  const double edge = cascade_k_xi_edge(p, climb);
  CHECK(edge == Approx(36.4).epsilon(0.01));
  const auto dive = compute_trim(p.nominal, -25 * 3.14159265358979323846 / 180, 0.3).value();
  CHECK(cascade_k_xi_edge(p, dive) < edge);
  p.k_xi = 0.99 * edge;
  CHECK(cascade_zeros(p, climb).max_real < 0);
  p.k_xi = 1.01 * edge;
  const CascadeZeros past = cascade_zeros(p, climb);
  CHECK(past.max_real > 0);
  int right = 0;
  for (int i = 0; i < past.zeros.size(); ++i)
    right += past.zeros[i].real() > 0;
  CHECK(right == 2);  // a complex pair
  const Status refused = check_minimum_phase(p, climb);
  REQUIRE_FALSE(refused.ok());
  CHECK(std::string(refused.error().field) == "k_xi");
  CHECK(refused.error().limit == Approx(edge).epsilon(1e-3));
  p.k_xi = 5;
  p.filter.omega_f = 4 * 0.7;
  const double slower = cascade_k_xi_edge(p, climb);
  p.filter.omega_f = 4 * 1.3;
  const double faster = cascade_k_xi_edge(p, climb);
  CHECK(slower < edge);
  CHECK(faster > edge);
}
