// SPDX-License-Identifier: MIT
// State-dependent perturbation bounds of the cascade's variable-gain loops
// (aug/control/disturbance_bound_model.hpp, docs/control.md "State-dependent bounds"): the bounds
// and the gains follow the state as predicted, in the sampled and the continuous form; an
// inactive model leaves the constant-bounds path unchanged; invalid models are refused by name;
// float and double; a closed loop with the paper's delta1, delta2 holds theta.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/disturbance_bound_model.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"
#include "glider_rk4.hpp"
#include "vgsta_params.hpp"

using namespace aug;
using namespace aug::control;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg = kPi / 180.0;

template <class S>
struct Setup {
  GliderState<S> x;
  GliderReference<S> ref;
};

// The -25 deg dive trim with the +25 deg climb references; theta overridden.
template <class S>
Setup<S> setup(double theta, double omega2 = 0) {
  const GliderParameters<double> gp{};
  const auto from = compute_trim(gp, -25 * deg, 0.3).value();
  const auto to = compute_trim(gp, 25 * deg, 0.3).value();
  Setup<S> s;
  GliderState<double> x = from.state();
  x[state::theta] = theta;
  x[state::omega2] = omega2;
  s.x = x.cast<S>();
  s.ref.pitch.theta_d = S(to.theta);
  s.ref.buoyancy.m_b_d = S(to.m_b);
  return s;
}

template <class S>
const VariableGains<S>& inner_gains(const CascadeController<S>& c) {
  return c.inner_algorithm().template get_if<Algorithm::variable_gain>()->gains();
}
template <class S>
const VariableGains<S>& buoyancy_gains(const CascadeController<S>& c) {
  return c.buoyancy().algorithm().template get_if<Algorithm::variable_gain>()->gains();
}

}  // namespace

TEMPLATE_TEST_CASE("State-dependent bounds: the gains follow the state by the predicted ratio",
                   "[control][cascade][variable_gain]", float, double) {
  using S = TestType;
  const CascadeParams<S> p = aug::test::vgsta_cascade<S>();
  const auto& vi = p.inner.variable_gain;
  const auto& vb = p.buoyancy.algorithm.variable_gain;
  const S tol = std::is_same<S, float>::value ? S(1e-5) : S(1e-12);

  // Two states: the dive trim's |theta| = 0.401 rad and |theta| = 0.1 rad, omega2 = 0.05 rad/s.
  const Setup<S> a = setup<S>(-0.401, 0.05), b = setup<S>(-0.1, 0.05);
  auto ca = CascadeController<S>::create(p).value();
  auto cb = ca;
  (void)ca.update(a.x, a.ref, S(1e-3));
  (void)cb.update(b.x, b.ref, S(1e-3));

  // The bounds: g1 = 0 (matched delta1 goes into x2), g2 = 2 a1 (|omega2| + omega |theta|).
  const PerturbationBounds<S> ba = ca.inner_bounds(a.x), bb = ca.inner_bounds(b.x);
  CHECK(ba.g1 == S(0));
  CHECK(ba.g2 == Approx(10 * (0.05 + kPi * 0.401)).epsilon(tol));
  CHECK(bb.g2 == Approx(10 * (0.05 + kPi * 0.1)).epsilon(tol));

  // The gains the inner loop used at each state are the DMF formula at these bounds...
  const VariableGains<S> pa = vi.gains(ba), pb = vi.gains(bb);
  CHECK(inner_gains(ca).k1 == Approx(pa.k1).epsilon(tol));
  CHECK(inner_gains(ca).k2 == Approx(pa.k2).epsilon(tol));
  CHECK(inner_gains(cb).k1 == Approx(pb.k1).epsilon(tol));
  CHECK(inner_gains(cb).k2 == Approx(pb.k2).epsilon(tol));
  // ... so they differ by the predicted ratio (hand values: beta 14, epsilon 0.44, delta 0.1,
  // g2 = 13.098 and 3.6416: k1 = 8.846 and 1.827, k2 = 22.56 and 16.38).
  CHECK(pa.k1 == Approx(8.846).epsilon(1e-3));
  CHECK(pb.k1 == Approx(1.827).epsilon(1e-3));
  CHECK(pa.k2 == Approx(22.56).epsilon(1e-3));
  CHECK(pb.k2 == Approx(16.38).epsilon(1e-3));
  CHECK(inner_gains(ca).k1 / inner_gains(cb).k1 == Approx(pa.k1 / pb.k1).epsilon(tol));
  CHECK(inner_gains(ca).k1 / inner_gains(cb).k1 > S(4.5));
  CHECK(inner_gains(ca).k2 / inner_gains(cb).k2 == Approx(pa.k2 / pb.k2).epsilon(tol));
  CHECK(inner_gains(ca).k2 / inner_gains(cb).k2 > S(1.3));

  // Buoyancy: g2 = 2 a2 u_b_max + 2 a2 (a2 + omega) |m_b|; m_b differs by 0.1 kg.
  Setup<S> m = a;
  m.x[state::m_b] += S(0.1);
  auto cm = CascadeController<S>::create(p).value();
  (void)cm.update(m.x, m.ref, S(1e-3));
  const S g2a = S(2 * 0.1 * 0.025) + S(2 * 0.1 * (0.1 + kPi)) * a.x[state::m_b];
  const S g2m = g2a + S(2 * 0.1 * (0.1 + kPi) * 0.1);
  CHECK(ca.buoyancy_bounds(a.x).g2 == Approx(g2a).epsilon(tol));
  CHECK(buoyancy_gains(ca).k1 == Approx(vb.gains({S(0), g2a}).k1).epsilon(tol));
  CHECK(buoyancy_gains(cm).k1 == Approx(vb.gains({S(0), g2m}).k1).epsilon(tol));
  CHECK(buoyancy_gains(cm).k1 / buoyancy_gains(ca).k1 ==
        Approx(vb.gains({S(0), g2m}).k1 / vb.gains({S(0), g2a}).k1).epsilon(tol));
  CHECK(buoyancy_gains(cm).k1 > buoyancy_gains(ca).k1);
}

