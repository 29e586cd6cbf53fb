// SPDX-License-Identifier: MIT
#include "aug/sim/cvode_stepper.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "aug/sim/rk4.hpp"

namespace {

using aug::sim::CvodeMethod;
using aug::sim::CvodeOptions;
using aug::sim::CvodeResult;
using aug::sim::CvodeStepper;
using aug::sim::Rk4;

using State1 = Eigen::Matrix<double, 1, 1>;
using State2 = Eigen::Matrix<double, 2, 1>;

// x' = -x + sin t: x(t) = (sin t - cos t) / 2 + (x0 + 1/2) e^{-t}.
struct Forced {
  double max_t = -std::numeric_limits<double>::infinity();
  int calls = 0;
  void operator()(const State1& x, State1& dxdt, double t) {
    max_t = std::max(max_t, t);
    ++calls;
    dxdt[0] = -x[0] + std::sin(t);
  }
};
double forced_exact(double x0, double t0, double t) {
  const double c = x0 - 0.5 * (std::sin(t0) - std::cos(t0));
  return 0.5 * (std::sin(t) - std::cos(t)) + c * std::exp(-(t - t0));
}

// Damped oscillator with a zero-order-held input: q'' + 2 zeta w q' + w^2 q = w^2 u.
struct Plant {
  const double* u;  // captured input, changed between samples by the "controller"
  void operator()(const State2& x, State2& dxdt, double) const {
    const double w = 3.0, zeta = 0.2;
    dxdt[0] = x[1];
    dxdt[1] = w * w * (*u - x[0]) - 2 * zeta * w * x[1];
  }
};

bool named(const CvodeResult& r, const char* name) {
  return std::strcmp(r.flag_name, name) == 0;
}

double forced_error(const CvodeOptions& o, double t1) {
  CvodeStepper<1> cv(o);
  REQUIRE(cv.ok());
  State1 x;
  x << 1.0;
  Forced sys;
  const CvodeResult r = cv.integrate(sys, x, 0.0, t1);
  INFO(r.flag_name << " " << r.message);
  REQUIRE(r.ok());
  CHECK(r.t == t1);
  return std::abs(x[0] - forced_exact(1.0, 0.0, t1));
}

}  // namespace

TEST_CASE("CVODE matches the known solution within its tolerances (BDF and Adams)") {
  for (CvodeMethod method : {CvodeMethod::bdf, CvodeMethod::adams}) {
    const char* label = method == CvodeMethod::bdf ? "BDF" : "Adams";
    CvodeOptions tight, loose;
    tight.method = loose.method = method;
    tight.rtol = 1e-10;
    tight.atol = 1e-12;
    loose.rtol = 1e-4;
    loose.atol = 1e-6;
    const double err_tight = forced_error(tight, 10.0);
    const double err_loose = forced_error(loose, 10.0);
    INFO(label << ": |error| at t = 10 with rtol 1e-10: " << err_tight
               << ", rtol 1e-4: " << err_loose);
    CHECK(err_tight < 1e-8);
    CHECK(err_loose < 1e-2);
    // the tolerances are really applied: loosening them by 1e6 costs accuracy
    CHECK(err_loose > 100 * err_tight);
  }
}

TEST_CASE("CVODE stops at t1 exactly and never evaluates the system beyond it") {
  CvodeStepper<1> cv;
  State1 x;
  x << 1.0;
  Forced sys;
  const double t1 = 1.2345678;
  const CvodeResult r = cv.integrate(sys, x, 0.0, t1);
  REQUIRE(r.ok());
  CHECK((named(r, "CV_TSTOP_RETURN") || named(r, "CV_SUCCESS")));
  CHECK(r.t == t1);
  CHECK(sys.max_t <= t1);
  CHECK(r.steps > 1);
  CHECK(x[0] == Approx(forced_exact(1.0, 0.0, t1)).epsilon(1e-7));

  // t1 == t0 is a no-op
  const State1 before = x;
  const CvodeResult same = cv.integrate(sys, x, t1, t1);
  CHECK(same.ok());
  CHECK(same.t == t1);
  CHECK(x == before);
}

