// SPDX-License-Identifier: MIT
// update() and continuous() never allocate: a counting global operator new, armed only around
// the calls under test. Own executable, so the replacement does not affect other tests.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <memory>
#include <new>
#include "../support/allocation_counter.hpp"

#include "aug/control/generalized_super_twisting.hpp"
#include "aug/control/super_twisting.hpp"
#include "aug/control/variable_gain_super_twisting.hpp"

namespace {
/// Counts operator new (tests/support/allocation_counter.cpp) while alive.
struct Armed {
  Armed() { aug::test::start_counting(); }
  ~Armed() { aug::test::stop_counting(); }
};
long allocations() {
  return aug::test::current_count().new_calls;
}
}  // namespace

using aug::control::Discretisation;

TEST_CASE("The allocation counter works", "[control][alloc]") {
  volatile std::size_t n = 64;
  volatile int sink = 0;
  {
    Armed armed;
    std::unique_ptr<int[]> p(new int[n]);
    int* volatile escaped = p.get();  // stored, so that clang may not elide the allocation
    (void)escaped;
    p[0] = 1;
    sink = p[0];
  }
  CHECK(sink == 1);
  CHECK(allocations() >= 1);
}

TEMPLATE_TEST_CASE("update() and continuous() do not allocate", "[control][alloc]", float, double) {
  using S = TestType;
  static_assert(noexcept(std::declval<aug::control::SuperTwisting<S>&>().update(S(), S())));
  static_assert(noexcept(std::declval<aug::control::SuperTwisting<S>&>().continuous(S(), S())));
  static_assert(
      noexcept(std::declval<aug::control::GeneralizedSuperTwisting<S>&>().update(S(), S())));
  static_assert(
      noexcept(std::declval<aug::control::VariableGainSuperTwisting<S>&>().update(S(), S(), {})));
  static_assert(noexcept(
      std::declval<aug::control::VariableGainSuperTwisting<S>&>().continuous(S(), S(), {})));

  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    Armed armed;  // create() is allocation-free too
    typename aug::control::SuperTwisting<S>::Params a;
    a.k1 = S(1.5);
    a.k2 = S(1.1);
    a.limits.v_max = S(1);
    a.discretisation = disc;
    auto stw = aug::control::SuperTwisting<S>::create(a).value();
    typename aug::control::GeneralizedSuperTwisting<S>::Params b;
    b.k1 = S(3);
    b.k2 = S(4);
    b.k3 = S(1);
    b.discretisation = disc;
    auto gstw = aug::control::GeneralizedSuperTwisting<S>::create(b).value();
    typename aug::control::VariableGainSuperTwisting<S>::Params c;
    c.beta = S(1);
    c.epsilon = S(0.5);
    c.delta = S(0.1);
    c.discretisation = disc;
    auto vgstw = aug::control::VariableGainSuperTwisting<S>::create(c).value();

    S s = S(1);
    S acc = S(0);
    for (int k = 0; k < 100000; ++k) {
      const S v = stw.update(s, S(1e-3)) + gstw.update(s, S(1e-3)) +
                  vgstw.update(s, S(1e-3), {S(0.1), S(2)});
      acc += stw.continuous(s, stw.z()).v + vgstw.continuous(s, S(0), {S(0), S(1)}).z_dot;
      s += S(1e-3) * (v / S(3) + S(0.2));
    }
    const S held = stw.update(std::numeric_limits<S>::quiet_NaN(), S(1e-3));  // fault path too
    CHECK(allocations() == 0);
    CHECK(std::isfinite(static_cast<double>(acc)));
    CHECK(stw.fault());
    CHECK(held == stw.output());
  }
}
