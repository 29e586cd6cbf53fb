// SPDX-License-Identifier: MIT
// The glider controllers on the glider model: the sign of the paper's pitch law (corrected),
// the cascade, actuator limits with conditional integration, validation, faults, the continuous
// form, float vs double. Plant: GliderModel::derivative, RK4 with the command held over dt.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"
#include "glider_rk4.hpp"

using namespace aug;
using namespace aug::control;

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

using aug::test::rk4_step;

template <class S>
Trim<S> trim(double xi_deg) {
  return compute_trim(GliderParameters<S>{}, S(xi_deg * deg), S(0.3)).value();
}

template <class S>
GliderReference<S> reference_of(const Trim<S>& t) {
  GliderReference<S> r;
  r.pitch.theta_d = t.theta;
  r.buoyancy.m_b_d = t.m_b;
  return r;
}

/// The paper's single loop, Table 3 nominal gains (VGSTW) or the STW rule.
template <class S>
SingleLoopParams<S> paper_params(bool vgstw) {
  return table3_single_loop<S>(PaperScenario::nominal,
                               vgstw ? Algorithm::generalized : Algorithm::stw);
}

/// data/scenarios/nominal.toml [cascade.vgstw] with [actuators] (rail at 90 %).
template <class S>
CascadeParams<S> cascade_params() {
  return designed_cascade<S>(Algorithm::generalized);
}

/// The perturbed climb trim of the sign test: theta + 2 deg, m_b + 0.01 kg.
GliderState<double> perturbed_climb() {
  GliderState<double> x = trim<double>(25).state();
  x[state::theta] += 2 * deg;
  x[state::m_b] += 0.01;
  return x;
}

struct SignRun {
  double s1_0 = 0, s2_0 = 0, s1_end = 0, s2_end = 0, s1_max = 0;
};

/// 1.5 s of the sampled paper loop from the perturbed climb trim; `flip` applies -u1_dis.
SignRun run_sign(bool vgstw, bool flip) {
  const GliderModel<double> plant;
  auto c = SingleLoopController<double>::create(paper_params<double>(vgstw)).value();
  const GliderReference<double> ref = reference_of(trim<double>(25));
  GliderState<double> x = perturbed_climb();
  const double dt = 1e-3;
  SignRun r;
  for (int k = 0; k < 1500; ++k) {
    ControlSample<double> cs = c.update(x, ref, dt);
    if (k == 0) {
      r.s1_0 = cs.s1;
      r.s2_0 = cs.s2;
    }
    r.s1_max = std::max(r.s1_max, std::abs(cs.s1));
    // w1 = u1_eq - u1_dis  <=>  2 u1_eq - w1 (the printed sign of Eqs. 43-44).
    if (flip) cs.u[input::w1] = 2 * c.pitch().last().u1_eq - cs.u[input::w1];
    x = rk4_step(plant, x, cs.u, dt);
  }
  r.s1_end = c.pitch().sliding_variable(x, ref.pitch);
  r.s2_end = x[state::m_b] - ref.buoyancy.m_b_d;
  r.s1_max = std::max(r.s1_max, std::abs(r.s1_end));
  return r;
}

}  // namespace

TEST_CASE("Paper single loop, corrected sign: s1 and s2 shrink on the glider",
          "[control][glider]") {
  for (const bool vgstw : {false, true}) {
    const SignRun r = run_sign(vgstw, false);
    INFO((vgstw ? "VGSTW" : "STW")
         << ": s1 " << r.s1_0 << " -> " << r.s1_end << ", s2 " << r.s2_0 << " -> " << r.s2_end);
    CHECK(r.s1_0 == Approx(1.4 * 2 * deg).epsilon(1e-9));
    CHECK(r.s2_0 == Approx(0.01).epsilon(1e-9));
    CHECK(std::abs(r.s1_end) < 0.3 * std::abs(r.s1_0));
    CHECK(std::abs(r.s2_end) < 0.3 * std::abs(r.s2_0));
  }
}

TEST_CASE("Paper single loop, printed sign (-u1_dis): s1 grows", "[control][glider]") {
  for (const bool vgstw : {false, true}) {
    const SignRun r = run_sign(vgstw, true);
    INFO((vgstw ? "VGSTW" : "STW")
         << ": s1 " << r.s1_0 << " -> " << r.s1_end << ", max " << r.s1_max);
    CHECK(std::abs(r.s1_end) > 2 * std::abs(r.s1_0));
  }
}