TEMPLATE_TEST_CASE("State-dependent bounds: the continuous form uses the same bounds",
                   "[control][cascade][variable_gain]", float, double) {
  using S = TestType;
  const CascadeParams<S> p = aug::test::vgsta_cascade<S>();
  for (const double theta : {-0.401, -0.1, 0.3}) {
    INFO("theta " << theta);
    const Setup<S> s = setup<S>(theta, 0.02);
    auto c = CascadeController<S>::create(p).value();
    typename CascadeController<S>::Integrals y_dot;
    const auto y = c.initial_integrals(s.x);
    const ControlSample<S> cont = c.continuous(s.x, s.ref, y, y_dot);
    // The same design with constant bounds equal to those at this state: identical commands.
    CascadeParams<S> q = p;
    q.inner_bounds = {};
    q.buoyancy_bounds = {};
    q.inner.variable_gain.bounds = c.inner_bounds(s.x);
    q.buoyancy.algorithm.variable_gain.bounds = c.buoyancy_bounds(s.x);
    const auto cq = CascadeController<S>::create(q).value();
    typename CascadeController<S>::Integrals yq_dot;
    const ControlSample<S> contq = cq.continuous(s.x, s.ref, y, yq_dot);
    CHECK(cont.u[input::w1] == contq.u[input::w1]);
    CHECK(cont.u[input::u_b] == contq.u[input::u_b]);
    CHECK(y_dot == yq_dot);
    // Explicit Euler: the sampled output at the same integrals is the continuous one.
    const ControlSample<S> upd = c.update(s.x, s.ref, S(1e-3));
    CHECK(upd.u[input::w1] == cont.u[input::w1]);
    CHECK(upd.u[input::u_b] == cont.u[input::u_b]);
  }
  // With the bounds of another state the continuous command differs (the model is used).
  Setup<S> a = setup<S>(-0.401), b = setup<S>(-0.1);
  a.x[state::r_p1_dot] += S(0.01);  // s_r != 0, so the gains matter
  auto c = CascadeController<S>::create(p).value();
  CascadeParams<S> q = p;
  q.inner_bounds = {};
  q.inner.variable_gain.bounds = c.inner_bounds(b.x);
  const auto cq = CascadeController<S>::create(q).value();
  typename CascadeController<S>::Integrals d1, d2;
  const auto y = c.initial_integrals(a.x);
  CHECK(c.continuous(a.x, a.ref, y, d1).u[input::w1] !=
        cq.continuous(a.x, a.ref, y, d2).u[input::w1]);
}

