// SPDX-License-Identifier: MIT
#pragma once
// Run-time choice of one of the super-twisting algorithms (STW, generalised, variable gain), for
// controllers whose algorithm is picked by configuration. No heap, no virtuals, no exceptions:
// the object holds only the active algorithm (a tagged union) and forwards to it.
//
// AlgorithmList below is the one list of algorithms: validation, creation, update, the
// continuous form, the names (algorithm_names) and the tests all iterate over it. A new
// algorithm is its header (its Params with a `name`), an enumerator of Algorithm, its parameters
// in AlgorithmParams and one line in the list; the scenario reader's gain keys are in
// apps/scenario/keys.hpp.

#include <array>
#include <cstddef>
#include <cstring>
#include <new>
#include <string_view>
#include <type_traits>
#include <utility>

#include "aug/control/generalized_super_twisting.hpp"
#include "aug/control/super_twisting.hpp"
#include "aug/control/variable_gain_super_twisting.hpp"
#include "aug/core/result.hpp"

namespace aug::control {

enum class Algorithm {
  stw,            ///< classic super-twisting (Levant 1993)
  generalized,    ///< phi1/phi2 with constant gains: the paper's "VGSTW" (Table 3)
  variable_gain,  ///< Davila, Moreno & Fridman (2010): k1(t,x), k2(t,x) from perturbation bounds
};

template <class Scalar>
struct AlgorithmParams;

namespace detail {
template <class Scalar>
[[nodiscard]] Status validate_algorithm(const AlgorithmParams<Scalar>& a) noexcept;
}  // namespace detail

/// The configuration of one algorithm: `kind` says which; only that member's parameters are used.
template <class Scalar>
struct AlgorithmParams {
  Algorithm kind = Algorithm::stw;
  SuperTwistingParams<Scalar> stw{};                        ///< used when kind == stw
  GeneralizedSuperTwistingParams<Scalar> generalized{};     ///< used when kind == generalized
  VariableGainSuperTwistingParams<Scalar> variable_gain{};  ///< kind == variable_gain

  /// The active algorithm's check; an unknown kind is refused with field "algorithm".
  [[nodiscard]] Status validate() const noexcept { return detail::validate_algorithm(*this); }
};

namespace detail {

/// One entry of the algorithm list: its enumerator, its implementation (with `Params`, a static
/// `create(Params)`, `update(s, dt)`, `continuous(s, z)`, derived from SuperTwistingState), and
/// the member of AlgorithmParams that holds its parameters.
template <Algorithm Kind, class Impl, auto Member>
struct AlgorithmEntry {
  static constexpr Algorithm kind = Kind;
  using type = Impl;
  using params_type = typename Impl::Params;

  template <class Scalar>
  static const params_type& params(const AlgorithmParams<Scalar>& a) noexcept {
    return a.*Member;
  }
  template <class Scalar>
  static params_type& params(AlgorithmParams<Scalar>& a) noexcept {
    return a.*Member;
  }
};

template <class... Entries>
struct TypeList {
  static constexpr std::size_t size = sizeof...(Entries);
};

template <std::size_t I, class List>
struct ListAt;
template <class Head, class... Tail>
struct ListAt<0, TypeList<Head, Tail...>> {
  using type = Head;
};
template <std::size_t I, class Head, class... Tail>
struct ListAt<I, TypeList<Head, Tail...>> {
  using type = typename ListAt<I - 1, TypeList<Tail...>>::type;
};

}  // namespace detail

/// THE list of algorithms.
template <class Scalar>
using AlgorithmList = detail::TypeList<
    detail::AlgorithmEntry<Algorithm::stw, SuperTwisting<Scalar>, &AlgorithmParams<Scalar>::stw>,
    detail::AlgorithmEntry<Algorithm::generalized, GeneralizedSuperTwisting<Scalar>,
                           &AlgorithmParams<Scalar>::generalized>,
    detail::AlgorithmEntry<Algorithm::variable_gain, VariableGainSuperTwisting<Scalar>,
                           &AlgorithmParams<Scalar>::variable_gain>>;

namespace detail {

template <std::size_t I, class Scalar>
using AlgorithmAt = typename ListAt<I, AlgorithmList<Scalar>>::type;

template <class Scalar, std::size_t I = 0>
Status validate_algorithm_from(const AlgorithmParams<Scalar>& a) noexcept {
  if constexpr (I < AlgorithmList<Scalar>::size) {
    using E = AlgorithmAt<I, Scalar>;
    if (a.kind == E::kind) return E::params(a).validate();
    return validate_algorithm_from<Scalar, I + 1>(a);
  } else {
    return Error{"algorithm", "unknown kind", static_cast<double>(a.kind)};
  }
}

template <class Scalar>
Status validate_algorithm(const AlgorithmParams<Scalar>& a) noexcept {
  return validate_algorithm_from<Scalar>(a);
}

template <class Scalar, class F, std::size_t I = 0>
void visit_params_from(AlgorithmParams<Scalar>& a, F& f) {
  if constexpr (I < AlgorithmList<Scalar>::size) {
    using E = AlgorithmAt<I, Scalar>;
    if (a.kind == E::kind) return f(E::params(a));
    visit_params_from<Scalar, F, I + 1>(a, f);
  }
}

/// Storage for exactly one of Ts (a recursive union: as large as the largest alternative).
template <class... Ts>
union AlgorithmStorage;
template <class T>
union AlgorithmStorage<T> {
  T head;
  AlgorithmStorage() noexcept : head() {}
};
template <class T, class... Ts>
union AlgorithmStorage<T, Ts...> {
  T head;
  AlgorithmStorage<Ts...> tail;
  AlgorithmStorage() noexcept : head() {}
};

template <std::size_t I, class Storage>
auto& storage_get(Storage& s) noexcept {
  if constexpr (I == 0) {
    return s.head;
  } else {
    return storage_get<I - 1>(s.tail);
  }
}

template <class List>
struct StorageOf;
template <class... Entries>
struct StorageOf<TypeList<Entries...>> {
  using type = AlgorithmStorage<typename Entries::type...>;
};

}  // namespace detail

/// The algorithms' names, in list order: each one's Params::name (aug/scenario/names.hpp).
template <class... Entries>
constexpr std::array<std::pair<Algorithm, std::string_view>, sizeof...(Entries)> algorithm_names(
    detail::TypeList<Entries...>) noexcept {
  return {{{Entries::kind, Entries::params_type::name}...}};
}

/// Calls f with the parameters of a's active algorithm (its member of AlgorithmParams): for what
/// every algorithm has alike (discretisation, limits), without a case per algorithm.
template <class Scalar, class F>
void visit_params(AlgorithmParams<Scalar>& a, F&& f) {
  detail::visit_params_from<Scalar>(a, f);
}

template <class Scalar>
class SuperTwistingAlgorithm {
 public:
  using Params = AlgorithmParams<Scalar>;
  using List = AlgorithmList<Scalar>;

