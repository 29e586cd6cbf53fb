// SPDX-License-Identifier: MIT
// The C interface against the C++ controllers it wraps: the same states and references through
// CascadeController<float> / SingleLoopController<float> (parameters built here from the C++
// API, independently of capi/aug_c.cpp) and through aug_c.h must give bit-identical commands,
// diagnostics and fault behaviour, sample by sample.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "aug/aug_c.h"
#include "aug/control/cascade_controller.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/trim.hpp"
#include "aug/sim/rk4.hpp"

namespace {

using aug::control::Algorithm;
using aug::control::AlgorithmParams;
using aug::control::CascadeController;
using aug::control::ControlSample;
using aug::control::GliderReference;
using aug::control::SingleLoopController;
using F = float;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

AlgorithmParams<F> loop(Algorithm kind, F k1, F k2, F k3) {
  AlgorithmParams<F> a;
  a.kind = kind;
  if (kind == Algorithm::stw) {
    a.stw.k1 = k1;
    a.stw.k2 = k2;
  } else {
    a.generalized.k1 = k1;
    a.generalized.k2 = k2;
    a.generalized.k3 = k3;
  }
  return a;
}

/// data/scenarios/nominal.toml's cascade, as the scenario reader builds it.
CascadeController<F>::Params cpp_cascade(Algorithm kind) {
  CascadeController<F>::Params p;
  const bool stw = kind == Algorithm::stw;
  p.c1 = F(0.8);
  p.c_r = F(10);
  p.filter.omega_f = F(4);
  p.filter.zeta = F(1);
  p.filter.rate_max = F(0.05);
  p.r_p1_max = static_cast<F>(0.9 * 0.1);  // 90 % of the rail, computed in double
  p.w1_max = F(4);
  p.outer = loop(kind, F(1), stw ? F(0.05) : F(0.1), F(1));
  p.inner = loop(kind, F(4), stw ? F(8) : F(16), F(1));
  p.buoyancy.algorithm = loop(kind, F(0.85), stw ? F(0.35) : F(0.7), F(1));
  p.buoyancy.u_b_max = F(0.025);
  p.buoyancy.m_b_min = F(0);
  p.buoyancy.m_b_max = F(2);
  return p;
}

/// Table 3 with the library's rules (paper_gains.hpp).
SingleLoopController<F>::Params cpp_single_loop(aug::control::PaperScenario s, Algorithm kind) {
  const auto t = aug::control::table3<F>(s);
  SingleLoopController<F>::Params p;
  p.pitch.c1 = t.c1;
  p.pitch.algorithm = kind == Algorithm::stw
                          ? aug::control::stw_gains(t.gamma11, t.gamma12)
                          : aug::control::vgstw_gains(t.gamma11, t.gamma12, t.gamma13);
  p.buoyancy.algorithm = kind == Algorithm::stw
                             ? aug::control::stw_gains(t.gamma21, t.gamma22)
                             : aug::control::vgstw_gains(t.gamma21, t.gamma22, t.gamma23);
  return p;
}

aug_algorithm c_kind(Algorithm kind) {
  return kind == Algorithm::stw ? AUG_ALGORITHM_STW : AUG_ALGORITHM_GENERALIZED;
}

struct Manoeuvre {
  aug::GliderState<double> x0;
  aug_reference ref{};
};

/// The paper's manoeuvre: -25 deg dive trim, references of the +25 deg climb trim.
Manoeuvre manoeuvre() {
  const aug::GliderParameters<double> g;
  const auto a = aug::compute_trim(g, -25 * kDeg, 0.3);
  const auto b = aug::compute_trim(g, 25 * kDeg, 0.3);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  Manoeuvre m;
  m.x0 = a.value().state();
  m.ref.theta_d = static_cast<F>(b.value().theta);
  m.ref.m_b_d = static_cast<F>(b.value().m_b);
  return m;
}

GliderReference<F> cpp_ref(const aug_reference& r) {
  GliderReference<F> g;
  g.pitch = {r.theta_d, r.theta_d_dot, r.theta_d_ddot};
  g.buoyancy = {r.m_b_d, r.m_b_d_dot};
  return g;
}

/// Bit pattern equality (also for NaN, and distinguishing -0 from +0).
bool same_bits(F a, F b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// One sample through both; counts samples whose outputs differ in any bit.
struct Compare {
  long samples = 0, mismatches = 0, ok = 0, held = 0, faulted = 0;
  void add(const ControlSample<F>& cpp, int status, const float u[2], const aug_diagnostics& d,
           bool check_diagnostics) {
    ++samples;
    bool same = same_bits(cpp.u[0], u[0]) && same_bits(cpp.u[1], u[1]);
    if (check_diagnostics)
      same = same && same_bits(cpp.s1, d.s1) && same_bits(cpp.s2, d.s2) &&
             same_bits(cpp.z1, d.z1) && same_bits(cpp.z2, d.z2);
    // The C status says what the C++ sample says: held, else computed with a latched fault.
    same = same && status == (cpp.held ? AUG_HELD : cpp.fault ? AUG_FAULTED : AUG_OK);
    if (!same) ++mismatches;
    ok += status == AUG_OK;
    held += status == AUG_HELD;
    faulted += status == AUG_FAULTED;
  }
};

/// A deterministic synthetic sequence around the dive trim: every state and the references
/// perturbed by incommensurate sines; sample `nan_at` has a NaN pitch rate, `bad_dt_at` dt = 0.
struct Synthetic {
  Manoeuvre m = manoeuvre();
  int nan_at = 1000, bad_dt_at = 1500;
  void at(int k, float x[AUG_STATE_SIZE], aug_reference& ref, float& dt) const {
    const double t = 1e-3 * k;
    const double amp[AUG_STATE_SIZE] = {0.3, 0.05, 0.02, 0.01, 0.03, 0.01, 0.05, 1.0, 1.0};
    for (int i = 0; i < AUG_STATE_SIZE; ++i)
      x[i] = static_cast<F>(m.x0[i] + amp[i] * std::sin((0.7 + 0.37 * i) * t + 0.3 * i));
    if (k == nan_at) x[AUG_OMEGA2] = std::numeric_limits<F>::quiet_NaN();
    ref = m.ref;
    ref.theta_d_dot = static_cast<F>(0.01 * std::cos(0.5 * t));
    ref.theta_d_ddot = static_cast<F>(-0.005 * std::sin(0.5 * t));
    ref.m_b_d_dot = static_cast<F>(0.001 * std::cos(0.2 * t));
    dt = k == bad_dt_at ? F(0) : F(1e-3);
  }
};

aug::GliderState<F> to_state(const float x[AUG_STATE_SIZE]) {
  aug::GliderState<F> s;
  for (int i = 0; i < AUG_STATE_SIZE; ++i)
    s[i] = x[i];
  return s;
}

}  // namespace

TEST_CASE("C API defaults equal the C++ Table 3 and the shipped cascade", "[capi]") {
  using aug::control::PaperScenario;
  for (const auto& [cs, s] :
       {std::pair{AUG_SCENARIO_NOMINAL, PaperScenario::nominal},
        std::pair{AUG_SCENARIO_DISTURBANCE, PaperScenario::disturbance},
        std::pair{AUG_SCENARIO_PARAMETER_VARIATION, PaperScenario::parameter_variation}}) {
    const auto t = aug::control::table3<F>(s);
    aug_single_loop_params p;
    aug_table3_single_loop(cs, AUG_ALGORITHM_GENERALIZED, &p);
    CHECK(p.c1 == t.c1);
    CHECK(p.pitch.k1 == t.gamma11);
    CHECK(p.pitch.k2 == t.gamma12);
    CHECK(p.pitch.k3 == t.gamma13);
    CHECK(p.buoyancy.k1 == t.gamma21);
    CHECK(p.buoyancy.k2 == t.gamma22);
    CHECK(p.buoyancy.k3 == t.gamma23);
    CHECK(std::isinf(p.w1_max));
    CHECK(std::isinf(p.pitch.z_max));
    aug_table3_single_loop(cs, AUG_ALGORITHM_STW, &p);
    CHECK(p.pitch.k1 == t.gamma11);
    CHECK(p.pitch.k2 == F(0.5) * t.gamma12);
    CHECK(p.buoyancy.k2 == F(0.5) * t.gamma22);
  }
  aug_glider_params g;
  aug_graver_params(&g);
  const aug::GliderParameters<F> cpp;
  CHECK(g.r_p3 == cpp.r_p3);
  CHECK(g.m_f1 == cpp.m_f1);
  CHECK(g.K_q2 == cpp.hydro.K_q2);

  float x[AUG_STATE_SIZE];
  aug_error err;
  REQUIRE(aug_trim_f(F(-25 * kDeg), F(0.3), x, &err) == AUG_OK);
  const auto trim = aug::compute_trim(aug::GliderParameters<F>{}, F(-25 * kDeg), F(0.3));
  REQUIRE(trim.ok());
  const aug::GliderState<F> xs = trim.value().state();
  for (int i = 0; i < AUG_STATE_SIZE; ++i)
    CHECK(same_bits(x[i], xs[i]));
}

TEST_CASE("C API cascade: closed loop bit-identical to the C++ controller", "[capi]") {
  const Algorithm kind = GENERATE(Algorithm::stw, Algorithm::generalized);
  CAPTURE(kind == Algorithm::stw ? "stw" : "generalized");
  const Manoeuvre m = manoeuvre();
  auto made = CascadeController<F>::create(cpp_cascade(kind));
  REQUIRE(made.ok());
  CascadeController<F> cpp = made.value();
  aug_cascade_params q;
  aug_cascade_defaults(c_kind(kind), &q);
  aug_cascade c;
  aug_error err;
  REQUIRE(aug_cascade_init(&c, &q, &err) == AUG_OK);

  // The plant in double, driven by the C API's commands (zero-order hold, RK4 at Ts = 1 ms);
  // the C++ controller sees the same float states.
  const aug::GliderModel<double> plant;
  const aug::sim::Rk4<aug::GliderState<double>> rk4;
  aug::GliderState<double> x = m.x0;
  const double Ts = 1e-3;
  const int n = 10000;  // 10 s
  Compare cmp;
  long r_mismatch = 0;
  double theta_min = x[0], theta_max = x[0];
  for (int k = 0; k < n; ++k) {
    float xf[AUG_STATE_SIZE], u[2];
    for (int i = 0; i < AUG_STATE_SIZE; ++i)
      xf[i] = static_cast<F>(x[i]);
    const ControlSample<F> s = cpp.update(to_state(xf), cpp_ref(m.ref), F(Ts));
    const int st = aug_cascade_update(&c, xf, &m.ref, F(Ts), u);
    aug_diagnostics d;
    REQUIRE(aug_cascade_diagnostics(&c, &d) == AUG_OK);
    cmp.add(s, st, u, d, true);
    if (!same_bits(d.r_c, cpp.mass_command()) || !same_bits(d.r_ref, cpp.mass_reference().r))
      ++r_mismatch;
    const aug::GliderInput<double> ud(u[0], u[1]);
    rk4.do_step([&](const aug::GliderState<double>& xs, aug::GliderState<double>& dx,
                    double t) { dx = plant.derivative(t, xs, ud); },
                x, k * Ts, Ts);
    theta_min = std::min(theta_min, x[0]);
    theta_max = std::max(theta_max, x[0]);
  }
  CHECK(cmp.samples == n);
  CHECK(cmp.mismatches == 0);
  CHECK(r_mismatch == 0);
  CHECK(cmp.ok == n);
  CHECK(aug_cascade_fault(&c) == 0);
  // It flies: from -23 deg to within 1 deg (2 % of the step) of the +23 deg reference after
  // 10 s (measured: 0.35-0.37 deg short), no overshoot beyond 3 deg, the mass inside its rail.
  INFO("theta(10 s) = " << x[0] / kDeg << " deg, ref " << m.ref.theta_d / kDeg);
  CHECK(std::abs(x[0] - m.ref.theta_d) < 1 * kDeg);
  CHECK(theta_max < m.ref.theta_d + 3 * kDeg);
  CHECK(theta_min > m.x0[0] - 1 * kDeg);
  CHECK(std::abs(x[aug::state::r_p1]) < 0.1);
  CHECK(x[aug::state::v1] > 0.1);
}

TEST_CASE("C API: a synthetic sequence with faults and a reset, bit-identical", "[capi]") {
  const Algorithm kind = GENERATE(Algorithm::stw, Algorithm::generalized);
  CAPTURE(kind == Algorithm::stw ? "stw" : "generalized");
  const Synthetic seq;
  const int n = 3000, reset_at = 2000;

  // One C++ controller and its C twin through the same sequence; update/reset/diagnostics/fault
  // are the C functions of that structure.
  auto run = [&](auto& cpp, auto& c, auto update, auto reset, auto diagnostics, auto fault) {
    Compare cmp;
    for (int k = 0; k < n; ++k) {
      if (k == reset_at) {
        cpp.reset();
        reset(&c);
      }
      float x[AUG_STATE_SIZE], u[2];
      aug_reference ref;
      float dt;
      seq.at(k, x, ref, dt);
      const ControlSample<F> s = cpp.update(to_state(x), cpp_ref(ref), dt);
      const int st = update(&c, x, &ref, dt, u);
      aug_diagnostics d;
      REQUIRE(diagnostics(&c, &d) == AUG_OK);
      // Diagnostics describe the last accepted sample: compare them on accepted samples only.
      cmp.add(s, st, u, d, st != AUG_HELD);
      if (k == seq.nan_at || k == seq.bad_dt_at) CHECK(st == AUG_HELD);
    }
    CHECK(cmp.mismatches == 0);
    CHECK(cmp.held == 2);
    CHECK(cmp.faulted == reset_at - seq.nan_at - 1 - 1);  // between the NaN and the reset
    CHECK(cmp.ok == n - (reset_at - seq.nan_at));
    CHECK(fault(&c) == 0);
  };

  SECTION("single loop (Table 3, nominal)") {
    auto made = SingleLoopController<F>::create(
        cpp_single_loop(aug::control::PaperScenario::nominal, kind));
    REQUIRE(made.ok());
    SingleLoopController<F> cpp = made.value();
    aug_single_loop_params p;
    aug_table3_single_loop(AUG_SCENARIO_NOMINAL, c_kind(kind), &p);
    aug_single_loop c;
    REQUIRE(aug_single_loop_init(&c, &p, nullptr) == AUG_OK);
    run(cpp, c, aug_single_loop_update, aug_single_loop_reset, aug_single_loop_diagnostics,
        aug_single_loop_fault);
  }
  SECTION("cascade (nominal.toml)") {
    auto made = CascadeController<F>::create(cpp_cascade(kind));
    REQUIRE(made.ok());
    CascadeController<F> cpp = made.value();
    aug_cascade_params q;
    aug_cascade_defaults(c_kind(kind), &q);
    aug_cascade c;
    REQUIRE(aug_cascade_init(&c, &q, nullptr) == AUG_OK);
    run(cpp, c, aug_cascade_update, aug_cascade_reset, aug_cascade_diagnostics, aug_cascade_fault);
  }
}

TEST_CASE("C API init errors carry the C++ Error", "[capi]") {
  aug_single_loop c;
  aug_error err{};
  aug_single_loop_params p;
  aug_table3_single_loop(AUG_SCENARIO_DISTURBANCE, AUG_ALGORITHM_GENERALIZED, &p);
  p.buoyancy.k1 = F(-2);
  REQUIRE(aug_single_loop_init(&c, &p, &err) == AUG_ERR_PARAM);
  CHECK(std::strcmp(err.field, "buoyancy.k1") == 0);
  CHECK(std::strcmp(err.reason, "must be positive and finite") == 0);
  CHECK(err.value == -2.0);
  CHECK(err.has_limit == 0);

  aug_table3_single_loop(AUG_SCENARIO_NOMINAL, AUG_ALGORITHM_STW, &p);
  p.m_b_min = F(1);
  p.m_b_max = F(0.5);
  REQUIRE(aug_single_loop_init(&c, &p, &err) == AUG_ERR_PARAM);
  CHECK(std::strcmp(err.field, "m_b_max") == 0);
  CHECK(err.has_limit == 1);
  CHECK(err.limit == 1.0);

  aug_cascade k;
  aug_cascade_params q;
  aug_cascade_defaults(AUG_ALGORITHM_STW, &q);
  q.nominal.K_q1 = F(50);  // the paper's anti-damping sign
  REQUIRE(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(std::strcmp(err.field, "K_q1") == 0);
  aug_cascade_defaults(AUG_ALGORITHM_STW, &q);
  q.r_p1_max = std::numeric_limits<F>::infinity();
  REQUIRE(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(std::strcmp(err.field, "r_p1_max") == 0);
  aug_cascade_defaults(AUG_ALGORITHM_STW, &q);
  q.filter_zeta = F(-1);
  REQUIRE(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(std::strcmp(err.field, "filter_zeta") == 0);
  const int five = 5;  // what a C caller can store in the enum (C++ may not cast it)
  std::memcpy(&q.discretisation, &five, sizeof five);
  REQUIRE(aug_cascade_init(&k, &q, &err) == AUG_ERR_PARAM);
  CHECK(std::strcmp(err.field, "discretisation") == 0);
}

TEST_CASE("C API: implicit discretisation and limits reach the C++ controller", "[capi]") {
  const Synthetic seq;
  auto cp =
      cpp_single_loop(aug::control::PaperScenario::parameter_variation, Algorithm::generalized);
  cp.pitch.algorithm.generalized.discretisation = aug::control::Discretisation::implicit;
  cp.buoyancy.algorithm.generalized.discretisation = aug::control::Discretisation::implicit;
  cp.pitch.input_gain = aug::control::InputGain::normalised;
  cp.pitch.w1_max = F(2);
  cp.buoyancy.u_b_max = F(0.02);
  cp.buoyancy.m_b_min = F(0);
  cp.buoyancy.m_b_max = F(1.06);
  cp.pitch.algorithm.generalized.limits.z_max = F(0.5);
  auto made = SingleLoopController<F>::create(cp);
  REQUIRE(made.ok());
  SingleLoopController<F> cpp = made.value();

  aug_single_loop_params p;
  aug_table3_single_loop(AUG_SCENARIO_PARAMETER_VARIATION, AUG_ALGORITHM_GENERALIZED, &p);
  p.discretisation = AUG_DISCRETISATION_IMPLICIT;
  p.input_gain = AUG_INPUT_GAIN_NORMALISED;
  p.w1_max = F(2);
  p.u_b_max = F(0.02);
  p.m_b_min = F(0);
  p.m_b_max = F(1.06);
  p.pitch.z_max = F(0.5);
  aug_single_loop c;
  REQUIRE(aug_single_loop_init(&c, &p, nullptr) == AUG_OK);
  Compare cmp;
  long saturated = 0;
  for (int k = 0; k < 900; ++k) {  // before the NaN sample
    float x[AUG_STATE_SIZE], u[2];
    aug_reference ref;
    float dt;
    seq.at(k, x, ref, dt);
    const ControlSample<F> s = cpp.update(to_state(x), cpp_ref(ref), dt);
    const int st = aug_single_loop_update(&c, x, &ref, dt, u);
    aug_diagnostics d;
    aug_single_loop_diagnostics(&c, &d);
    cmp.add(s, st, u, d, true);
    saturated += std::abs(u[0]) == F(2) || std::abs(u[1]) == F(0.02) || u[1] == F(0);
  }
  CHECK(cmp.mismatches == 0);
  CHECK(cmp.ok == 900);
  CHECK(saturated > 0);  // the limits are active in this sequence
}

// The return code says whether THIS sample was held; aug_*_fault() says whether a fault is latched.
// A refused sample is AUG_HELD even when a fault is already latched, including a refusal inside
// the controller (a finite but absurd state whose accelerations overflow), and a good sample
// after a latched fault is AUG_FAULTED.
TEST_CASE("C API: held and latched fault are reported apart", "[capi]") {
  const Manoeuvre m = manoeuvre();
  float x[AUG_STATE_SIZE], bad[AUG_STATE_SIZE], huge[AUG_STATE_SIZE];
  for (int i = 0; i < AUG_STATE_SIZE; ++i)
    x[i] = bad[i] = huge[i] = static_cast<F>(m.x0[i]);
  bad[AUG_THETA] = std::numeric_limits<F>::quiet_NaN();
  huge[AUG_V1] = F(3e38);
  const F dt = F(1e-3);

  auto run = [&](auto& c, auto update, auto fault, auto reset) {
    float u[2], good[2];
    for (int k = 0; k < 10; ++k)
      REQUIRE(update(&c, x, &m.ref, dt, good) == AUG_OK);
    CHECK(fault(&c) == 0);
    CHECK(update(&c, bad, &m.ref, dt, u) == AUG_HELD);
    CHECK(fault(&c) == 1);
    CHECK(same_bits(u[0], good[0]));  // the pitch loop refused (single loop: u_b is fresh)
    // Already latched: a refused input, then a refusal inside the controller, are still held.
    CHECK(update(&c, x, &m.ref, F(0), u) == AUG_HELD);
    CHECK(update(&c, huge, &m.ref, dt, u) == AUG_HELD);
    CHECK(same_bits(u[0], good[0]));  // the pitch loop refused (u_b may be fresh)
    // A good sample: computed, the fault still latched.
    CHECK(update(&c, x, &m.ref, dt, u) == AUG_FAULTED);
    CHECK(fault(&c) == 1);
    reset(&c);
    CHECK(fault(&c) == 0);
    CHECK(update(&c, x, &m.ref, dt, u) == AUG_OK);
    // And a first refusal inside the controller, with no fault latched before.
    CHECK(update(&c, huge, &m.ref, dt, u) == AUG_HELD);
    CHECK(fault(&c) == 1);
  };

  SECTION("single loop") {
    aug_single_loop_params p;
    aug_table3_single_loop(AUG_SCENARIO_NOMINAL, AUG_ALGORITHM_GENERALIZED, &p);
    aug_single_loop c;
    REQUIRE(aug_single_loop_init(&c, &p, nullptr) == AUG_OK);
    run(c, aug_single_loop_update, aug_single_loop_fault, aug_single_loop_reset);
  }
  SECTION("cascade") {
    aug_cascade_params q;
    aug_cascade_defaults(AUG_ALGORITHM_GENERALIZED, &q);
    aug_cascade c;
    REQUIRE(aug_cascade_init(&c, &q, nullptr) == AUG_OK);
    run(c, aug_cascade_update, aug_cascade_fault, aug_cascade_reset);
  }
}
