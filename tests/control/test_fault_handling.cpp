// SPDX-License-Identifier: MIT
// A non-finite s, a non-finite or non-positive dt (and invalid variable-gain bounds) keep the
// state, hold the last valid output and raise the fault flag.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "aug/control/generalized_super_twisting.hpp"
#include "aug/control/super_twisting.hpp"
#include "aug/control/variable_gain_super_twisting.hpp"

using aug::control::Fault;
using aug::control::GeneralizedSuperTwisting;
using aug::control::SuperTwisting;
using aug::control::VariableGainSuperTwisting;

namespace {

template <class C>
C make_controller() {
  using Scalar = std::decay_t<decltype(std::declval<C>().z())>;
  typename C::Params p;
  if constexpr (std::is_same_v<C, VariableGainSuperTwisting<Scalar>>) {
    p.beta = Scalar(1);
    p.epsilon = Scalar(0.5);
    p.delta = Scalar(0.1);
    p.k3 = Scalar(0.2);
    p.bounds = {Scalar(0), Scalar(2)};
  } else {
    p.k1 = Scalar(1.5);
    p.k2 = Scalar(1.1);
    if constexpr (std::is_same_v<C, GeneralizedSuperTwisting<Scalar>>) p.k3 = Scalar(0.3);
  }
  const auto r = C::create(p);
  REQUIRE(r.ok());
  return r.value();
}

}  // namespace

TEMPLATE_PRODUCT_TEST_CASE("Faults keep the state and hold the output", "[control][fault]",
                           (SuperTwisting, GeneralizedSuperTwisting, VariableGainSuperTwisting),
                           (float, double)) {
  using Scalar = std::decay_t<decltype(std::declval<TestType>().z())>;
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  const Scalar h = Scalar(0.01);

  TestType c = make_controller<TestType>();
  // Before any valid update the held output is zero.
  CHECK(c.update(nan, h) == Scalar(0));
  CHECK(c.fault());
  CHECK(c.fault_reason() == Fault::non_finite_s);
  CHECK(c.z() == Scalar(0));
  c.clear_fault();
  CHECK_FALSE(c.fault());

  for (int k = 0; k < 10; ++k)
    c.update(Scalar(0.3), h);
  REQUIRE_FALSE(c.fault());
  const Scalar z = c.z();
  const Scalar v = c.output();
  REQUIRE(z != Scalar(0));
  REQUIRE(v != Scalar(0));

  struct Case {
    Scalar s;
    Scalar dt;
    Fault why;
  };
  for (const Case& k :
       {Case{nan, h, Fault::non_finite_s}, Case{inf, h, Fault::non_finite_s},
        Case{-inf, h, Fault::non_finite_s}, Case{Scalar(0.3), nan, Fault::invalid_dt},
        Case{Scalar(0.3), inf, Fault::invalid_dt}, Case{Scalar(0.3), Scalar(0), Fault::invalid_dt},
        Case{Scalar(0.3), Scalar(-0.01), Fault::invalid_dt}}) {
    CHECK(c.update(k.s, k.dt) == v);
    CHECK(c.z() == z);
    CHECK(c.output() == v);
    CHECK(c.fault());
    CHECK(c.fault_reason() == k.why);
    c.clear_fault();
  }
  // The flag is sticky: a valid update does not clear it, but runs normally.
  c.update(nan, h);
  c.update(Scalar(0.3), h);
  CHECK(c.fault());
  CHECK(c.z() != z);
  c.clear_fault();

  // The continuous form reports an invalid input instead of a value.
  const auto d = c.continuous(nan, Scalar(0));
  CHECK_FALSE(d.valid);
  CHECK(d.v == Scalar(0));
  CHECK(d.z_dot == Scalar(0));
  CHECK_FALSE(c.continuous(Scalar(0.1), inf).valid);

  // set_z refuses non-finite values; reset clears everything.
  const auto st = c.set_z(nan);
  REQUIRE_FALSE(st.ok());
  CHECK(std::strcmp(st.error().field, "z") == 0);
  REQUIRE(c.set_z(Scalar(0.75)).ok());
  CHECK(c.z() == Scalar(0.75));
  c.update(nan, h);
  c.reset();
  CHECK(c.z() == Scalar(0));
  CHECK(c.output() == Scalar(0));
  CHECK_FALSE(c.fault());
}

TEMPLATE_TEST_CASE("Variable gain: invalid bounds are a fault too", "[control][fault]", float,
                   double) {
  auto c = make_controller<VariableGainSuperTwisting<TestType>>();
  const TestType h = TestType(0.01);
  c.update(TestType(0.3), h);
  const TestType z = c.z();
  const TestType v = c.output();
  for (const auto b : {aug::control::PerturbationBounds<TestType>{TestType(-1), TestType(1)},
                       {TestType(0), std::numeric_limits<TestType>::quiet_NaN()}}) {
    CHECK(c.update(TestType(0.3), h, b) == v);
    CHECK(c.z() == z);
    CHECK(c.fault_reason() == Fault::invalid_bounds);
    CHECK_FALSE(c.continuous(TestType(0.3), z, b).valid);
    c.clear_fault();
  }
}

TEST_CASE("Overflow inside a step is refused rather than stored", "[control][fault]") {
  auto c = make_controller<SuperTwisting<float>>();
  c.update(0.3f, 0.01f);
  const float z = c.z();
  c.update(3e38f, std::numeric_limits<float>::max());  // finite inputs, dt k2 overflows
  CHECK(c.fault_reason() == Fault::non_finite_result);
  CHECK(c.z() == z);
}

TEST_CASE("Bumpless start: the first output equals the previous command", "[control][fault]") {
  auto c = make_controller<GeneralizedSuperTwisting<double>>();
  REQUIRE(c.set_z_bumpless(0.2, 0.35).ok());
  CHECK(c.update(0.2, 0.01) == Approx(0.35));
  auto vg = make_controller<VariableGainSuperTwisting<double>>();
  const aug::control::PerturbationBounds<double> b{0.5, 3.0};
  REQUIRE(vg.set_z_bumpless(-0.1, -0.4, b).ok());
  CHECK(vg.update(-0.1, 0.01, b) == Approx(-0.4));
  auto stw = make_controller<SuperTwisting<double>>();
  REQUIRE(stw.set_z_bumpless(1.0, 0.0).ok());
  CHECK(stw.z() == Approx(1.5));
  CHECK(stw.update(1.0, 0.01) == Approx(0.0).margin(1e-12));
}
