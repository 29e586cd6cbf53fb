// SPDX-License-Identifier: MIT
// The discrete super-twisting pitch law (aug/control/discrete_sliding_pitch_controller.hpp): the
// surface reproduces the LQI gain, k1 = k2 = 0 is the LQI, the implicit law does not chatter where
// the explicit one does, zero steady-state error under a constant unknown moment, stability at
// T = 0.25-8 s, anti-windup at the rail, float, and the nonlinear dive-to-climb manoeuvre at 1 s
// and 4 s beside the LQI on the same harness.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "aug/control/command_filter.hpp"
#include "aug/control/discrete_sliding_pitch_controller.hpp"
#include "glider_rk4.hpp"

using namespace aug;
using namespace aug::control;

// Own namespace: the executable is a unity build (tests/control/CMakeLists.txt).
namespace test_discrete_sliding_pitch {

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;
constexpr double pi = 3.14159265358979323846;

Trim<double> climb() {
  return compute_trim(GliderParameters<double>{}, 25 * deg, 0.3).value();
}

// The LQI weights of docs/autopilot-rate.md, the sliding law's default gains.
DiscreteSlidingDesign design_at(double T, MassModel mass = MassModel::command_filter) {
  DiscreteSlidingDesign d;
  d.lqi.T = T;
  d.lqi.trim = climb();
  d.lqi.mass = mass;
  d.lqi.q_theta = T <= 0.25 ? 1e2 : (T <= 1 ? 1e3 : 1e4);
  d.lqi.q_integral = 1e3;
  d.lqi.r = 1e2;
  return d;
}

struct Run {
  double settle = 0;       // last time outside 2 % of the step [s]
  double final_error = 0;  // |theta - theta_d| at the end [rad]
  double late_travel = 0;  // command travel over the last 60 s [m]
  double late_rms = 0;     // pitch error RMS over the last 60 s [rad]
  double overshoot = 0;    // peak past the reference, fraction of the step
  bool at_rail = false;
};

// The linear sampled plant (deviations from the trim) under controller c: reference step `step`
// [rad]; the plant sees r = r_c + offset + sine_amp sin(2 pi t / 60 s) [m], a moment the model
// does not know. `trace(k, r_c)` sees every command.
template <class Ctl, class Trace>
Run fly_linear(Ctl& c, const SampledPitchModel& m, double step, double duration, double offset,
               double sine_amp, Trace&& trace) {
  using S = typename Ctl::State::Scalar;
  const int np = m.n - 1;
  const Trim<double>& t = m.trim;
  Eigen::Matrix<double, 6, 1> y = Eigen::Matrix<double, 6, 1>::Zero();
  PitchReference<S> ref;
  ref.theta_d = S(t.theta + step);
  Run out;
  const int n = static_cast<int>(duration / m.T);
  double prev = 0, sq = 0;
  int late = 0;
  for (int k = 0; k < n; ++k) {
    GliderState<double> x = t.state();
    x[state::theta] += y[0];
    x[state::omega2] = y[1];
    x[state::v1] += y[2];
    x[state::v3] += y[3];
    if (np == 6) {
      x[state::r_p1] += y[4];
      x[state::r_p1_dot] = y[5];
    }
    const auto s = c.update(x.cast<S>(), ref);
    trace(k, double(s.r_c));
    const double u = double(s.r_c) - t.r_p1;
    const double e = y[0] - step;
    if (step != 0 && std::abs(e) > 0.02 * std::abs(step)) out.settle = (k + 1) * m.T;
    out.final_error = std::abs(e);
    if (step != 0) out.overshoot = std::max(out.overshoot, y[0] / step - 1);
    out.at_rail = out.at_rail || s.at_rail;
    if ((k + 1) * m.T > duration - 60) {
      out.late_travel += std::abs(u - prev);
      sq += e * e;
      ++late;
    }
    prev = u;
    const double d = offset + sine_amp * std::sin(2 * pi * k * m.T / 60.0);
    const Eigen::Matrix<double, 6, 1> yn =
        m.Ad.topLeftCorner<6, 6>() * y + m.Bd.head<6>() * (u + d);
    y = yn;
  }
  out.late_rms = late ? std::sqrt(sq / late) : 0;
  return out;
}

template <class Ctl>
Run fly_linear(Ctl& c, const SampledPitchModel& m, double step, double duration, double offset = 0,
               double sine_amp = 0) {
  return fly_linear(c, m, step, duration, offset, sine_amp, [](int, double) {});
}

// The gain and surface on the model's n states (the integral last).
Eigen::RowVectorXd on_model(const Eigen::Matrix<double, 1, kSampledPitchStates>& g, int n) {
  Eigen::RowVectorXd r(n);
  r.head(n - 1) = g.head(n - 1);
  r[n - 1] = g[kSampledPitchStates - 1];
  return r;
}

}  // namespace

