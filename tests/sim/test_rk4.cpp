// SPDX-License-Identifier: MIT
#include "aug/sim/rk4.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ostream>
#include <type_traits>

namespace {

using aug::sim::Rk4;

// x' = -x + sin t, x(0) = x0: x(t) = (sin t - cos t) / 2 + (x0 + 1/2) e^{-t}.
template <class Scalar>
struct Forced {
  using State = Eigen::Matrix<Scalar, 1, 1>;
  void operator()(const State& x, State& dxdt, Scalar t) const noexcept {
    dxdt[0] = -x[0] + std::sin(t);
  }
  // x(0) = 1
  static double exact(double t) { return 0.5 * (std::sin(t) - std::cos(t)) + 1.5 * std::exp(-t); }
};

// Damped oscillator q'' + 2 zeta w q' + w^2 q = 0, state (q, q').
template <class Scalar>
struct Damped {
  using State = Eigen::Matrix<Scalar, 2, 1>;
  Scalar w = Scalar(1);
  Scalar zeta = Scalar(0.2);
  void operator()(const State& x, State& dxdt, Scalar /*t*/) const noexcept {
    dxdt[0] = x[1];
    dxdt[1] = -w * w * x[0] - Scalar(2) * zeta * w * x[1];
  }
  // q(0) = 1, q'(0) = 0.
  double exact(double t) const {
    const double wd = double(w) * std::sqrt(1.0 - double(zeta) * double(zeta));
    const double s = double(zeta) * double(w);
    return std::exp(-s * t) * (std::cos(wd * t) + s / wd * std::sin(wd * t));
  }
};

// Largest error at the sample times k Ts, k = 1..T/Ts, with m RK4 substeps per sample (dt = Ts/m).
// The sup over a trajectory does not pass through zero the way the error at one time can.
template <class System>
double sup_error(const System& sys, typename System::State x, double T, double Ts, int m) {
  using Scalar = typename System::State::Scalar;
  const Rk4<typename System::State> rk4;
  double worst = 0.0;
  for (int k = 0; k * Ts < T - 1e-9; ++k) {
    REQUIRE(rk4.integrate_n(sys, x, Scalar(k * Ts), Scalar((k + 1) * Ts), m).ok());
    worst = std::max(worst, std::abs(double(x[0]) - sys.exact((k + 1) * Ts)));
  }
  return worst;
}

struct Orders {
  double e[3];
  double p1, p2;
};

// Errors at dt, dt/2, dt/4 and the observed orders log2(e(dt)/e(dt/2)), log2(e(dt/2)/e(dt/4)).
template <class System>
Orders observed_orders(const System& sys, const typename System::State& x0, double T, double Ts,
                       int m) {
  Orders o{};
  for (int i = 0; i < 3; ++i)
    o.e[i] = sup_error(sys, x0, T, Ts, m << i);
  o.p1 = std::log2(o.e[0] / o.e[1]);
  o.p2 = std::log2(o.e[1] / o.e[2]);
  return o;
}

std::ostream& operator<<(std::ostream& os, const Orders& o) {
  return os << "errors " << o.e[0] << " " << o.e[1] << " " << o.e[2] << ", orders " << o.p1 << " "
            << o.p2;
}

}  // namespace

TEST_CASE("RK4 one step reproduces the 4th-order Taylor polynomial of x' = x") {
  using State = Eigen::Matrix<double, 1, 1>;
  auto grow = [](const State& x, State& dxdt, double) { dxdt = x; };
  const Rk4<State> rk4;
  for (double h : {0.5, 0.1, -0.3}) {
    State x;
    x << 2.0;
    rk4.do_step(grow, x, 0.0, h);
    const double taylor = 2.0 * (1 + h + h * h / 2 + h * h * h / 6 + h * h * h * h / 24);
    CHECK(x[0] == Approx(taylor).epsilon(1e-15));
  }
}

TEST_CASE("RK4 is exact for x' = 3 t^2 over several steps (time arguments are right)") {
  using State = Eigen::Matrix<double, 1, 1>;
  auto quad = [](const State&, State& dxdt, double t) { dxdt[0] = 3 * t * t; };
  auto cubic = [](const State&, State& dxdt, double t) { dxdt[0] = 4 * t * t * t; };
  const Rk4<State> rk4;
  State x = State::Zero();
  REQUIRE(rk4.integrate_n(quad, x, 1.0, 3.0, 5).ok());
  CHECK(x[0] == Approx(27.0 - 1.0).epsilon(1e-14));
  x.setZero();
  REQUIRE(rk4.integrate_n(cubic, x, 0.5, 2.0, 3).ok());  // Simpson's rule is exact for cubics
  CHECK(x[0] == Approx(16.0 - 0.0625).epsilon(1e-14));
}

TEST_CASE("RK4 converges with order 4 (double)") {
  const Eigen::Matrix<double, 1, 1> x0(1.0);
  const Orders forced = observed_orders(Forced<double>{}, x0, 10.0, 0.5, 4);
  const Orders damped =
      observed_orders(Damped<double>{}, Damped<double>::State(1, 0), 10.0, 0.5, 4);
  Damped<double> fast;
  fast.w = 2 * 3.14159265358979323846;
  fast.zeta = 0.1;
  const Orders fast_o = observed_orders(fast, Damped<double>::State(1, 0), 2.0, 0.25, 16);
  INFO("x' = -x + sin t, dt = 0.125/0.0625/0.03125: " << forced);
  INFO("damped oscillator w = 1, zeta = 0.2, same dt: " << damped);
  INFO("damped oscillator w = 2 pi, zeta = 0.1, dt = 1/64..1/256: " << fast_o);
  CHECK(forced.e[0] < 1e-5);
  for (const Orders& o : {forced, damped, fast_o}) {
    CHECK(o.p1 >= 3.8);
    CHECK(o.p1 <= 4.2);
    CHECK(o.p2 >= 3.8);
    CHECK(o.p2 <= 4.2);
  }
}

