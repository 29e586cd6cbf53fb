// SPDX-License-Identifier: MIT
// init(Params) -> Status: the controllers built in existing storage (MCU start-up) behave as
// create()'s, and a refused parameter set leaves the controller as it was.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/control/paper_gains.hpp"
#include "aug/control/single_loop_controller.hpp"
#include "aug/model/trim.hpp"

using namespace aug;
using namespace aug::control;

namespace {
template <class C>
void fly(C& c, int n, GliderState<float>& x, const GliderReference<float>& ref) {
  for (int k = 0; k < n; ++k) {
    x[state::theta] += 1e-4f * std::sin(0.01f * float(k));
    (void)c.update(x, ref, 1e-3f);
  }
}

template <class C>
void check_init(const typename C::Params& good, typename C::Params bad, const char* field) {
  const auto trim = compute_trim(GliderParameters<float>{}, -0.436f, 0.3f).value();
  GliderState<float> x = trim.state();
  GliderReference<float> ref;
  ref.pitch.theta_d = 0.401f;
  ref.buoyancy.m_b_d = 0.953f;

  C used = C::create(good).value();
  GliderState<float> xu = x;
  fly(used, 500, xu, ref);  // state to throw away
  REQUIRE(used.init(good).ok());
  C fresh = C::create(good).value();
  GliderState<float> a = x, b = x;
  for (int k = 0; k < 200; ++k) {  // init() == create(): bit for bit
    const auto ou = used.update(a, ref, 1e-3f), of = fresh.update(b, ref, 1e-3f);
    REQUIRE(ou.u[0] == of.u[0]);
    REQUIRE(ou.u[1] == of.u[1]);
    a[state::theta] += 1e-4f;
    b[state::theta] += 1e-4f;
  }
  // Refused: the error names the field, the controller carries on exactly as before.
  C copy = used;
  const Status st = used.init(bad);
  REQUIRE_FALSE(st.ok());
  CHECK(std::string(st.error().field) == field);
  const auto o1 = used.update(a, ref, 1e-3f), o2 = copy.update(a, ref, 1e-3f);
  CHECK(o1.u[0] == o2.u[0]);
  CHECK(o1.u[1] == o2.u[1]);
}
}  // namespace

TEST_CASE("in-place init: cascade", "[control][init]") {
  const CascadeParams<float> good = designed_cascade<float>(Algorithm::generalized);
  CascadeParams<float> bad = good;
  bad.c1 = -1.0f;
  check_init<CascadeController<float>>(good, bad, "c1");
}

TEST_CASE("in-place init: single loop (pitch and buoyancy)", "[control][init]") {
  const SingleLoopParams<float> good =
      table3_single_loop<float>(PaperScenario::nominal, Algorithm::generalized);
  SingleLoopParams<float> bad = good;
  bad.buoyancy.u_b_max = -1.0f;
  SingleLoopController<float> c = SingleLoopController<float>::create(good).value();
  const Status st = c.init(bad);
  REQUIRE_FALSE(st.ok());
  check_init<SingleLoopController<float>>(good, bad, st.error().field);
  CHECK(std::string(st.error().field).find("u_b_max") != std::string::npos);
}

TEST_CASE("in-place init: the algorithm variant switches kind in its own storage",
          "[control][init]") {
  AlgorithmParams<float> stw = stw_gains(1.0f, 0.5f);
  AlgorithmParams<float> vgstw = vgstw_gains(1.0f, 0.1f, 1.0f);
  AlgorithmParams<float> variable;
  variable.kind = Algorithm::variable_gain;
  variable.variable_gain.beta = 1.0f;
  variable.variable_gain.epsilon = 0.5f;
  variable.variable_gain.delta = 0.1f;
  variable.variable_gain.bounds.g1 = 0.2f;
  variable.variable_gain.bounds.g2 = 0.1f;
  REQUIRE(variable.validate().ok());

  SuperTwistingAlgorithm<float> a;
  for (const AlgorithmParams<float>* p : {&stw, &variable, &vgstw, &stw}) {
    for (int k = 0; k < 50; ++k)  // state that init must throw away
      (void)a.update(0.3f, 1e-3f);
    REQUIRE(a.init(*p).ok());
    CHECK(a.kind() == p->kind);
    CHECK(a.state().z() == 0.0f);
    SuperTwistingAlgorithm<float> fresh = SuperTwistingAlgorithm<float>::create(*p).value();
    for (int k = 0; k < 100; ++k) {  // init() == create(): bit for bit
      const float s = 0.2f * std::cos(0.05f * float(k));
      REQUIRE(a.update(s, 1e-3f) == fresh.update(s, 1e-3f));
    }
  }

  // Refused: the field is named and the active algorithm carries on unchanged.
  AlgorithmParams<float> bad = variable;
  bad.variable_gain.bounds.g1 = -1.0f;
  SuperTwistingAlgorithm<float> copy = a;
  const Status st = a.init(bad);
  REQUIRE_FALSE(st.ok());
  CHECK(std::string(st.error().field) == "g1");
  CHECK(a.kind() == Algorithm::stw);
  CHECK(a.update(0.1f, 1e-3f) == copy.update(0.1f, 1e-3f));
  AlgorithmParams<float> unknown = stw;
  unknown.kind = static_cast<Algorithm>(7);
  const Status su = a.init(unknown);
  REQUIRE_FALSE(su.ok());
  CHECK(std::string(su.error().field) == "algorithm");
}

TEST_CASE("in-place init: each algorithm on its own", "[control][init]") {
  SuperTwisting<float> s = SuperTwisting<float>::create(stw_gains(1.0f, 0.5f).stw).value();
  for (int k = 0; k < 20; ++k)
    (void)s.update(0.5f, 1e-3f);
  REQUIRE(s.z() != 0.0f);
  SuperTwistingParams<float> bad = s.params();
  bad.k1 = -1.0f;
  const Status refused = s.init(bad);
  REQUIRE_FALSE(refused.ok());
  CHECK(std::string(refused.error().field) == "k1");
  CHECK(s.z() != 0.0f);  // unchanged
  REQUIRE(s.init(stw_gains(2.0f, 0.5f).stw).ok());
  CHECK(s.z() == 0.0f);
  CHECK(s.params().k1 == 2.0f);

  VariableGainSuperTwistingParams<float> vp;
  vp.beta = 1.0f;
  vp.epsilon = 0.5f;
  vp.delta = 0.1f;
  vp.bounds.g1 = 0.2f;
  VariableGainSuperTwisting<float> v;
  REQUIRE(v.init(vp).ok());
  VariableGainSuperTwisting<float> fresh = VariableGainSuperTwisting<float>::create(vp).value();
  for (int k = 0; k < 50; ++k)
    REQUIRE(v.update(0.1f, 1e-3f) == fresh.update(0.1f, 1e-3f));
  vp.epsilon = -1.0f;
  CHECK_FALSE(v.init(vp).ok());
  CHECK(v.z() == fresh.z());
}