TEST_CASE("discrete sliding: the surface reproduces the LQI gain", "[dsmc]") {
  for (const MassModel mass : {MassModel::command_filter, MassModel::held}) {
    for (const double T : {0.25, 1.0, 4.0, 8.0}) {
      CAPTURE(T, int(mass));
      const auto r = design_discrete_sliding<double>(design_at(T, mass));
      REQUIRE(r.ok());
      const auto& d = r.value();
      const int n = d.lqi.model.n;
      const Eigen::MatrixXd Ad = d.lqi.model.Ad.topLeftCorner(n, n);
      const Eigen::VectorXd Bd = d.lqi.model.Bd.head(n);
      const Eigen::RowVectorXd K = on_model(d.params.lqi.K, n);
      const Eigen::RowVectorXd C = on_model(d.params.C, n);
      const double lambda = d.params.lambda;
      // C is a left eigenvector of the LQI closed loop, scaled to C Bd = 1 ...
      CHECK(C.dot(Bd) == Approx(1.0).epsilon(1e-12));
      const Eigen::MatrixXd Acl = Ad - Bd * K;
      CHECK((C * Acl - lambda * C).cwiseAbs().maxCoeff() < 1e-10 * C.cwiseAbs().maxCoeff());
      // ... so K = (C Bd)^-1 C (Ad - lambda I): s[k+1] = lambda s[k] is the LQI.
      const Eigen::RowVectorXd Kc = C * (Ad - lambda * Eigen::MatrixXd::Identity(n, n));
      CHECK((Kc - K).cwiseAbs().maxCoeff() < 1e-10 * K.cwiseAbs().maxCoeff());
      CHECK(d.identity_error < 1e-10);
      // Not the speed mode exp(-0.025 T), which the input hardly reaches.
      CHECK(std::abs(lambda - std::exp(-0.025 * T)) > 1e-2);
      CHECK(d.input_reach >= 0.1);
      CHECK(std::abs(lambda) < 1);
      // Without the input-reach bound the slowest moved pole is taken (the -0.34 1/s mode).
      DiscreteSlidingDesign w = design_at(T, mass);
      w.min_input_reach = 0;
      const auto rw = design_discrete_sliding<double>(w);
      REQUIRE(rw.ok());
      CHECK(rw.value().params.lambda >= lambda);
      CHECK(rw.value().params.lambda < std::exp(-0.025 * T) - 1e-2);
    }
  }
  // The chosen poles (command-filter model): the slowest with |C Bd| >= 0.1 ||C|| ||Bd||.
  CHECK(design_discrete_sliding<double>(design_at(1.0)).value().params.lambda ==
        Approx(0.3778).margin(1e-4));
  CHECK(design_discrete_sliding<double>(design_at(4.0)).value().params.lambda ==
        Approx(0.3032).margin(1e-4));
}

