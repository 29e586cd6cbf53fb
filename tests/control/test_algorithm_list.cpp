// SPDX-License-Identifier: MIT
// The run-time algorithm choice (SuperTwistingAlgorithm) is driven by one list, AlgorithmList:
// every test here iterates over it, so a new algorithm in the list is tested without a new test
// (only sample_params() below needs its parameters).

#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "aug/control/super_twisting_algorithm.hpp"

using aug::control::Algorithm;
using aug::control::AlgorithmList;
using aug::control::AlgorithmParams;
using aug::control::SuperTwistingAlgorithm;

namespace {

/// Valid parameters of each algorithm of the list (a new one fails to compile here).
template <class P, class Scalar>
P sample_params() {
  P p;
  if constexpr (std::is_same_v<P, aug::control::VariableGainSuperTwistingParams<Scalar>>) {
    p.beta = Scalar(1);
    p.epsilon = Scalar(0.5);
    p.delta = Scalar(0.1);
    p.k3 = Scalar(0.2);
    p.bounds = {Scalar(0), Scalar(2)};
  } else if constexpr (std::is_same_v<P, aug::control::GeneralizedSuperTwistingParams<Scalar>>) {
    p.k1 = Scalar(1.5);
    p.k2 = Scalar(1.1);
    p.k3 = Scalar(0.3);
  } else {
    static_assert(std::is_same_v<P, aug::control::SuperTwistingParams<Scalar>>,
                  "add the new algorithm's parameters to sample_params()");
    p.k1 = Scalar(1.5);
    p.k2 = Scalar(1.1);
  }
  p.limits.v_min = Scalar(-1);  // the first samples saturate: the limits are exercised too
  return p;
}

template <class Scalar, class... Entries>
constexpr std::size_t largest(aug::control::detail::TypeList<Entries...>) {
  std::size_t m = 0;
  for (const std::size_t s : {sizeof(typename Entries::type)...})
    m = s > m ? s : m;
  return m;
}

template <class Scalar, class... Entries>
constexpr std::size_t sum(aug::control::detail::TypeList<Entries...>) {
  return (sizeof(typename Entries::type) + ...);
}

template <class Scalar>
void check_size() {
  using A = SuperTwistingAlgorithm<Scalar>;
  constexpr std::size_t big = largest<Scalar>(AlgorithmList<Scalar>{});
  // The largest alternative plus the tag (rounded up to the alignment), nothing more.
  constexpr std::size_t tagged =
      (big + sizeof(Algorithm) + alignof(A) - 1) / alignof(A) * alignof(A);
  static_assert(sizeof(A) <= tagged, "SuperTwistingAlgorithm must hold only the active algorithm");
  static_assert(sizeof(A) < sum<Scalar>(AlgorithmList<Scalar>{}),
                "not the algorithms side by side");
  static_assert(std::is_trivially_copyable<A>::value && std::is_trivially_destructible<A>::value,
                "copied into C storage and never destroyed");
  WARN("sizeof(SuperTwistingAlgorithm<" << (sizeof(Scalar) == 4 ? "float" : "double")
                                        << ">) = " << sizeof(A) << ", largest alternative " << big);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_CASE("SuperTwistingAlgorithm holds only the active algorithm", "[control][algorithm]") {
  check_size<float>();
  check_size<double>();
}

TEMPLATE_LIST_TEST_CASE("Every algorithm of the list: validate, create, update, continuous",
                        "[control][algorithm]", AlgorithmList<double>) {
  using Scalar = double;
  using E = TestType;
  using Impl = typename E::type;
  using P = typename E::params_type;

  // validate: the active member decides; zero gains are refused with a named field.
  AlgorithmParams<Scalar> a;
  a.kind = E::kind;
  {
    const aug::Status st = a.validate();
    REQUIRE_FALSE(st.ok());
    CHECK(std::strlen(st.error().field) > 0);
    CHECK_FALSE(SuperTwistingAlgorithm<Scalar>::create(a).ok());
  }
  E::params(a) = sample_params<P, Scalar>();
  REQUIRE(a.validate().ok());

  // The name list holds this algorithm under its Params::name, once.
  {
    int found = 0;
    for (const auto& entry : aug::control::algorithm_names(AlgorithmList<Scalar>{}))
      if (entry.first == E::kind && entry.second == P::name) ++found;
    CHECK(found == 1);
    CHECK_FALSE(P::name.empty());
  }

  // visit_params: the active member, and only it, is the one visited.
  {
    AlgorithmParams<Scalar> v = a;
    int visits = 0;
    aug::control::visit_params(v, [&](auto& p) {
      ++visits;
      CHECK(static_cast<const void*>(&p) == static_cast<const void*>(&E::params(v)));
      p.limits.z_max = Scalar(0.5);
    });
    CHECK(visits == 1);
    CHECK(E::params(v).limits.z_max == Scalar(0.5));
    CHECK(v.stw.limits.z_max == (E::kind == Algorithm::stw ? Scalar(0.5) : a.stw.limits.z_max));
  }

  // gain_fields: distinct names, each reaching its own field, refused by validate() under its
  // own name when it breaks its rule (the reader maps validate()'s errors to keys by them).
  {
    const auto fields = P::gain_fields();
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto& g = fields[i];
      INFO(P::name << " gain " << g.name);
      CHECK(std::strlen(g.name) > 0);
      for (std::size_t j = 0; j < i; ++j)
        CHECK(std::strcmp(g.name, fields[j].name) != 0);
      P p = sample_params<P, Scalar>();
      g.of(p) = Scalar(0.25);
      CHECK(g.of(p) == Scalar(0.25));
      for (std::size_t j = 0; j < fields.size(); ++j)
        if (j != i) CHECK(fields[j].of(p) == fields[j].of(E::params(a)));
      if (g.rule == aug::control::GainRule::number) continue;
      g.of(p) = g.rule == aug::control::GainRule::required_positive ? Scalar(0) : Scalar(-1);
      const auto st = p.validate();
      REQUIRE_FALSE(st.ok());
      CHECK(std::string(st.error().field) == g.name);
    }
  }

  // create: the chosen algorithm, and only it, is active.
  auto r = SuperTwistingAlgorithm<Scalar>::create(a);
  REQUIRE(r.ok());
  SuperTwistingAlgorithm<Scalar> alg = r.value();
  CHECK(alg.kind() == E::kind);
  REQUIRE(alg.template get_if<E::kind>() != nullptr);
  CHECK(alg.template get_if<E::kind>()->params().discretisation == E::params(a).discretisation);

  // update / continuous / state: the same numbers, bit for bit, as the algorithm on its own.
  auto direct_r = Impl::create(E::params(a));
  REQUIRE(direct_r.ok());
  Impl direct = direct_r.value();
  Scalar s = Scalar(1.3);
  const Scalar h = Scalar(0.01);
  bool saturated = false;
  for (int k = 0; k < 400; ++k) {
    const auto d_alg = alg.continuous(s, alg.state().z());
    const auto d_dir = direct.continuous(s, direct.z());
    CHECK(same_bits(d_alg.v, d_dir.v));
    CHECK(same_bits(d_alg.z_dot, d_dir.z_dot));
    const Scalar v_alg = alg.update(s, h);
    const Scalar v_dir = direct.update(s, h);
    REQUIRE(same_bits(v_alg, v_dir));
    REQUIRE(same_bits(alg.state().z(), direct.z()));
    saturated = saturated || alg.state().saturation() != aug::control::Saturation::none;
    s += h * (v_alg + Scalar(0.1) * std::sin(Scalar(0.05) * k));
  }
  CHECK(saturated);
  CHECK(std::abs(s) < Scalar(0.1));

  // The fault of the active algorithm is the one state() reports.
  const Scalar held = alg.update(std::numeric_limits<Scalar>::quiet_NaN(), h);
  CHECK(held == direct.output());
  CHECK(alg.state().fault());
}

TEST_CASE("An unknown algorithm kind is refused", "[control][algorithm]") {
  AlgorithmParams<float> a;
  int bad = 17;
  std::memcpy(&a.kind, &bad, sizeof bad);
  const aug::Status st = a.validate();
  REQUIRE_FALSE(st.ok());
  CHECK(std::strcmp(st.error().field, "algorithm") == 0);
  CHECK_FALSE(SuperTwistingAlgorithm<float>::create(a).ok());
}

TEST_CASE("get_if names the active algorithm only", "[control][algorithm]") {
  AlgorithmParams<float> a;
  a.kind = Algorithm::generalized;
  a.generalized = sample_params<aug::control::GeneralizedSuperTwistingParams<float>, float>();
  const auto alg = SuperTwistingAlgorithm<float>::create(a).value();
  CHECK(alg.get_if<Algorithm::generalized>() != nullptr);
  CHECK(alg.get_if<Algorithm::stw>() == nullptr);
  CHECK(alg.get_if<Algorithm::variable_gain>() == nullptr);
  // Default-constructed: the zero-gain STW.
  const SuperTwistingAlgorithm<float> d;
  CHECK(d.kind() == Algorithm::stw);
  CHECK(d.get_if<Algorithm::stw>() != nullptr);
}