TEST_CASE("Cascade on the glider: dive to climb in 20 s within the actuator limits",
          "[control][glider]") {
  const GliderModel<double> plant;
  auto c = CascadeController<double>::create(cascade_params<double>()).value();
  const GliderReference<double> ref = reference_of(trim<double>(25));
  GliderState<double> x = trim<double>(-25).state();
  const double dt = 1e-3;
  double r_max = 0, v1_min = 1e9, w1_max = 0, ub_max = 0;
  for (int k = 0; k < 20000; ++k) {
    const ControlSample<double> cs = c.update(x, ref, dt);
    REQUIRE_FALSE(cs.held);
    REQUIRE_FALSE(cs.fault);
    w1_max = std::max(w1_max, std::abs(cs.u[input::w1]));
    ub_max = std::max(ub_max, std::abs(cs.u[input::u_b]));
    x = rk4_step(plant, x, cs.u, dt);
    r_max = std::max(r_max, std::abs(x[state::r_p1]));
    v1_min = std::min(v1_min, x[state::v1]);
  }
  const double theta_err = (x[state::theta] - ref.pitch.theta_d) / deg;
  INFO("theta error " << theta_err << " deg, max |r_p1| " << r_max << ", min v1 " << v1_min
                      << ", max |w1| " << w1_max << ", max |u_b| " << ub_max << ", m_b error "
                      << x[state::m_b] - ref.buoyancy.m_b_d);
  CHECK(std::abs(theta_err) < 0.5);
  CHECK(r_max <= 0.1);
  CHECK(v1_min > 0);
  CHECK(w1_max <= 4.0);
  CHECK(ub_max <= 0.025 * (1 + 1e-12));
  CHECK(std::abs(x[state::m_b] - ref.buoyancy.m_b_d) < 1e-3);
  // The manoeuvre needs the limits: the mass does travel (not a trivially quiet run).
  CHECK(r_max > 0.02);
}

namespace {
struct LimitRun {
  double w1_max = 0, z1_max = 0;
  int saturated = 0, wound = 0;  // samples at the limit; of those, z moved into the limit
};

/// 2 s of the paper VGSTW pitch law from the dive trim towards the climb references, with the
/// limit w1_max inside the controller (conditional integration) or only clamped by the actuator.
LimitRun run_pitch_limit(bool in_controller) {
  const GliderModel<double> plant;
  SingleLoopParams<double> p = paper_params<double>(true);
  if (in_controller) p.pitch.w1_max = 0.5;
  auto c = SingleLoopController<double>::create(p).value();
  const GliderReference<double> ref = reference_of(trim<double>(25));
  GliderState<double> x = trim<double>(-25).state();
  const double dt = 1e-3;
  LimitRun r;
  for (int k = 0; k < 2000; ++k) {
    ControlSample<double> cs = c.update(x, ref, dt);
    r.w1_max = std::max(r.w1_max, std::abs(cs.u[input::w1]));
    r.z1_max = std::max(r.z1_max, std::abs(c.pitch().z()));
    // w1 = u1_eq - v: v at its upper limit is w1 at -w1_max; z must not grow there.
    const Saturation sat = c.pitch().algorithm().state().saturation();
    const double dz = c.pitch().z() - cs.z1;
    if (sat != Saturation::none) ++r.saturated;
    if ((sat == Saturation::upper && dz > 0) || (sat == Saturation::lower && dz < 0)) ++r.wound;
    cs.u[input::w1] = std::max(-0.5, std::min(0.5, cs.u[input::w1]));  // the actuator
    x = rk4_step(plant, x, cs.u, dt);
  }
  return r;
}
}  // namespace

TEST_CASE("Pitch limit w1_max: |w1| <= w1_max and z1 does not wind up", "[control][glider]") {
  const LimitRun limited = run_pitch_limit(true);
  const LimitRun clamped = run_pitch_limit(false);
  INFO("limited: max |w1| " << limited.w1_max << ", max |z1| " << limited.z1_max << ", saturated "
                            << limited.saturated << " of 2000 samples"
                            << "; clamped outside: max |w1| " << clamped.w1_max << ", max |z1| "
                            << clamped.z1_max);
  CHECK(limited.w1_max <= 0.5 * (1 + 1e-12));
  CHECK(limited.w1_max > 0.49);  // the limit is active
  CHECK(clamped.w1_max > 1.0);   // the unlimited law asks for more
  CHECK(limited.saturated > 200);
  CHECK(limited.wound == 0);
  CHECK(limited.z1_max < 0.6 * clamped.z1_max);
}