TEST_CASE("RK4 converges with order 4 in float") {
  // Coarse steps so truncation error stays well above float rounding (~1e-7).
  const Orders forced = observed_orders(Forced<float>{}, Forced<float>::State(1.0f), 10.0, 0.5, 2);
  const Orders damped = observed_orders(Damped<float>{}, Damped<float>::State(1, 0), 10.0, 0.5, 1);
  INFO("float x' = -x + sin t, dt = 0.25/0.125/0.0625: " << forced);
  INFO("float damped oscillator, dt = 0.5/0.25/0.125: " << damped);
  for (const Orders& o : {forced, damped}) {
    CHECK(o.p1 >= 3.8);
    CHECK(o.p1 <= 4.2);
    CHECK(o.p2 >= 3.8);
    CHECK(o.p2 <= 4.2);
  }
  // and float follows the double trajectory to float accuracy
  const double e_double = sup_error(Damped<double>{}, Damped<double>::State(1, 0), 10.0, 0.5, 4);
  CHECK(std::abs(damped.e[2] - e_double) < 1e-6);
}

TEST_CASE("RK4 integrate() picks the fewest steps no longer than max_dt") {
  using State = Eigen::Matrix<double, 1, 1>;
  int calls = 0;
  auto counted = [&calls](const State& x, State& dxdt, double) {
    ++calls;
    dxdt = -x;
  };
  const Rk4<State> rk4;
  State x;
  x << 1.0;
  auto r = rk4.integrate(counted, x, 0.0, 1.0, 0.1);  // 1.0 / 0.1 rounds to 10.000000000000002
  REQUIRE(r.ok());
  CHECK(r.value() == 10);
  CHECK(calls == 40);
  r = rk4.integrate(counted, x, 0.0, 1.0, 0.3);
  REQUIRE(r.ok());
  CHECK(r.value() == 4);
  r = rk4.integrate(counted, x, 2.0, 2.0, 0.3);
  REQUIRE(r.ok());
  CHECK(r.value() == 0);
  CHECK(calls == 56);

  // the step count gives the same answer as integrate_n
  State a, b;
  a << 1.0;
  b << 1.0;
  REQUIRE(rk4.integrate(counted, a, 0.0, 1.0, 0.07).value() == 15);
  REQUIRE(rk4.integrate_n(counted, b, 0.0, 1.0, 15).ok());
  CHECK(a[0] == b[0]);
  CHECK(a[0] == Approx(std::exp(-1.0)).epsilon(1e-6));
}

TEST_CASE("RK4 refuses bad arguments, naming them, and leaves x untouched") {
  using State = Eigen::Matrix<double, 2, 1>;
  auto sys = [](const State& x, State& dxdt, double) { dxdt = -x; };
  const Rk4<State> rk4;
  State x(1.0, 2.0);
  const State x0 = x;
  auto bad_dt = rk4.integrate(sys, x, 0.0, 1.0, 0.0);
  REQUIRE_FALSE(bad_dt.ok());
  CHECK(std::strcmp(bad_dt.error().field, "max_dt") == 0);
  auto nan_dt = rk4.integrate(sys, x, 0.0, 1.0, std::nan(""));
  REQUIRE_FALSE(nan_dt.ok());
  CHECK(std::strcmp(nan_dt.error().field, "max_dt") == 0);
  auto backwards = rk4.integrate(sys, x, 1.0, 0.0, 0.1);
  REQUIRE_FALSE(backwards.ok());
  CHECK(std::strcmp(backwards.error().field, "t1") == 0);
  CHECK(backwards.error().has_limit);
  CHECK(backwards.error().limit == 1.0);
  auto no_steps = rk4.integrate_n(sys, x, 0.0, 1.0, 0);
  REQUIRE_FALSE(no_steps.ok());
  CHECK(std::strcmp(no_steps.error().field, "n") == 0);
  auto inf_t0 = rk4.integrate_n(sys, x, -HUGE_VAL, 1.0, 3);
  REQUIRE_FALSE(inf_t0.ok());
  CHECK(std::strcmp(inf_t0.error().field, "t0") == 0);
  CHECK(x == x0);
}

namespace {
struct Throwing {
  void operator()(const Eigen::Vector2d& x, Eigen::Vector2d& dxdt, double) const { dxdt = x; }
};
}  // namespace

TEST_CASE("RK4 is noexcept exactly when the system is") {
  const Rk4<Eigen::Vector2d> rk4;
  Eigen::Vector2d x(1.0, 0.0);
  auto nothrow = [](const Eigen::Vector2d& v, Eigen::Vector2d& d, double) noexcept { d = -v; };
  static_assert(noexcept(rk4.do_step(nothrow, x, 0.0, 0.1)), "noexcept system, noexcept step");
  static_assert(noexcept(rk4.integrate_n(nothrow, x, 0.0, 1.0, 10)), "noexcept integrate_n");
  static_assert(!noexcept(rk4.do_step(Throwing{}, x, 0.0, 0.1)), "throwing system propagates");
  static_assert(std::is_same<Rk4<Eigen::Vector2f>::Scalar, float>::value, "Scalar follows State");
  rk4.do_step(nothrow, x, 0.0, 0.1);
  CHECK(x[0] == Approx(std::exp(-0.1)).epsilon(1e-6));
}