TEST_CASE("discrete sliding: k1 = k2 = 0 is the LQI", "[dsmc]") {
  for (const MassModel mass : {MassModel::command_filter, MassModel::held}) {
    for (const double T : {0.25, 1.0, 4.0}) {
      CAPTURE(T, int(mass));
      DiscreteSlidingDesign d = design_at(T, mass);
      d.k1 = 0;
      d.k2 = 0;
      const auto r = design_discrete_sliding<double>(d);
      REQUIRE(r.ok());
      auto smc = DiscreteSlidingPitchController<double>::create(r.value().params).value();
      auto lqi = LqiPitchController<double>::create(r.value().params.lqi).value();
      std::vector<double> a, b;
      a.reserve(1000);
      b.reserve(1000);
      const auto& m = r.value().lqi.model;
      fly_linear(lqi, m, 1 * deg, 200, 1e-3, 1e-3, [&](int, double rc) { a.push_back(rc); });
      fly_linear(smc, m, 1 * deg, 200, 1e-3, 1e-3, [&](int, double rc) { b.push_back(rc); });
      REQUIRE(a.size() == b.size());
      double diff = 0;
      for (std::size_t k = 0; k < a.size(); ++k)
        diff = std::max(diff, std::abs(a[k] - b[k]));
      CHECK(diff <= 1e-12);
      CHECK(smc.z() == 0.0);
    }
  }
}

TEST_CASE("discrete sliding: the implicit law is deadbeat, the explicit one chatters", "[dsmc]") {
  // Command travel over the last 60 s of 400 s after a 1 deg step (linear sampled model).
  // Measured: implicit 2e-7 mm/min at 0.25, 1 and 4 s (the slow speed mode's remainder);
  // explicit 170, 716 and 2,060 mm/min.
  for (const double T : {0.25, 1.0, 4.0}) {
    CAPTURE(T);
    DiscreteSlidingDesign d = design_at(T);
    const auto ri = design_discrete_sliding<double>(d);
    d.discretisation = SlidingDiscretisation::explicit_euler;
    const auto re = design_discrete_sliding<double>(d);
    REQUIRE(ri.ok());
    REQUIRE(re.ok());
    auto imp = DiscreteSlidingPitchController<double>::create(ri.value().params).value();
    auto exp = DiscreteSlidingPitchController<double>::create(re.value().params).value();
    const auto& m = ri.value().lqi.model;
    const Run a = fly_linear(imp, m, 1 * deg, 400);
    const Run b = fly_linear(exp, m, 1 * deg, 400);
    CHECK(a.late_travel < 1e-9);  // < 1e-6 mm/min
    CHECK(a.final_error < 1e-10 * deg);
    CHECK(imp.last().on_surface);
    CHECK(b.late_travel > 0.1e-3);  // > 0.1 mm/min, in fact >= 170
    CHECK(b.late_travel > 1e5 * a.late_travel);
    CHECK_FALSE(exp.last().on_surface);
  }
}

TEST_CASE("discrete sliding: stable at 0.25-8 s, zero error under a constant moment", "[dsmc]") {
  // 1 deg step settling (2 %), measured: 4.25 / 6 / 8 / 16 s; the LQI 4.25 / 5 / 16 / 24 s.
  struct Case {
    double T, settle_max;
  };
  for (const MassModel mass : {MassModel::command_filter, MassModel::held}) {
    for (const Case c : {Case{0.25, 6.0}, Case{1.0, 8.0}, Case{4.0, 20.0}, Case{8.0, 32.0}}) {
      CAPTURE(c.T, int(mass));
      const auto r = design_discrete_sliding<double>(design_at(c.T, mass));
      REQUIRE(r.ok());
      const auto& d = r.value();
      const int n = d.lqi.model.n;
      // On the surface (s+ = 0) the closed loop is Ad - Bd (K + lambda C): the LQI's poles with
      // lambda moved to 0.
      const Eigen::MatrixXd Ad = d.lqi.model.Ad.topLeftCorner(n, n);
      const Eigen::VectorXd Bd = d.lqi.model.Bd.head(n);
      const Eigen::RowVectorXd F =
          on_model(d.params.lqi.K, n) + d.params.lambda * on_model(d.params.C, n);
      const Eigen::MatrixXd Acl = Ad - Bd * F;
      const auto ev = Eigen::EigenSolver<Eigen::MatrixXd>(Acl).eigenvalues();
      CHECK(ev.cwiseAbs().maxCoeff() < 1.0);
      CHECK(ev.cwiseAbs().minCoeff() < 1e-6);
      auto c1 = DiscreteSlidingPitchController<double>::create(d.params).value();
      const Run s = fly_linear(c1, d.lqi.model, 1 * deg, 400);
      CHECK(s.settle <= c.settle_max);
      CHECK(s.final_error < 1e-9 * deg);
      CHECK_FALSE(s.at_rail);
      // The mass 2 mm off its command: the integral takes the error to zero.
      auto c2 = DiscreteSlidingPitchController<double>::create(d.params).value();
      const Run o = fly_linear(c2, d.lqi.model, 1 * deg, 600, 2e-3);
      CHECK(o.final_error < 1e-8 * deg);
      CHECK(o.late_travel < 1e-9);
    }
  }
}