TEST_CASE("Ballast rate limit and tank capacity", "[control][glider]") {
  BuoyancyControllerParams<double> p;
  p.algorithm = vgstw_gains(1.8, 0.008, 1.0);
  p.u_b_max = 0.025;
  auto limited = BuoyancyController<double>::create(p).value();
  p.u_b_max = std::numeric_limits<double>::infinity();
  auto free = BuoyancyController<double>::create(p).value();
  const double m_b_d = trim<double>(25).m_b, dt = 1e-3;
  double m_lim = trim<double>(-25).m_b, m_clamp = m_lim;
  double ub_max = 0, z_lim = 0, z_clamp = 0;
  for (int k = 0; k < 20000; ++k) {  // 20 s: the rate limit makes the ballast change slow
    const double u = limited.update(m_lim, {m_b_d, 0.0}, dt);
    ub_max = std::max(ub_max, std::abs(u));
    z_lim = std::max(z_lim, std::abs(limited.z()));
    m_lim += dt * u;
    const double uf = std::max(-0.025, std::min(0.025, free.update(m_clamp, {m_b_d, 0.0}, dt)));
    z_clamp = std::max(z_clamp, std::abs(free.z()));
    m_clamp += dt * uf;
  }
  INFO("m_b " << trim<double>(-25).m_b << " -> " << m_b_d << ": max |u_b| " << ub_max
              << ", max |z2| " << z_lim << " (clamped outside: " << z_clamp << "), final error "
              << m_lim - m_b_d);
  CHECK(ub_max <= 0.025 * (1 + 1e-12));
  CHECK(ub_max > 0.0249);
  CHECK(z_lim < 0.1 * z_clamp);
  CHECK(std::abs(m_lim - m_b_d) < 1e-3);

  // Capacity: the reference lies beyond m_b_max; pumping stops there.
  p.u_b_max = 0.025;
  p.m_b_min = 0.0;
  p.m_b_max = m_b_d - 0.05;
  auto tank = BuoyancyController<double>::create(p).value();
  double m = m_b_d - 0.2, m_peak = m;
  for (int k = 0; k < 20000; ++k) {
    const double u = tank.update(m, {m_b_d, 0.0}, dt);
    if (m >= p.m_b_max) CHECK(u <= 0.0);
    m += dt * u;
    m_peak = std::max(m_peak, m);
  }
  INFO("capacity " << p.m_b_max << ", peak m_b " << m_peak);
  CHECK(m_peak <= p.m_b_max + 0.025 * dt);
  CHECK(m_peak > p.m_b_max - 1e-3);  // it did pump up to the capacity
  // And the lower bound: an empty tank is not drained further.
  auto empty = BuoyancyController<double>::create(p).value();
  CHECK(empty.update(0.0, {-1.0, 0.0}, dt) >= 0.0);
  CHECK(empty.update(0.01, {-1.0, 0.0}, dt) == Approx(-0.025));
}

