// SPDX-License-Identifier: MIT
// The glider controllers' update() and continuous() never allocate: a counting global operator
// new armed only around the calls under test, and Eigen's own malloc guard. Own executable, so
// the replacement does not affect other tests.

#define EIGEN_RUNTIME_NO_MALLOC

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include "../support/allocation_counter.hpp"

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/discrete_sliding_pitch_controller.hpp"
#include "aug/control/lqi_pitch_controller.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/pilot_pitch_controller.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/trim.hpp"
#include "vgsta_params.hpp"

namespace {
/// Counts operator new (tests/support/allocation_counter.cpp) while alive.
struct Armed {
  Armed() {
    aug::test::start_counting();
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~Armed() {
    Eigen::internal::set_is_malloc_allowed(true);
    aug::test::stop_counting();
  }
};
long allocations() {
  return aug::test::current_count().new_calls;
}
}  // namespace

using namespace aug;
using namespace aug::control;

namespace {

template <class S>
SingleLoopParams<S> paper_params(bool vgstw) {
  SingleLoopParams<S> p = table3_single_loop<S>(PaperScenario::nominal,
                                                vgstw ? Algorithm::generalized : Algorithm::stw);
  p.pitch.w1_max = S(4);  // exercise the shifted limits too
  p.buoyancy.u_b_max = S(0.025);
  return p;
}

template <class S>
CascadeParams<S> cascade_params(bool variable_bounds) {
  // variable_bounds: DMF gains evaluated from state-dependent bounds every sample.
  return variable_bounds ? aug::test::vgsta_cascade<S>()
                         : designed_cascade<S>(Algorithm::generalized);
}

/// Calls update() and continuous() n times on states along a small pitch oscillation about the
/// climb trim; returns a checksum so nothing is optimised away.
template <class Controller, class S>
S exercise(Controller& c, const GliderState<S>& x0, const GliderReference<S>& ref, int n) {
  using Integrals = typename Controller::Integrals;
  S sum(0);
  GliderState<S> x = x0;
  Integrals y_dot;
  for (int k = 0; k < n; ++k) {
    x[state::theta] = x0[state::theta] + S(0.03) * std::sin(S(k) * S(1e-3));
    const ControlSample<S> out = c.update(x, ref, S(1e-3));
    const Integrals y = c.initial_integrals(x);
    const ControlSample<S> cont = c.continuous(x, ref, y, y_dot);
    sum += out.u[input::w1] + cont.u[input::u_b] + y_dot[0];
  }
  return sum;
}

}  // namespace

TEST_CASE("The allocation counter and Eigen's guard work", "[control][alloc][glider]") {
  volatile std::size_t n = 64;
  volatile int sink = 0;
  {
    Armed armed;
    std::unique_ptr<int[]> p(new int[n]);
    int* volatile escaped = p.get();  // stored, so that clang may not elide the allocation
    (void)escaped;
    p[0] = 1;
    sink = p[0];
    CHECK_FALSE(Eigen::internal::is_malloc_allowed());
  }
  CHECK(sink == 1);
  CHECK(allocations() >= 1);
  CHECK(Eigen::internal::is_malloc_allowed());
}

TEMPLATE_TEST_CASE("Glider controllers: update() and continuous() do not allocate",
                   "[control][alloc][glider]", float, double) {
  using S = TestType;
  const Trim<S> climb =
      compute_trim(GliderParameters<S>{}, S(25 * 3.14159265 / 180), S(0.3)).value();
  GliderReference<S> ref;
  ref.pitch.theta_d = climb.theta;
  ref.buoyancy.m_b_d = climb.m_b;
  GliderState<S> x0 = climb.state();
  x0[state::m_b] += S(0.01);
  constexpr int n = 100000;

  for (const bool vgstw : {false, true}) {
    long count = -1;
    S sum(0);
    bool created = false;
    {
      Armed armed;
      const auto c = SingleLoopController<S>::create(paper_params<S>(vgstw));
      created = c.ok();
      if (created) {
        SingleLoopController<S> ctl = c.value();
        sum = exercise(ctl, x0, ref, n);
      }
      count = allocations();
    }
    INFO("single loop, vgstw " << vgstw);
    REQUIRE(created);
    CHECK(count == 0);
    CHECK(std::isfinite(double(sum)));
  }
  for (const bool variable_bounds : {false, true}) {
    long count = -1;
    S sum(0);
    bool created = false;
    {
      Armed armed;
      const auto c = CascadeController<S>::create(cascade_params<S>(variable_bounds));
      created = c.ok();
      if (created) {
        CascadeController<S> ctl = c.value();
        sum = exercise(ctl, x0, ref, n);
      }
      count = allocations();
    }
    INFO("cascade, state-dependent bounds " << variable_bounds);
    REQUIRE(created);
    CHECK(count == 0);
    CHECK(std::isfinite(double(sum)));
  }
}

TEMPLATE_TEST_CASE("Autopilot-rate pitch laws: design and update() do not allocate",
                   "[control][alloc][autopilot]", float, double) {
  using S = TestType;
  const Trim<double> climb =
      compute_trim(GliderParameters<double>{}, 25 * 3.14159265358979 / 180, 0.3).value();
  PitchReference<S> ref;
  ref.theta_d = S(climb.theta);
  GliderState<S> x = climb.state().cast<S>();
  constexpr int n = 100000;
  long count = -1;
  S sum(0);
  bool created = false;
  {
    Armed armed;
    // The design (ZOH, Riccati, eigenvalues) uses fixed sizes only: no allocation either.
    control::LqiDesign d;
    d.T = 4.0;
    d.trim = climb;
    const auto r = design_lqi<S>(d);
    const auto lqi = r ? LqiPitchController<S>::create(r.value().params)
                       : Result<LqiPitchController<S>>(r.error());
    const auto pilot = PilotPitchController<S>::create(PilotPitchParams<S>{});
    created = lqi.ok() && pilot.ok();
    if (created) {
      LqiPitchController<S> a = lqi.value();
      PilotPitchController<S> b = pilot.value();
      for (int k = 0; k < n; ++k) {
        x[state::theta] = S(climb.theta) + S(0.03) * std::sin(S(k) * S(1e-3));
        sum += a.update(x, ref).r_c + b.update(x, ref).r_c;
      }
    }
    count = allocations();
  }
  REQUIRE(created);
  CHECK(count == 0);
  CHECK(std::isfinite(double(sum)));
}

TEMPLATE_TEST_CASE("Discrete sliding pitch law: design and update() do not allocate",
                   "[control][alloc][autopilot]", float, double) {
  using S = TestType;
  const Trim<double> climb =
      compute_trim(GliderParameters<double>{}, 25 * 3.14159265358979 / 180, 0.3).value();
  PitchReference<S> ref;
  ref.theta_d = S(climb.theta);
  GliderState<S> x = climb.state().cast<S>();
  constexpr int n = 100000;
  long count = -1;
  S sum(0);
  bool created = false;
  {
    Armed armed;
    // The design (LQI, then the closed loop's left eigenvectors) uses fixed sizes only.
    control::DiscreteSlidingDesign d;
    d.lqi.T = 1.0;
    d.lqi.trim = climb;
    const auto r = design_discrete_sliding<S>(d);
    created = r.ok();
    if (created) {
      for (const auto disc :
           {SlidingDiscretisation::implicit_euler, SlidingDiscretisation::explicit_euler}) {
        DiscreteSlidingParams<S> p = r.value().params;
        p.discretisation = disc;
        auto c = DiscreteSlidingPitchController<S>::create(p);
        created = created && c.ok();
        if (!c) break;
        DiscreteSlidingPitchController<S> a = c.value();
        for (int k = 0; k < n; ++k) {
          x[state::theta] = S(climb.theta) + S(0.03) * std::sin(S(k) * S(1e-3));
          sum += a.update(x, ref).r_c;
        }
      }
      // The holding law (designed for datasheet pitch noise, fixed sizes too): handed over and
      // back as the reference steps every 2,000 cycles.
      control::PitchNoise noise;
      noise.theta = 0.0017;
      noise.omega2 = 0.0035;
      const auto h = control::design_holding<S>(d.lqi, noise);
      created = created && h.ok() && h.value().params.active();
      DiscreteSlidingParams<S> p = r.value().params;
      if (h) p.hold = h.value().params;
      auto c = DiscreteSlidingPitchController<S>::create(p);
      created = created && c.ok();
      if (c) {
        DiscreteSlidingPitchController<S> a = c.value();
        int handovers = 0;
        for (int k = 0; k < n; ++k) {
          PitchReference<S> rk = ref;
          rk.theta_d += S(0.01) * S((k / 2000) % 2);
          x[state::theta] = rk.theta_d + S(1e-4) * std::sin(S(k) * S(0.7));
          const bool before = a.holding();
          sum += a.update(x, rk).r_c;
          handovers += a.holding() != before;
        }
        created = created && handovers > 10;
      }
    }
    count = allocations();
  }
  REQUIRE(created);
  CHECK(count == 0);
  CHECK(std::isfinite(double(sum)));
}