TEST_CASE("State-dependent bounds: an inactive model leaves the constant-bounds path unchanged",
          "[control][cascade][variable_gain]") {
  // The bounds overloads: for variable_gain with the constant bounds, and for every other
  // algorithm (which ignores them), bit-identical to the plain update() / continuous().
  AlgorithmParams<double> vg = aug::test::dmf(14.0, 0.44, 0.1, 3.0);
  AlgorithmParams<double> gen = vgstw_gains(4.0, 16.0, 1.0);
  AlgorithmParams<double> stw = stw_gains(4.0, 16.0);
  const PerturbationBounds<double> other{0.5, 40.0};
  for (const auto& params : {vg, gen, stw}) {
    auto a = SuperTwistingAlgorithm<double>::create(params).value();
    auto b = a;
    const PerturbationBounds<double> bounds =
        params.kind == Algorithm::variable_gain ? params.variable_gain.bounds : other;
    double s = 0.3;
    for (int k = 0; k < 2000; ++k) {
      const double va = a.update(s, 1e-3), vb = b.update(s, 1e-3, bounds);
      REQUIRE(va == vb);
      REQUIRE(a.state().z() == b.state().z());
      const auto da = a.continuous(s, a.state().z()), db = b.continuous(s, b.state().z(), bounds);
      REQUIRE(da.v == db.v);
      REQUIRE(da.z_dot == db.z_dot);
      s += 1e-3 * (va + 0.5 * std::sin(2e-3 * k));
    }
  }

  // A cascade without a model: the bounds it reports are its constant ones at every state, and
  // its variable gains stay those of the constant bounds.
  CascadeParams<double> p = aug::test::vgsta_cascade<double>();
  p.inner_bounds = {};
  p.buoyancy_bounds = {};
  p.inner.variable_gain.bounds = {0.0, 12.65};
  REQUIRE_FALSE(p.inner_bounds.active());
  auto c = CascadeController<double>::create(p).value();
  const VariableGains<double> k = p.inner.variable_gain.gains(p.inner.variable_gain.bounds);
  for (const double theta : {-0.401, 0.0, 0.2}) {
    const Setup<double> s = setup<double>(theta, 0.1);
    CHECK(c.inner_bounds(s.x).g2 == 12.65);
    (void)c.update(s.x, s.ref, 1e-3);
    CHECK(inner_gains(c).k1 == k.k1);
    CHECK(inner_gains(c).k2 == k.k2);
  }
}

TEMPLATE_TEST_CASE("State-dependent bounds: invalid models are refused, naming the field",
                   "[control][cascade][variable_gain]", float, double) {
  using S = TestType;
  const auto field = [](const CascadeParams<S>& q) {
    const auto r = CascadeController<S>::create(q);
    return r ? std::string() : std::string(r.error().field);
  };
  const CascadeParams<S> p = aug::test::vgsta_cascade<S>();
  REQUIRE(field(p).empty());
  REQUIRE(p.inner_bounds.active());
  REQUIRE(p.buoyancy_bounds.active());

  CascadeParams<S> q = p;
  q.inner_bounds.g2_theta = S(-1);
  CHECK(field(q) == "g2_theta");
  CHECK(CascadeController<S>::create(q).error().value == -1.0);
  q = p;
  q.inner_bounds.g1_omega2 = std::numeric_limits<S>::quiet_NaN();
  CHECK(field(q) == "g1_omega2");
  q = p;
  q.buoyancy_bounds.g2_m_b = std::numeric_limits<S>::infinity();
  CHECK(field(q) == "g2_m_b");
  q = p;
  q.buoyancy_bounds.g1_theta = S(-0.5);
  CHECK(field(q) == "g1_theta");
  q = p;
  q.inner_bounds.g1_m_b = S(-2);
  CHECK(field(q) == "g1_m_b");
  q = p;
  q.inner_bounds.g2_omega2 = S(-3);
  CHECK(field(q) == "g2_omega2");
  // An active model needs the variable-gain algorithm in its loop.
  q = p;
  q.inner = vgstw_gains(S(4), S(16), S(1));
  CHECK(field(q) == "inner_bounds");
  q = p;
  q.buoyancy.algorithm = stw_gains(S(0.85), S(0.7));
  CHECK(field(q) == "buoyancy_bounds");
  // Inactive models may sit beside any algorithm.
  q = designed_cascade<S>(Algorithm::stw);
  CHECK(field(q).empty());
  // DisturbanceBoundModel on its own.
  DisturbanceBoundModel<S> m;
  CHECK(m.validate().ok());
  CHECK_FALSE(m.active());
  m.g2_m_b = S(-1);
  CHECK(std::string(m.validate().error().field) == "g2_m_b");
}