TEST_CASE("CVODE over consecutive samples with a zero-order-held input matches RK4") {
  const double Ts = 0.1;
  const int samples = 50;
  double u_cv = 0.0, u_rk = 0.0;
  const Plant plant_cv{&u_cv}, plant_rk{&u_rk};
  CvodeOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  for (CvodeMethod method : {CvodeMethod::bdf, CvodeMethod::adams}) {
    o.method = method;
    CvodeStepper<2> cv(o);
    const Rk4<State2> rk4;
    State2 x_cv(0.5, 0.0), x_rk(0.5, 0.0);
    double max_err = 0.0;
    for (int k = 0; k < samples; ++k) {
      const double t0 = k * Ts, t1 = (k + 1) * Ts;
      // sampled feedback with a step in the reference: u jumps at every sample
      u_cv = (k < 25 ? 1.0 : -0.5) - 0.8 * x_cv[1];
      u_rk = (k < 25 ? 1.0 : -0.5) - 0.8 * x_rk[1];
      const CvodeResult r = cv.integrate(plant_cv, x_cv, t0, t1);
      REQUIRE(r.ok());
      REQUIRE(r.t == t1);
      CHECK(r.reinitialised);
      REQUIRE(rk4.integrate_n(plant_rk, x_rk, t0, t1, 200).ok());
      max_err = std::max(max_err, (x_cv - x_rk).lpNorm<Eigen::Infinity>());
    }
    INFO((method == CvodeMethod::bdf ? "BDF" : "Adams")
         << ": max |x_cvode - x_rk4| over " << samples << " samples: " << max_err);
    CHECK(max_err < 1e-7);
    CHECK(cv.stats().reinits == samples);
    CHECK(std::abs(x_rk[0] - (-0.5)) < 0.2);  // the loop did something: it tracks the new reference
  }
}

TEST_CASE("CVODE without reinit_each_call restarts only when it has to") {
  CvodeOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.reinit_each_call = false;
  CvodeStepper<1> cv(o);
  Forced sys;
  State1 x;
  x << 1.0;
  // one smooth trajectory sampled every 0.5: a single (re)initialisation
  for (int k = 0; k < 8; ++k) {
    const CvodeResult r = cv.integrate(sys, x, 0.5 * k, 0.5 * (k + 1));
    REQUIRE(r.ok());
    CHECK(r.reinitialised == (k == 0));
  }
  CHECK(cv.stats().reinits == 1);
  CHECK(std::abs(x[0] - forced_exact(1.0, 0.0, 4.0)) < 1e-8);

  // the state is changed from outside: CVODE must start from the new value
  x[0] = 3.0;
  CvodeResult r = cv.integrate(sys, x, 4.0, 5.0);
  REQUIRE(r.ok());
  CHECK(r.reinitialised);
  CHECK(std::abs(x[0] - forced_exact(3.0, 4.0, 5.0)) < 1e-8);

  // t0 is not where the last call stopped: restart at the new time
  const double x5 = x[0];
  r = cv.integrate(sys, x, 7.0, 8.0);
  REQUIRE(r.ok());
  CHECK(r.reinitialised);
  CHECK(std::abs(x[0] - forced_exact(x5, 7.0, 8.0)) < 1e-8);

  // an explicit request
  cv.request_reinit();
  r = cv.integrate(sys, x, 8.0, 9.0);
  CHECK(r.reinitialised);
  CHECK(cv.stats().reinits == 4);
}

TEST_CASE("CVODE reports CV_TOO_MUCH_WORK when max_steps is too small") {
  CvodeOptions o;
  o.max_steps = 5;
  CvodeStepper<1> cv(o);
  Forced sys;
  State1 x;
  x << 1.0;
  const CvodeResult r = cv.integrate(sys, x, 0.0, 100.0);
  REQUIRE_FALSE(r.ok());
  CHECK(named(r, "CV_TOO_MUCH_WORK"));
  CHECK(r.flag == CV_TOO_MUCH_WORK);
  CHECK(r.t > 0.0);
  CHECK(r.t < 100.0);
  CHECK(r.steps == 5);
  CHECK(std::string(r.message).find("mxstep") != std::string::npos);
  // x holds the solution where CVODE stopped
  CHECK(x[0] == Approx(forced_exact(1.0, 0.0, r.t)).epsilon(1e-5));

  // and a call that fits in the budget works afterwards
  const CvodeResult next = cv.integrate(sys, x, r.t, r.t + 1e-5);
  INFO(next.flag_name << " " << next.message);
  CHECK(next.ok());
}