  /// The default STW algorithm (zero gains, output always zero); build one with create().
  SuperTwistingAlgorithm() = default;

  [[nodiscard]] static Result<SuperTwistingAlgorithm> create(const Params& p) noexcept {
    return aug::detail::create_by_init<SuperTwistingAlgorithm>(p);
  }

  /// In-place form of create() (MCU start-up: no Result chain on the stack): validates p, then
  /// makes p.kind's algorithm the active one, built in this object's storage, reset. On an
  /// error this object is left unchanged.
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (st) emplace<0>(p);
    return st;
  }

  Algorithm kind() const noexcept { return kind_; }

  [[nodiscard]] Derivative<Scalar> continuous(Scalar s, Scalar z) const noexcept {
    return dispatch(*this, [&](const auto& a) { return a.continuous(s, z); });
  }

  /// One sample: the output v_k (the held output when the sample is refused; see state()). Not
  /// [[nodiscard]]: the output is also state().output().
  Scalar update(Scalar s, Scalar dt) noexcept {
    return dispatch(*this, [&](auto& a) { return a.update(s, dt); });
  }

  /// As continuous(s, z) / update(s, dt), with this sample's perturbation bounds g1(t,x),
  /// g2(t,x) for the variable-gain algorithm; the other algorithms have no bounds and ignore them.
  [[nodiscard]] Derivative<Scalar> continuous(Scalar s, Scalar z,
                                              const PerturbationBounds<Scalar>& b) const noexcept {
    if (const auto* a = get_if<Algorithm::variable_gain>()) return a->continuous(s, z, b);
    return continuous(s, z);
  }
  Scalar update(Scalar s, Scalar dt, const PerturbationBounds<Scalar>& b) noexcept {
    if (auto* a = get_if<Algorithm::variable_gain>()) return a->update(s, dt, b);
    return update(s, dt);
  }

  /// The shared state (z, output, fault, limits) of the active algorithm.
  const detail::SuperTwistingState<Scalar>& state() const noexcept {
    return dispatch(*this,
                    [](const auto& a) -> const detail::SuperTwistingState<Scalar>& { return a; });
  }
  detail::SuperTwistingState<Scalar>& state() noexcept {
    return dispatch(*this, [](auto& a) -> detail::SuperTwistingState<Scalar>& { return a; });
  }

  /// The active algorithm as its own type, or nullptr when another one is active.
  template <Algorithm K>
  const auto* get_if() const noexcept {
    return get_if_from<K, 0>(*this);
  }
  template <Algorithm K>
  auto* get_if() noexcept {
    return get_if_from<K, 0>(*this);
  }

 private:
  using Storage = typename detail::StorageOf<List>::type;

  template <std::size_t I>
  void emplace(const Params& p) noexcept {
    using E = detail::AlgorithmAt<I, Scalar>;
    if constexpr (I + 1 < List::size) {
      if (p.kind != E::kind) {
        emplace<I + 1>(p);
        return;
      }
    }
    using T = typename E::type;
    static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
                  "the algorithms are held in a union: trivially copyable and destructible");
    // Every byte defined (a copy of the union copies the bytes past a smaller alternative too).
    std::memset(static_cast<void*>(&storage_), 0, sizeof(storage_));
    T* a = ::new (static_cast<void*>(&detail::storage_get<I>(storage_))) T();
    const Status st = a->init(E::params(p));  // validated by init(p): cannot fail here
    (void)st;
    kind_ = E::kind;
  }

  // Calls f with the active algorithm (the list order decides; kind_ always names an entry).
  template <std::size_t I = 0, class Self, class F>
  static decltype(auto) dispatch(Self& self, F&& f) noexcept {
    if constexpr (I + 1 < List::size) {
      if (self.kind_ != detail::AlgorithmAt<I, Scalar>::kind) {
        return dispatch<I + 1>(self, static_cast<F&&>(f));
      }
    }
    return f(detail::storage_get<I>(self.storage_));
  }

  template <Algorithm K, std::size_t I, class Self>
  static auto* get_if_from(Self& self) noexcept {
    using E = detail::AlgorithmAt<I, Scalar>;
    if constexpr (E::kind == K) {
      return self.kind_ == K ? &detail::storage_get<I>(self.storage_) : nullptr;
    } else {
      static_assert(I + 1 < List::size, "no such algorithm in AlgorithmList");
      return get_if_from<K, I + 1>(self);
    }
  }

  Storage storage_{};
  Algorithm kind_ = detail::AlgorithmAt<0, Scalar>::kind;
};

}  // namespace aug::control