TEST_CASE("Glider controller parameters are refused with the field named", "[control][glider]") {
  const auto pitch_error = [](const SingleLoopParams<double>& p) {
    const auto r = SingleLoopController<double>::create(p);
    REQUIRE_FALSE(r);
    return std::string(r.error().field);
  };
  const auto cascade_error = [](const CascadeParams<double>& p) {
    const auto r = CascadeController<double>::create(p);
    REQUIRE_FALSE(r);
    return std::string(r.error().field);
  };
  REQUIRE(SingleLoopController<double>::create(paper_params<double>(true)));
  REQUIRE(SingleLoopController<double>::create(paper_params<double>(false)));
  REQUIRE(CascadeController<double>::create(cascade_params<double>()));

  for (const double bad : {0.0, -1.0, std::nan("")}) {
    SingleLoopParams<double> p = paper_params<double>(true);
    p.pitch.c1 = bad;
    CHECK(pitch_error(p) == "c1");
    CascadeParams<double> q = cascade_params<double>();
    q.c1 = bad;
    CHECK(cascade_error(q) == "c1");
    q = cascade_params<double>();
    q.c_r = bad;
    CHECK(cascade_error(q) == "c_r");
  }
  {
    SingleLoopParams<double> p = paper_params<double>(true);
    p.pitch.algorithm.generalized.k1 = -9;
    CHECK(pitch_error(p) == "k1");
    p = paper_params<double>(true);
    p.buoyancy.algorithm.generalized.k2 = -0.008;
    CHECK(pitch_error(p) == "k2");
    p = paper_params<double>(false);
    p.pitch.algorithm.stw.k2 = -0.1;
    CHECK(pitch_error(p) == "k2");
    CascadeParams<double> q = cascade_params<double>();
    q.inner.generalized.k1 = -4;
    CHECK(cascade_error(q) == "k1");
    q = cascade_params<double>();
    q.outer.generalized.k3 = -1;
    CHECK(cascade_error(q) == "k3");
  }
  for (const double bad : {0.0, -0.05}) {
    SingleLoopParams<double> p = paper_params<double>(true);
    p.pitch.nominal.r_p3 = bad;
    CHECK(pitch_error(p) == "r_p3");
  }
  for (const double bad : {0.0, -4.0}) {
    SingleLoopParams<double> p = paper_params<double>(true);
    p.pitch.w1_max = bad;
    CHECK(pitch_error(p) == "w1_max");
    CascadeParams<double> q = cascade_params<double>();
    q.w1_max = bad;
    CHECK(cascade_error(q) == "w1_max");
    p = paper_params<double>(true);
    p.buoyancy.u_b_max = bad;
    CHECK(pitch_error(p) == "u_b_max");
    q = cascade_params<double>();
    q.buoyancy.u_b_max = bad;
    CHECK(cascade_error(q) == "u_b_max");
  }
  {
    CascadeParams<double> q = cascade_params<double>();
    q.r_p1_max = 0;
    CHECK(cascade_error(q) == "r_p1_max");
    q = cascade_params<double>();
    q.filter.rate_max = 0;
    CHECK(cascade_error(q) == "rate_max");
    SingleLoopParams<double> p = paper_params<double>(true);
    p.buoyancy.m_b_max = p.buoyancy.m_b_min = 1.0;
    CHECK(pitch_error(p) == "m_b_max");
  }
}