TEST_CASE("CVODE turns a non-finite right-hand side into a reported failure") {
  auto nan_after = [](double t_bad) {
    return [t_bad](const State1& x, State1& dxdt, double t) {
      dxdt[0] = t > t_bad ? std::numeric_limits<double>::quiet_NaN() : -x[0];
    };
  };
  State1 x;

  SECTION("default (unrecoverable): CV_RHSFUNC_FAIL where the NaN appears") {
    CvodeStepper<1> cv;
    x << 1.0;
    const CvodeResult r = cv.integrate(nan_after(0.5), x, 0.0, 2.0);
    INFO(r.flag_name << " " << r.message);
    REQUIRE_FALSE(r.ok());
    CHECK(named(r, "CV_RHSFUNC_FAIL"));
    CHECK(r.rhs_nonfinite);
    CHECK(r.t <= 0.5);
    CHECK(r.t > 0.2);
    CHECK(std::isfinite(x[0]));
    CHECK(x[0] == Approx(std::exp(-r.t)).epsilon(1e-6));  // x is the solution at r.t
    CHECK(std::string(r.message).find("not finite") != std::string::npos);
  }
  SECTION("recoverable: CVODE retries with smaller steps, then gives up") {
    CvodeOptions o;
    o.nonfinite_rhs_recoverable = true;
    o.max_steps = 5000;
    CvodeStepper<1> cv(o);
    x << 1.0;
    const CvodeResult r = cv.integrate(nan_after(0.5), x, 0.0, 2.0);
    INFO(r.flag_name << " " << r.message);
    REQUIRE_FALSE(r.ok());
    CHECK((named(r, "CV_TOO_MUCH_WORK") || named(r, "CV_REPTD_RHSFUNC_ERR")));
    CHECK(r.rhs_nonfinite);
    CHECK(r.t <= 0.5);
    CHECK(r.t > 0.49);  // crawled up to the singularity
    CHECK(x[0] == Approx(std::exp(-r.t)).epsilon(1e-6));
    CHECK(std::string(r.message).find("not finite") != std::string::npos);
  }
  SECTION("NaN at the very first evaluation") {
    CvodeOptions o;
    o.nonfinite_rhs_recoverable = true;
    CvodeStepper<1> cv(o);
    x << 1.0;
    const CvodeResult r = cv.integrate(nan_after(-1.0), x, 0.0, 2.0);
    REQUIRE_FALSE(r.ok());
    CHECK(named(r, "CV_FIRST_RHSFUNC_ERR"));
    CHECK(x[0] == 1.0);
    CHECK(r.t == 0.0);
    // the stepper recovers on the next call with a sane system
    const CvodeResult ok = cv.integrate(nan_after(10.0), x, 0.0, 1.0);
    CHECK(ok.ok());
    CHECK_FALSE(ok.rhs_nonfinite);
    CHECK(ok.message[0] == '\0');
    CHECK(x[0] == Approx(std::exp(-1.0)).epsilon(1e-6));
  }
}

TEST_CASE("CVODE rethrows what the system throws and stays usable") {
  CvodeStepper<1> cv;
  State1 x;
  x << 1.0;
  auto throwing = [](const State1&, State1&, double t) {
    if (t > 0.3) throw std::runtime_error("plant failed");
  };
  CHECK_THROWS_WITH(cv.integrate(throwing, x, 0.0, 1.0), "plant failed");
  x << 1.0;
  Forced sys;
  const CvodeResult r = cv.integrate(sys, x, 0.0, 1.0);
  CHECK(r.ok());
  CHECK(x[0] == Approx(forced_exact(1.0, 0.0, 1.0)).epsilon(1e-7));
}