TEST_CASE("discrete sliding: slow sinusoidal moment, pitch error RMS beside the LQI", "[dsmc]") {
  // A 2 mm (mass-equivalent) moment with a 60 s period on the linear sampled model, RMS over the
  // last 60 s of 600 s. Measured (deg), LQI / sliding: 0.0039 / 0.0022 (0.25 s), 0.0136 / 0.0085
  // (1 s), 0.207 / 0.152 (4 s).
  for (const double T : {0.25, 1.0, 4.0}) {
    const auto r = design_discrete_sliding<double>(design_at(T));
    REQUIRE(r.ok());
    auto smc = DiscreteSlidingPitchController<double>::create(r.value().params).value();
    auto lqi = LqiPitchController<double>::create(r.value().params.lqi).value();
    const Run a = fly_linear(lqi, r.value().lqi.model, 0, 600, 0, 2e-3);
    const Run b = fly_linear(smc, r.value().lqi.model, 0, 600, 0, 2e-3);
    std::printf("sine 60 s, T = %.2f s: pitch error RMS LQI %.4f deg, sliding %.4f deg\n", T,
                a.late_rms / deg, b.late_rms / deg);
    CAPTURE(T, a.late_rms / deg, b.late_rms / deg);
    CHECK(b.late_rms < a.late_rms);
    CHECK(b.late_rms < (T <= 1 ? 0.02 : 0.3) * deg);
  }
}

TEST_CASE("discrete sliding: anti-windup at the rail", "[dsmc]") {
  SECTION("the integral and z are frozen while pushing into the rail") {
    DiscreteSlidingParams<double> p;
    p.lqi.T = 2.0;
    p.lqi.K[6] = -0.01;  // the LQI part: r_c = 0.01 q
    p.lqi.r_p1_max = 0.02;
    p.C[0] = -1.0;  // s = -e (the units do not matter here)
    p.lambda = 0.5;
    p.k1 = 0;
    p.k2 = 0.001;  // outside |w| <= T^2 k2 = 4e-3, z moves by T k2 = 2e-3 per update
    auto c = DiscreteSlidingPitchController<double>::create(p).value();
    GliderState<double> x = GliderState<double>::Zero();
    PitchReference<double> ref;
    x[state::theta] = -0.5;  // e = -0.5, s = 0.5
    DiscreteSlidingSample<double> s{};
    for (int k = 0; k < 10; ++k)
      s = c.update(x, ref);
    // u = 0.01 q + (s+ - lambda s) = 0.01 q + 2 z - 4e-3: -0.004, -0.018, then -0.032, past the
    // rail; from there q (T e = -1) and z (-2e-3) would push it further and are frozen.
    CHECK(s.r_c == -0.02);
    CHECK(s.at_rail);
    CHECK_FALSE(s.integrating);
    CHECK(c.integral() == Approx(-2.0));
    CHECK(c.z() == Approx(-4e-3));
    x[state::theta] = 0.5;  // the error turns: both come off at once (u still past the rail)
    s = c.update(x, ref);
    CHECK(s.at_rail);
    CHECK(s.integrating);
    CHECK(c.integral() == Approx(-1.0));
    CHECK(c.z() == Approx(-2e-3));
  }
  SECTION("a large step on a short rail settles") {
    const auto r = design_discrete_sliding<double>(design_at(1.0));
    REQUIRE(r.ok());
    DiscreteSlidingParams<double> p = r.value().params;
    p.lqi.r_p1_max = std::abs(r.value().lqi.model.trim.r_p1) + 3e-3;
    auto c = DiscreteSlidingPitchController<double>::create(p).value();
    const Run s = fly_linear(c, r.value().lqi.model, 2 * deg, 600);
    CHECK(s.at_rail);
    CHECK(s.final_error < 1e-8 * deg);
    CHECK(s.overshoot < 0.8);
  }
}