TEST_CASE("Faults: non-finite input or dt <= 0 holds the output, keeps z, raises fault()",
          "[control][glider]") {
  const GliderReference<double> ref = reference_of(trim<double>(25));
  const GliderState<double> x = perturbed_climb();
  const double dt = 1e-3;

  SECTION("single loop") {
    auto c = SingleLoopController<double>::create(paper_params<double>(true)).value();
    GliderState<double> bad_x = x;
    bad_x[state::omega2] = std::nan("");
    GliderReference<double> bad_ref = ref;
    bad_ref.pitch.theta_d = std::numeric_limits<double>::infinity();
    GliderReference<double> bad_mb = ref;
    bad_mb.buoyancy.m_b_d = std::nan("");
    struct Case {
      const GliderState<double>* x;
      const GliderReference<double>* r;
      double dt;
      bool pitch, buoyancy;  // which channel must fault
    };
    for (const Case& f :
         {Case{&bad_x, &ref, dt, true, false}, Case{&x, &bad_ref, dt, true, false},
          Case{&x, &bad_mb, dt, false, true}, Case{&x, &ref, 0.0, true, true},
          Case{&x, &ref, -dt, true, true}, Case{&x, &ref, std::nan(""), true, true}}) {
      ControlSample<double> good{};
      for (int k = 0; k < 10; ++k)
        good = c.update(x, ref, dt);
      REQUIRE_FALSE(c.fault());
      const SingleLoopController<double>::Integrals z = c.integrals();
      REQUIRE(z[0] != 0.0);
      REQUIRE(z[1] != 0.0);
      const ControlSample<double> out = c.update(*f.x, *f.r, f.dt);
      CHECK(c.fault());
      CHECK(out.held);
      CHECK(out.fault);
      CHECK(c.pitch().fault() == f.pitch);
      CHECK(c.buoyancy().fault() == f.buoyancy);
      if (f.pitch) {
        CHECK(out.u[input::w1] == good.u[input::w1]);
        CHECK(c.integrals()[0] == z[0]);
      }
      if (f.buoyancy) {
        CHECK(out.u[input::u_b] == good.u[input::u_b]);
        CHECK(c.integrals()[1] == z[1]);
      }
      c.pitch().clear_fault();
      c.buoyancy().clear_fault();
      CHECK_FALSE(c.fault());
      // After clearing, the next valid sample runs normally and advances z.
      const SingleLoopController<double>::Integrals z_held = c.integrals();
      const ControlSample<double> next = c.update(x, ref, dt);
      CHECK_FALSE(next.held);
      CHECK_FALSE(next.fault);
      CHECK(c.integrals()[0] != z_held[0]);
      CHECK(c.integrals()[1] != z_held[1]);
    }
  }

  SECTION("cascade") {
    auto c = CascadeController<double>::create(cascade_params<double>()).value();
    ControlSample<double> good{};
    for (int k = 0; k < 10; ++k)
      good = c.update(x, ref, dt);
    const auto y = c.integrals();
    GliderState<double> bad_x = x;
    bad_x[state::v1] = std::nan("");
    for (const double bad_dt : {0.0, -dt, std::nan("")}) {
      const ControlSample<double> out = c.update(x, ref, bad_dt);
      CHECK(out.held);
      CHECK(out.fault);
      CHECK(out.u == good.u);
      CHECK(c.integrals() == y);
    }
    const ControlSample<double> out = c.update(bad_x, ref, dt);
    CHECK(out.held);
    CHECK(out.fault);
    CHECK(out.u == good.u);
    CHECK(c.integrals() == y);
    CHECK(c.fault());
    c.reset();  // the cascade has no clear_fault(); reset() clears the flag
    CHECK_FALSE(c.fault());
  }
}

TEST_CASE("Continuous form at the current z equals the explicit update", "[control][glider]") {
  const GliderModel<double> plant;
  const GliderReference<double> ref = reference_of(trim<double>(25));
  const double dt = 1e-3;
  SECTION("single loop (paper), both algorithms, both input gains") {
    for (const bool vgstw : {false, true}) {
      for (const InputGain gain : {InputGain::unnormalised, InputGain::normalised}) {
        SingleLoopParams<double> p = paper_params<double>(vgstw);
        p.pitch.input_gain = gain;
        p.pitch.w1_max = 3.0;  // the shifted limits are in both forms
        p.buoyancy.u_b_max = 0.025;
        auto c = SingleLoopController<double>::create(p).value();
        GliderState<double> x = perturbed_climb();
        double worst = 0, worst_z = 0;
        int saturated = 0;
        for (int k = 0; k < 500; ++k) {
          const SingleLoopController<double>::Integrals z = c.integrals();
          SingleLoopController<double>::Integrals z_dot;
          const ControlSample<double> cont = c.continuous(x, ref, z, z_dot);
          const PitchOutput<double> pc = c.pitch().continuous(x, ref.pitch, z[0]);
          const ControlSample<double> samp = c.update(x, ref, dt);
          worst = std::max(worst, (cont.u - samp.u).cwiseAbs().maxCoeff());
          worst = std::max(worst, std::abs(pc.w1 - samp.u[input::w1]));
          worst = std::max(worst, std::abs(cont.s1 - samp.s1) + std::abs(cont.s2 - samp.s2));
          // Explicit Euler: z_{k+1} = z_k + dt z_dot (z_dot zero in the saturating direction).
          worst_z = std::max(worst_z, (c.integrals() - (z + dt * z_dot)).cwiseAbs().maxCoeff());
          if (std::abs(samp.u[input::w1]) >= 3.0 || std::abs(samp.u[input::u_b]) >= 0.025)
            ++saturated;
          x = rk4_step(plant, x, samp.u, dt);
        }
        INFO("vgstw " << vgstw << " normalised " << (gain == InputGain::normalised) << ": " << worst
                      << ", z " << worst_z << ", saturated samples " << saturated);
        CHECK(worst <= 1e-12);
        CHECK(worst_z <= 1e-15);
        CHECK(saturated > 0);
      }
    }
  }
  SECTION("cascade") {
    auto c = CascadeController<double>::create(cascade_params<double>()).value();
    GliderState<double> x = trim<double>(-25).state();
    double worst = 0, worst_y = 0;
    for (int k = 0; k < 3000; ++k) {
      const CascadeController<double>::Integrals y = c.initial_integrals(x);
      CascadeController<double>::Integrals y_dot;
      const ControlSample<double> cont = c.continuous(x, ref, y, y_dot);
      const ControlSample<double> samp = c.update(x, ref, dt);
      worst = std::max(worst, (cont.u - samp.u).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(cont.s1 - samp.s1));
      // z1, z2, z_r and xi advance by explicit Euler (the filter is semi-implicit: not compared).
      const CascadeController<double>::Integrals d = c.integrals() - (y + dt * y_dot);
      worst_y = std::max({worst_y, d.head<3>().cwiseAbs().maxCoeff(), std::abs(d[5])});
      x = rk4_step(plant, x, samp.u, dt);
    }
    INFO("cascade: " << worst << ", integrals " << worst_y);
    CHECK(worst <= 1e-12);
    CHECK(worst_y <= 1e-15);
  }
}

