// SPDX-License-Identifier: MIT
// GliderEkf::create, predict() and correct() never allocate: a counting global operator new
// armed only around the calls under test, and Eigen's own malloc guard. Own executable, so the
// replacement does not affect other tests.

#define EIGEN_RUNTIME_NO_MALLOC

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <cmath>
#include "../support/allocation_counter.hpp"

#include "aug/estimation/glider_ekf.hpp"
#include "aug/model/trim.hpp"

using namespace aug;
using namespace aug::estimation;

TEMPLATE_TEST_CASE("GliderEkf: predict() and correct() do not allocate", "[estimation][alloc]",
                   float, double) {
  using S = TestType;
  const Trim<S> dive =
      compute_trim(GliderParameters<S>{}, S(-25 * 3.14159265 / 180), S(0.3)).value();
  typename GliderEkf<S>::Params p;
  p.initial_state = dive.state(S(0), S(10));
  p.initial_state[state::v1] *= S(1.2);
  p.substeps = 2;
  long count = -1;
  bool created = false, accepted = true;
  S sum(0);
  {
    test::start_counting();
    Eigen::internal::set_is_malloc_allowed(false);
    const auto c = GliderEkf<S>::create(p);
    created = c.ok();
    if (created) {
      GliderEkf<S> ekf = c.value();
      for (int k = 0; k < 2000; ++k) {
        const S t = S(k) * S(0.1);
        const GliderInput<S> u(S(1e-4) * std::sin(t), S(0));
        accepted = ekf.predict(u, S(0.1)) && accepted;
        GliderMeasurement<S> y;
        y.set(measurement::theta, dive.theta);
        y.set(measurement::omega2, S(0));
        y.set(measurement::z, S(10) + S(0.01) * t);
        y.set(measurement::r_p1, dive.r_p1);
        y.set(measurement::r_p1_dot, S(0));
        y.set(measurement::m_b, dive.m_b);
        if (k % 10 == 0) y.set(measurement::v1, dive.v1);  // a Doppler log now and then
        accepted = ekf.correct(y) && accepted;
        sum += ekf.state()[state::v1] + ekf.covariance()(ekf_state::v3, ekf_state::v3);
      }
      // Refusals allocate nothing either.
      accepted = !ekf.predict(GliderInput<S>(std::numeric_limits<S>::quiet_NaN(), S(0)), S(0.1)) &&
                 accepted;
    }
    Eigen::internal::set_is_malloc_allowed(true);
    count = test::stop_counting().new_calls;
  }
  REQUIRE(created);
  CHECK(accepted);
  CHECK(count == 0);
  CHECK(std::isfinite(double(sum)));
}