TEST_CASE("CVODE options are validated, naming the field") {
  struct Case {
    const char* field;
    CvodeOptions options;
  };
  CvodeOptions base;
  auto with = [&base](auto edit) {
    CvodeOptions o = base;
    edit(o);
    return o;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {"rtol", with([](CvodeOptions& o) { o.rtol = 0.0; })},
      {"rtol", with([&](CvodeOptions& o) { o.rtol = nan; })},
      {"atol", with([](CvodeOptions& o) { o.atol = -1e-9; })},
      {"atol", with([](CvodeOptions& o) { o.atol = HUGE_VAL; })},
      {"max_steps", with([](CvodeOptions& o) { o.max_steps = 0; })},
      {"initial_step", with([](CvodeOptions& o) { o.initial_step = -0.1; })},
      {"max_step", with([](CvodeOptions& o) { o.max_step = -1.0; })},
      {"min_step", with([](CvodeOptions& o) { o.min_step = -1.0; })},
      {"min_step", with([](CvodeOptions& o) {
         o.max_step = 0.1;
         o.min_step = 0.2;
       })},
      {"max_order", with([](CvodeOptions& o) { o.max_order = 6; })},
  };
  CHECK(aug::sim::validate(base).ok());
  CvodeOptions adams12 = base;
  adams12.method = CvodeMethod::adams;
  adams12.max_order = 12;
  CHECK(aug::sim::validate(adams12).ok());
  for (const Case& c : cases) {
    INFO("expected field " << c.field);
    const aug::Status s = aug::sim::validate(c.options);
    REQUIRE_FALSE(s.ok());
    CHECK(std::string(s.error().field) == c.field);

    CvodeStepper<1> cv(c.options);
    CHECK_FALSE(cv.ok());
    CHECK(std::string(cv.status().error().field) == c.field);
    State1 x;
    x << 1.0;
    Forced sys;
    const CvodeResult r = cv.integrate(sys, x, 0.0, 1.0);
    CHECK_FALSE(r.ok());
    CHECK(named(r, "CV_ILL_INPUT"));
    CHECK(std::string(r.message).find(c.field) == 0);
    CHECK(sys.calls == 0);
    CHECK(x[0] == 1.0);
  }
}

TEST_CASE("CVODE refuses bad integrate() arguments") {
  CvodeStepper<1> cv;
  Forced sys;
  State1 x;
  x << 1.0;
  CvodeResult r = cv.integrate(sys, x, 1.0, 0.5);
  CHECK(named(r, "CV_ILL_INPUT"));
  CHECK(std::string(r.message).find("t1") == 0);
  r = cv.integrate(sys, x, std::nan(""), 0.5);
  CHECK(std::string(r.message).find("t0") == 0);
  x << std::nan("");
  r = cv.integrate(sys, x, 0.0, 0.5);
  CHECK_FALSE(r.ok());
  CHECK(std::string(r.message).find("x") == 0);
  CHECK(sys.calls == 0);
}

TEST_CASE("CVODE step-size settings are applied") {
  Forced sys;
  State1 x;
  x << 1.0;
  CvodeOptions free_steps;
  CvodeStepper<1> a(free_steps);
  const CvodeResult ra = a.integrate(sys, x, 0.0, 1.0);
  REQUIRE(ra.ok());
  CvodeOptions capped;
  capped.max_step = 0.01;
  CvodeStepper<1> b(capped);
  x << 1.0;
  const CvodeResult rb = b.integrate(sys, x, 0.0, 1.0);
  REQUIRE(rb.ok());
  INFO("steps: unbounded " << ra.steps << ", max_step 0.01: " << rb.steps);
  CHECK(rb.steps >= 100);
  CHECK(ra.steps < rb.steps);
}

TEST_CASE("CVODE BDF takes far fewer steps than Adams on a stiff problem") {
  // x' = -L (x - cos t): after a fast transient x = (L^2 cos t + L sin t) / (L^2 + 1)
  const double L = 1e4;
  auto stiff = [L](const State1& x, State1& dxdt, double t) {
    dxdt[0] = -L * (x[0] - std::cos(t));
  };
  CvodeOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-8;
  long steps[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    o.method = m == 0 ? CvodeMethod::bdf : CvodeMethod::adams;
    CvodeStepper<1> cv(o);
    State1 x = State1::Zero();
    const CvodeResult r = cv.integrate(stiff, x, 0.0, 10.0);
    REQUIRE(r.ok());
    steps[m] = r.steps;
    CHECK(x[0] == Approx((L * L * std::cos(10.0) + L * std::sin(10.0)) / (L * L + 1)).margin(1e-6));
  }
  INFO("steps BDF " << steps[0] << ", Adams " << steps[1]);
  CHECK(3 * steps[0] < steps[1]);  // the method setting is really applied
}