TEST_CASE("discrete sliding: refusals, bumpless start, float", "[dsmc]") {
  const auto r = design_discrete_sliding<double>(design_at(4.0));
  REQUIRE(r.ok());
  auto c = DiscreteSlidingPitchController<double>::create(r.value().params).value();
  const Trim<double> t = climb();
  PitchReference<double> ref;
  ref.theta_d = t.theta;
  GliderState<double> x = t.state();
  x[state::theta] -= 3 * deg;
  x[state::r_p1] += 4e-3;
  REQUIRE(c.bumpless_start(x, ref).ok());
  const DiscreteSlidingSample<double> first = c.update(x, ref);
  CHECK(first.r_c == Approx(x[state::r_p1]).margin(1e-12));
  x[state::v1] = std::nan("");
  const DiscreteSlidingSample<double> bad = c.update(x, ref);
  CHECK(bad.held);
  CHECK(bad.fault);
  CHECK(bad.r_c == first.r_c);
  CHECK_FALSE(c.bumpless_start(x, ref).ok());
  c.reset();
  CHECK_FALSE(c.fault());
  CHECK(c.z() == 0.0);

  DiscreteSlidingParams<double> p = r.value().params;
  p.lambda = 1.0;
  CHECK(std::string(DiscreteSlidingPitchController<double>::create(p).error().field) == "lambda");
  p = r.value().params;
  p.k2 = -1;
  CHECK(std::string(p.validate().error().field) == "k2");
  p = r.value().params;
  p.C[3] = std::nan("");
  CHECK(std::string(p.validate().error().field) == "C");
  p = r.value().params;
  p.lqi.T = 0;
  CHECK(std::string(p.validate().error().field) == "T");
  DiscreteSlidingDesign d = design_at(1.0);
  d.k1 = -1;
  CHECK(std::string(design_discrete_sliding<double>(d).error().field) == "k1");
  d = design_at(1.0);
  d.min_input_reach = 0.99;  // no real pole reaches that far
  CHECK(std::string(design_discrete_sliding<double>(d).error().field) == "min_input_reach");
  d = design_at(1.0);
  d.lqi.r = 0;
  CHECK(std::string(design_discrete_sliding<double>(d).error().field) == "r");

  for (const double T : {1.0, 4.0}) {
    CAPTURE(T);
    const auto rd = design_discrete_sliding<double>(design_at(T));
    const auto rf = design_discrete_sliding<float>(design_at(T));
    REQUIRE(rd.ok());
    REQUIRE(rf.ok());
    CHECK(double(rf.value().params.lambda) == Approx(rd.value().params.lambda).epsilon(1e-6));
    auto cd = DiscreteSlidingPitchController<double>::create(rd.value().params).value();
    auto cf = DiscreteSlidingPitchController<float>::create(rf.value().params).value();
    const Run sd = fly_linear(cd, rd.value().lqi.model, 1 * deg, 200);
    const Run sf = fly_linear(cf, rd.value().lqi.model, 1 * deg, 200);
    CHECK(std::abs(sf.settle - sd.settle) <= T);
    CHECK(sf.final_error < 1e-5 * deg + 1e-6);
  }
}