namespace {
GliderReference<float> to_float(const GliderReference<double>& r) {
  GliderReference<float> f;
  f.pitch.theta_d = float(r.pitch.theta_d);
  f.buoyancy.m_b_d = float(r.buoyancy.m_b_d);
  return f;
}

struct Agreement {
  double scale_w = 0, scale_b = 0, err_w = 0, err_b = 0, err_s1 = 0, err_theta = 0, err_r = 0;
};

/// Two closed loops on the double plant, one per controller precision (an open-loop comparison
/// is meaningless: a controller that does not close its own loop integrates sign(s) of a
/// rounding-level s freely). The float controller sees the state rounded to float and the
/// double reference rounded to float.
template <class CD, class CF>
Agreement compare(CD cd, CF cf, const GliderState<double>& x0, int n) {
  const GliderModel<double> plant;
  const GliderReference<double> rd = reference_of(trim<double>(25));
  const GliderReference<float> rf = to_float(rd);
  GliderState<double> xd = x0, xf = x0;
  Agreement a;
  for (int k = 0; k < n; ++k) {
    const ControlSample<double> d = cd.update(xd, rd, 1e-3);
    const ControlSample<float> f = cf.update(xf.cast<float>(), rf, 1e-3f);
    a.scale_w = std::max(a.scale_w, std::abs(d.u[input::w1]));
    a.scale_b = std::max(a.scale_b, std::abs(d.u[input::u_b]));
    a.err_w = std::max(a.err_w, std::abs(d.u[input::w1] - double(f.u[input::w1])));
    a.err_b = std::max(a.err_b, std::abs(d.u[input::u_b] - double(f.u[input::u_b])));
    a.err_s1 = std::max(a.err_s1, std::abs(d.s1 - double(f.s1)));
    xd = rk4_step(plant, xd, d.u, 1e-3);
    xf = rk4_step(plant, xf, GliderInput<double>(f.u.cast<double>()), 1e-3);
    a.err_theta = std::max(a.err_theta, std::abs(xd[state::theta] - xf[state::theta]));
    a.err_r = std::max(a.err_r, std::abs(xd[state::r_p1] - xf[state::r_p1]));
  }
  return a;
}
}  // namespace

TEST_CASE("Paper controllers: float and double agree on a short closed loop", "[control][glider]") {
  for (const bool vgstw : {false, true}) {
    const Agreement a =
        compare(SingleLoopController<double>::create(paper_params<double>(vgstw)).value(),
                SingleLoopController<float>::create(paper_params<float>(vgstw)).value(),
                perturbed_climb(), 1000);
    INFO((vgstw ? "VGSTW" : "STW")
         << ": w1 " << a.err_w << " of " << a.scale_w << ", u_b " << a.err_b << " of " << a.scale_b
         << ", s1 " << a.err_s1 << ", theta " << a.err_theta << ", r_p1 " << a.err_r);
    CHECK(a.err_w <= 1e-3 * a.scale_w);
    CHECK(a.err_b <= 1e-3 * a.scale_b);
    CHECK(a.err_s1 <= 1e-5);
    CHECK(a.err_theta <= 1e-5);
  }
  const Agreement a = compare(CascadeController<double>::create(cascade_params<double>()).value(),
                              CascadeController<float>::create(cascade_params<float>()).value(),
                              trim<double>(-25).state(), 2000);
  INFO("cascade: w1 " << a.err_w << " of " << a.scale_w << ", u_b " << a.err_b << " of "
                      << a.scale_b << ", s1 " << a.err_s1 << ", theta " << a.err_theta << ", r_p1 "
                      << a.err_r);
  CHECK(a.err_w <= 1e-3 * a.scale_w);
  CHECK(a.err_theta <= 1e-5);
}