TEST_CASE("CVODE stepper is movable and the moved-to one carries on") {
  CvodeOptions o;
  o.reinit_each_call = false;
  CvodeStepper<1> first(o);
  Forced sys;
  State1 x;
  x << 1.0;
  REQUIRE(first.integrate(sys, x, 0.0, 1.0).ok());
  CvodeStepper<1> second(std::move(first));
  const CvodeResult r = second.integrate(sys, x, 1.0, 2.0);
  REQUIRE(r.ok());
  CHECK_FALSE(r.reinitialised);  // continued the same CVODE run (user data survived the move)
  CHECK(x[0] == Approx(forced_exact(1.0, 0.0, 2.0)).epsilon(1e-7));
  const CvodeResult moved = first.integrate(sys, x, 2.0, 3.0);  // NOLINT(bugprone-use-after-move)
  CHECK_FALSE(moved.ok());
  CHECK_FALSE(first.ok());
}

TEST_CASE("CVODE uses the stepper's difference Jacobian, reuses it across restarts on request") {
  // The sampled loop of the test above, Newton iteration: a Jacobian per restart by default,
  // one in jacobian_reuse samples with it, and the same answer to the tolerances either way.
  const double Ts = 0.1;
  const int samples = 50;
  double u = 0.0;
  const Plant plant{&u};
  State2 x_end[2] = {State2::Zero(), State2::Zero()};
  for (int reuse : {0, 10}) {
    CvodeOptions o;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.jacobian_reuse = reuse;
    CvodeStepper<2> cv(o);
    State2 x(0.5, 0.0);
    for (int k = 0; k < samples; ++k) {
      u = (k < 25 ? 1.0 : -0.5) - 0.8 * x[1];
      REQUIRE(cv.integrate(plant, x, k * Ts, (k + 1) * Ts).ok());
    }
    const auto s = cv.stats();
    INFO("jacobian_reuse " << reuse << ": " << s.jac_evals << " Jacobians, " << s.jac_reuses
                           << " reused");
    if (reuse == 0) {
      CHECK(s.jac_evals >= samples);  // at least one per restart: our jac() is the one called
      CHECK(s.jac_reuses == 0);
    } else {
      CHECK(s.jac_reuses > 0);
      CHECK(s.jac_evals + s.jac_reuses >= samples);
      CHECK(s.jac_evals <= samples / 2);
    }
    x_end[reuse == 0 ? 0 : 1] = x;
  }
  CHECK((x_end[0] - x_end[1]).lpNorm<Eigen::Infinity>() < 1e-8);
}

TEST_CASE("CVODE difference Jacobian: a wrong one would fail Newton on a stiff problem") {
  // x' = -L (x - cos t), L = 1e4, BDF + Newton: with the stepper's Jacobian (-L) the solve
  // takes few steps; the known solution is met.
  const double L = 1e4;
  auto stiff = [L](const State1& x, State1& dxdt, double t) {
    dxdt[0] = -L * (x[0] - std::cos(t));
  };
  CvodeOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-8;
  CvodeStepper<1> cv(o);
  State1 x = State1::Zero();
  const CvodeResult r = cv.integrate(stiff, x, 0.0, 10.0);
  REQUIRE(r.ok());
  CHECK(cv.stats().jac_evals > 0);
  CHECK(r.steps < 2000);
  CHECK(x[0] == Approx((L * L * std::cos(10.0) + L * std::sin(10.0)) / (L * L + 1)).margin(1e-6));
}

TEST_CASE("CVODE fixed-point iteration: no Jacobian, same answer on a non-stiff problem") {
  for (CvodeMethod method : {CvodeMethod::adams, CvodeMethod::bdf}) {
    CvodeOptions o;
    o.method = method;
    o.iteration = aug::sim::CvodeIteration::fixed_point;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    CvodeStepper<1> cv(o);
    REQUIRE(cv.ok());
    Forced f;
    State1 x(1.0);
    REQUIRE(cv.integrate(f, x, 0.0, 5.0).ok());
    CHECK(cv.stats().jac_evals == 0);
    CHECK(std::abs(x[0] - forced_exact(1.0, 0.0, 5.0)) < 1e-8);
  }
}

TEST_CASE("CVODE jacobian_reuse is validated") {
  CvodeOptions o;
  o.jacobian_reuse = -1;
  const auto st = aug::sim::validate(o);
  REQUIRE_FALSE(st.ok());
  CHECK(std::string(st.error().field) == "jacobian_reuse");
}