TEMPLATE_TEST_CASE("State-dependent bounds: closed loop with the paper's disturbances",
                   "[control][cascade][variable_gain]", float, double) {
  // -25 deg dive trim -> +25 deg climb references, delta1 = 5 theta sin(pi t),
  // delta2 = 0.1 m_b sin(pi t), 40 s, Ts = 1 ms: the pitch converges as with the constant-gain
  // VGSTW cascade, the inner gains vary.
  using S = TestType;
  const double dt = 1e-3, T = 40;
  GliderModel<double> plant;
  auto c = CascadeController<S>::create(aug::test::vgsta_cascade<S>()).value();
  auto g = CascadeController<S>::create(designed_cascade<S>(Algorithm::generalized)).value();
  const auto to = compute_trim(GliderParameters<double>{}, 25 * deg, 0.3).value();
  const Setup<S> s =
      setup<S>(compute_trim(GliderParameters<double>{}, -25 * deg, 0.3).value().theta);
  GliderState<double> x = s.x.template cast<double>(), xg = x;
  double k1_min = 1e9, k1_max = 0, e_tail = 0, eg_tail = 0;
  for (long k = 0; k < long(T / dt); ++k) {
    const double t = double(k) * dt;
    {  // the designed VGSTW cascade (constant gains) beside it
      GliderInput<double> u = g.update(xg.cast<S>(), s.ref, S(dt)).u.template cast<double>();
      u[input::w1] += 5 * xg[state::theta] * std::sin(kPi * t);
      u[input::u_b] += 0.1 * xg[state::m_b] * std::sin(kPi * t);
      xg = aug::test::rk4_step(plant, xg, u, dt);
      if (t > T - 5) eg_tail = std::max(eg_tail, std::abs(xg[state::theta] - to.theta));
    }
    const ControlSample<S> cs = c.update(x.cast<S>(), s.ref, S(dt));
    REQUIRE_FALSE(cs.fault);
    GliderInput<double> u = cs.u.template cast<double>();
    u[input::w1] += 5 * x[state::theta] * std::sin(kPi * t);
    u[input::u_b] += 0.1 * x[state::m_b] * std::sin(kPi * t);
    x = aug::test::rk4_step(plant, x, u, dt);
    const double k1 = double(inner_gains(c).k1);
    k1_min = std::min(k1_min, k1);
    k1_max = std::max(k1_max, k1);
    if (t > T - 5) e_tail = std::max(e_tail, std::abs(x[state::theta] - to.theta));
  }
  INFO("k1 in [" << k1_min << ", " << k1_max << "], tail |e1| " << e_tail / deg << " deg, vgstw "
                 << eg_tail / deg << " deg");
  CHECK(k1_min < 2.5);  // while |theta| is small during the manoeuvre
  CHECK(k1_max > 8);    // at the trims (|theta| ~ 0.4 rad)
  // 40 s with a step reference: 2.4e-3 deg left, as with the designed VGSTW cascade.
  CHECK(e_tail < 0.01 * deg);
  CHECK(e_tail < 1.1 * eg_tail);
  CHECK(x[state::v1] > 0.2);
}