TEST_CASE("a second refused sample in a row still holds the output", "[control][glider][fault]") {
  const auto g = table3<double>(PaperScenario::nominal);
  SingleLoopParams<double> p;
  p.pitch.c1 = g.c1;
  p.pitch.algorithm = vgstw_gains(g.gamma11, g.gamma12, g.gamma13);
  p.buoyancy.algorithm = vgstw_gains(g.gamma21, g.gamma22, g.gamma23);
  auto c = SingleLoopController<double>::create(p).value();
  const auto dive = compute_trim(p.pitch.nominal, -25 * 3.14159265358979 / 180, 0.3).value();
  const auto climb = compute_trim(p.pitch.nominal, 25 * 3.14159265358979 / 180, 0.3).value();
  GliderReference<double> ref;
  ref.pitch.theta_d = climb.theta;
  ref.buoyancy.m_b_d = climb.m_b;
  auto x = dive.state();
  const auto good = c.update(x, ref, 1e-3).u;
  const ControlSample<double> first = c.update(x, ref, 0.0);  // refused: flag raised, left raised
  CHECK(first.held);
  x[state::omega2] = 0.3;  // a different state, so a rebuilt output would differ
  ref.buoyancy.m_b_d_dot = 0.05;
  const auto held = c.update(x, ref, 0.0).u;
  CHECK(c.fault());
  CHECK(held[input::w1] == good[input::w1]);
  CHECK(held[input::u_b] == good[input::u_b]);
  CHECK(c.pitch().last().w1 == good[input::w1]);
}

// held: this sample's commands are the previous ones; fault: latched until clear_fault().
template <class Controller>
void check_held_versus_fault(Controller c, const GliderState<double>& x,
                             const GliderReference<double>& ref, const GliderState<double>& bad) {
  const double dt = 1e-3;
  ControlSample<double> good{};
  for (int k = 0; k < 10; ++k)
    good = c.update(x, ref, dt);
  REQUIRE_FALSE(good.held);
  REQUIRE_FALSE(good.fault);

  const ControlSample<double> first = c.update(x, ref, 0.0);  // refused: held, fault latched
  CHECK(first.held);
  CHECK(first.fault);
  CHECK(first.u == good.u);

  // Refused again with the fault already latched: still reported as held.
  const ControlSample<double> again = c.update(bad, ref, dt);
  CHECK(again.held);
  CHECK(again.fault);
  CHECK(again.u[input::w1] == good.u[input::w1]);  // the pitch loop refused (u_b may be fresh)

  // A good sample after the latched fault: computed (not held), the fault still latched.
  const ControlSample<double> after = c.update(x, ref, dt);
  CHECK_FALSE(after.held);
  CHECK(after.fault);
  CHECK(c.fault());

  c.clear_fault();
  const ControlSample<double> cleared = c.update(x, ref, dt);
  CHECK_FALSE(cleared.held);
  CHECK_FALSE(cleared.fault);
}

TEST_CASE("ControlSample: held (this sample) is not the latched fault",
          "[control][glider][fault]") {
  const GliderReference<double> ref = reference_of(trim<double>(25));
  const GliderState<double> x = perturbed_climb();
  // Finite but absurd: the model's accelerations overflow, so the refusal is internal (the
  // equivalent control and the limits are not finite), not an input check.
  GliderState<double> huge = x;
  huge[state::v1] = 1e300;
  SECTION("single loop") {
    check_held_versus_fault(
        SingleLoopController<double>::create(paper_params<double>(true)).value(), x, ref, huge);
  }
  SECTION("cascade") {
    check_held_versus_fault(CascadeController<double>::create(cascade_params<double>()).value(), x,
                            ref, huge);
  }
}