namespace {
struct Flight {
  double settle = 0;       // last time |theta - theta_d| > 0.1 deg [s]
  double late_error = 0;   // max |theta - theta_d| over the last 20 s [rad]
  double late_travel = 0;  // mass travel over the last 20 s [m]
  double max_command = 0;  // max |r_c| [m]
  double final_r_p1 = 0;   // [m]
};

// test_lqi_nonlinear.cpp's harness: RK4 at 1 ms, -25 deg dive to +25 deg climb, r_c held between
// samples, the mass through the command filter and a stand-in inner loop, ballast at 0.025 kg/s.
template <class Ctl>
Flight fly_nonlinear(Ctl& c, const LqiDesign& d, double duration) {
  const GliderParameters<double> gp;
  const GliderModel<double> plant(gp);
  const Trim<double> from = compute_trim(gp, -25 * deg, 0.3).value();
  const Trim<double>& to = d.trim;
  const CommandFilter<double> filter{d.filter};
  GliderState<double> x = from.state();
  FilterState<double> fs{x[state::r_p1], 0.0};
  PitchReference<double> ref;
  ref.theta_d = to.theta;
  const double dt = 1e-3;
  const long per_sample = std::lround(d.T / dt), n = std::lround(duration / dt);
  double r_c = x[state::r_p1];
  Flight out;
  for (long k = 0; k < n; ++k) {
    if (k % per_sample == 0) {
      const auto s = c.update(x, ref);
      REQUIRE_FALSE(s.held);
      r_c = s.r_c;
      out.max_command = std::max(out.max_command, std::abs(r_c));
    }
    const double w1 = filter.acceleration(fs, r_c) + 400 * (fs.r - x[state::r_p1]) +
                      40 * (fs.r_dot - x[state::r_p1_dot]);
    const double u_b = std::max(-0.025, std::min(0.025, 0.5 * (to.m_b - x[state::m_b])));
    fs = filter.step(fs, r_c, dt);
    const double r_before = x[state::r_p1];
    x = test::rk4_step(plant, x, GliderInput<double>(w1, u_b), dt);
    const double e = std::abs(x[state::theta] - to.theta);
    if (e > 0.1 * deg) out.settle = (k + 1) * dt;
    if ((k + 1) * dt > duration - 20) {
      out.late_error = std::max(out.late_error, e);
      out.late_travel += std::abs(x[state::r_p1] - r_before);
    }
  }
  out.final_r_p1 = x[state::r_p1];
  return out;
}
}  // namespace

TEST_CASE("discrete sliding on the nonlinear glider: dive to climb at T = 1 s and 4 s",
          "[dsmc][nonlinear]") {
  // Measured, sliding / LQI on the same runs: settling 9.97 / 9.40 s (T = 1 s), 17.55 / 23.82 s
  // (T = 4 s); in the last 20 s of 90 s the error is below 1.3e-5 / 1.5e-4 deg and the mass
  // moves 0.005-0.006 mm/min.
  struct Case {
    double T, settle_max, error_max;
  };
  const Trim<double> to = climb();
  for (const Case c : {Case{1.0, 12.0, 1e-4 * deg}, Case{4.0, 21.0, 1e-3 * deg}}) {
    CAPTURE(c.T);
    const DiscreteSlidingDesign d = design_at(c.T);
    const auto r = design_discrete_sliding<double>(d);
    REQUIRE(r.ok());
    auto smc = DiscreteSlidingPitchController<double>::create(r.value().params).value();
    auto lqi = LqiPitchController<double>::create(r.value().params.lqi).value();
    const Flight f = fly_nonlinear(smc, d.lqi, 90);
    const Flight g = fly_nonlinear(lqi, d.lqi, 90);
    std::printf("nonlinear T = %.0f s: settle sliding %.2f s, LQI %.2f s\n", c.T, f.settle,
                g.settle);
    CHECK(f.settle <= c.settle_max);
    CHECK(f.settle >= 4.0);
    CHECK(f.late_error < c.error_max);
    CHECK(f.late_travel < 0.05e-3 / 3);  // < 0.05 mm/min
    CHECK(f.max_command <= 0.1);
    CHECK(f.final_r_p1 == Approx(to.r_p1).margin(1e-5));
    if (c.T == 4.0) CHECK(f.settle < g.settle);
  }
}

}  // namespace test_discrete_sliding_pitch
