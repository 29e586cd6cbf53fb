// SPDX-License-Identifier: MIT
#pragma once
// The closed loop: a control structure flying a simulated plant, for any plant that models the
// concept below (the glider's is aug/world/glider_plant.hpp; tests fly a pendulum through the same
// loop).
//  - sampled:    the controller runs every Ts with zero-order hold; the plant is advanced between
//                samples by a plant integrator (RK4 substeps or CVODE), which never sees sign().
//  - continuous: the controller's integral states are states of the closed-loop ODE next to the
//                plant, integrated by fixed-step RK4 (the Simulink-style reproduction).
// A recorder receives one Plant::Row per control sample; the run stops when the state leaves the
// plant's envelope (unless told to go on until the state is no longer finite).
//
// Plant concept (the simulated world: the vehicle with its disturbances and parameter events):
//   using State, Input (fixed-size Eigen column vectors), Reference, Known, Row;
//   void apply_events(double t);                            // parameter changes due at t
//   State derivative(double t, const State& x, const Input& u) const;  // u: held commands
//   Input disturbance(double t, const State& x) const;      // what the world adds to u
//   Known known(const Input& d) const;                      // what the controller is told of d
//   EnvelopeCheck check(const State& x) const;              // inside the model's valid region?
//   Row row(t, x, ref, sample, d) const;                    // one trace row
//   optional: State measure(double t, const State& x);      // what the controller receives
//                                                           // (sampled mode; default: x)
//   optional: Input actuate(t, dt, x, ref, sample);         // what the actuators apply over
//                                                           // the sample (sampled; default: u)
// References: a constant Plant::Reference, or a callable ref(t) (or ref(t, x), e.g. a mission's
//   inflection logic on the true depth) -> Plant::Reference called once per control sample in
//   time order (e.g. a reference shaper); held over the sample interval. A generator with
//   `bool finished() const` ends the run (status ok) after the sample where it returns true.
// Loop concept: Sample update(x, ref, dt, known) (Sample has .u); for the continuous mode also
//   integral_count, Integrals, initial_integrals(x), continuous(x, ref, z, z_dot, known).
// is_plant_v and is_loop_v check both at compile time; simulate() refuses a type that does not
// model them with a message that lists what the concept needs.

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>
#include <utility>

#include "aug/core/result.hpp"
#include "aug/sim/rk4.hpp"

namespace aug::sim {

enum class Mode { sampled, continuous };

/// Timing of a run; plant-independent.
struct LoopOptions {
  double duration = 60.0;     ///< [s]
  double sample_time = 1e-3;  ///< control sample time Ts [s]
  Mode mode = Mode::sampled;
  int rk4_substeps = 1;  ///< RK4 steps per sample (plant in sampled mode, ODE in continuous)
  /// Keep integrating after the first envelope exit, until the state stops being finite.
  bool continue_past_envelope = false;

  [[nodiscard]] Status validate() const noexcept {
    if (!std::isfinite(duration) || !(duration > 0))
      return Error{"duration", "must be > 0", duration};
    if (!std::isfinite(sample_time) || !(sample_time > 0))
      return Error{"sample_time", "must be > 0", sample_time};
    if (sample_time > duration)
      return Error{"sample_time", "must not exceed the duration", sample_time, true, duration};
    if (duration / sample_time > 1e9)
      return Error{"sample_time", "too many samples for the duration", sample_time};
    if (rk4_substeps < 1) return Error{"rk4_substeps", "must be >= 1", double(rk4_substeps)};
    return Ok{};
  }
};

/// How a run ended. simulate() sets the first three: ok (completed), envelope (left the plant's
/// valid region), solver (the integrator failed). The others are verdicts a runner gives a
/// completed run on its metrics (the glider's: judge() in aug/scenario/run_outcome.hpp):
/// saturated (out of authority), stalled (too slow too long), off_target (never on its target),
/// low_margin (in spec, but with little authority left: a warning).
enum class RunStatus { ok, envelope, solver, saturated, stalled, off_target, low_margin };

struct RunResult {
  RunStatus status = RunStatus::ok;
  char reason[384] = {};  ///< empty when ok
  double t_end = 0;       ///< time of the last recorded row [s]
  double first_exit_time = std::numeric_limits<double>::quiet_NaN();  ///< first envelope exit [s]
  long samples = 0;                                                   ///< rows recorded
};

/// Why a state is outside the envelope; empty reason = inside. Built every sample: only the
/// reason's terminator is initialised (not the whole buffer).
struct EnvelopeCheck {
  bool inside = true;
  char reason[96];
  EnvelopeCheck() noexcept { reason[0] = '\0'; }
};

/// What a plant integrator reports for one sample interval (built every sample, as above).
struct AdvanceResult {
  bool ok = true;
  char reason[320];
  AdvanceResult() noexcept { reason[0] = '\0'; }
};

/// The plant integrator of the sampled mode: fixed-step RK4 with n substeps per sample.
struct Rk4PlantIntegrator {
  int substeps = 1;
  template <class System, class State>
  AdvanceResult operator()(System& sys, State& x, double t0, double t1) const noexcept {
    AdvanceResult r;
    const Status s = Rk4<State>{}.integrate_n(sys, x, t0, t1, substeps);
    if (!s.ok()) {
      r.ok = false;
      std::snprintf(r.reason, sizeof r.reason, "rk4: %s", s.error().reason);
    }
    return r;
  }
};

namespace detail {
/// Bookkeeping of envelope exits; returns true when the run must stop.
template <class Plant>
bool envelope_stop(const Plant& plant, const LoopOptions& o, const typename Plant::State& x,
                   double t, RunResult& res) {
  const EnvelopeCheck c = plant.check(x);
  if (c.inside) return false;
  if (res.status == RunStatus::ok) {
    res.status = RunStatus::envelope;
    res.first_exit_time = t;
    std::snprintf(res.reason, sizeof res.reason, "envelope: %s at t=%.6g s", c.reason, t);
  }
  return !o.continue_past_envelope || !x.allFinite();
}

/// Whether Loop has the continuous form (integral_count, Integrals, continuous()); a sampled-only
/// controller flies in sampled mode without it.
template <class Loop, class = void>
struct has_continuous_form : std::false_type {};
template <class Loop>
struct has_continuous_form<Loop,
                           std::void_t<decltype(Loop::integral_count), typename Loop::Integrals>>
    : std::true_type {};

/// What the controller receives of x: the plant's measurement model, if it has one.
template <class Plant, class = void>
struct has_measure : std::false_type {};
template <class Plant>
struct has_measure<Plant, std::void_t<decltype(std::declval<Plant&>().measure(
                              0.0, std::declval<const typename Plant::State&>()))>>
    : std::true_type {};
template <class Plant>
typename Plant::State measured(Plant& plant, double t, const typename Plant::State& x) {
  if constexpr (has_measure<Plant>::value)
    return plant.measure(t, x);
  else
    return x;
}

/// What the actuators apply over [t, t + dt]: the plant's actuator model, if it has one.
template <class Plant, class Sample, class = void>
struct has_actuate : std::false_type {};
template <class Plant, class Sample>
struct has_actuate<
    Plant, Sample,
    std::void_t<decltype(std::declval<Plant&>().actuate(
        0.0, 0.0, std::declval<const typename Plant::State&>(),
        std::declval<const typename Plant::Reference&>(), std::declval<const Sample&>()))>>
    : std::true_type {};
template <class Plant, class Sample>
typename Plant::Input applied(Plant& plant, double t, double dt, const typename Plant::State& x,
                              const typename Plant::Reference& ref, const Sample& cs) {
  if constexpr (has_actuate<Plant, Sample>::value)
    return plant.actuate(t, dt, x, ref, cs);
  else
    return cs.u;
}

/// The reference of the sample at t (state x): a constant, or the value of a reference generator.
template <class Reference, class Refs, class State>
Reference reference_at(Refs& refs, double t, const State& x) {
  if constexpr (std::is_invocable_v<Refs&, double, const State&>)
    return refs(t, x);
  else if constexpr (std::is_invocable_v<Refs&, double>)
    return refs(t);
  else
    return refs;
}

/// Whether a reference generator has ended the run (a mission's last leg; else never).
template <class Refs, class = void>
struct has_finished : std::false_type {};
template <class Refs>
struct has_finished<Refs, std::void_t<decltype(std::declval<const Refs&>().finished())>>
    : std::true_type {};
template <class Refs>
bool refs_finished(const Refs& refs) {
  if constexpr (has_finished<Refs>::value)
    return refs.finished();
  else
    return false;
}

/// The Plant concept's types (State, Input, Reference, Known, Row) and members, checked by
/// simulate() with a message that names what is missing.
template <class P, class = void>
struct has_plant_types : std::false_type {};
template <class P>
struct has_plant_types<P, std::void_t<typename P::State, typename P::Input, typename P::Reference,
                                      typename P::Known, typename P::Row>> : std::true_type {};
template <class P, class = void>
struct has_plant_members : std::false_type {};
template <class P>
struct has_plant_members<
    P,
    std::void_t<decltype(std::declval<P&>().apply_events(0.0)),
                decltype(std::declval<const P&>().derivative(
                    0.0, std::declval<const typename P::State&>(),
                    std::declval<const typename P::Input&>())),
                decltype(std::declval<const P&>().disturbance(
                    0.0, std::declval<const typename P::State&>())),
                decltype(std::declval<const P&>().known(std::declval<const typename P::Input&>())),
                decltype(std::declval<const P&>().check(std::declval<const typename P::State&>()))>>
    : std::bool_constant<std::is_convertible_v<decltype(std::declval<const P&>().derivative(
                                                   0.0, std::declval<const typename P::State&>(),
                                                   std::declval<const typename P::Input&>())),
                                               typename P::State> &&
                         std::is_convertible_v<decltype(std::declval<const P&>().check(
                                                   std::declval<const typename P::State&>())),
                                               EnvelopeCheck>> {};
/// The Loop concept for Plant: update(x, ref, dt, known) returns a Sample with a member u.
template <class L, class P, class = void>
struct has_loop_update : std::false_type {};
template <class L, class P>
struct has_loop_update<
    L, P,
    std::void_t<decltype(std::declval<L&>()
                             .update(std::declval<const typename P::State&>(),
                                     std::declval<const typename P::Reference&>(), 0.0,
                                     std::declval<const typename P::Known&>())
                             .u)>> : std::true_type {};
}  // namespace detail

/// Whether P models the Plant concept (the comment at the top of this file).
template <class P>
constexpr bool is_plant_v = [] {
  if constexpr (detail::has_plant_types<P>::value)
    return detail::has_plant_members<P>::value;
  else
    return false;
}();
/// Whether L models the Loop concept for plant P.
template <class L, class P>
constexpr bool is_loop_v = [] {
  if constexpr (is_plant_v<P>)
    return detail::has_loop_update<L, P>::value;
  else
    return false;
}();

/// Runs the closed loop from x0. `loop` is already created and reset; `advance` is the
/// sampled-mode plant integrator; `record(const Plant::Row&)` receives each sample.
template <class Plant, class Loop, class Refs, class Advance, class Record>
RunResult simulate(Plant& plant, Loop& loop, const typename Plant::State& x0, Refs&& refs,
                   const LoopOptions& o, Advance&& advance, Record&& record) {
  static_assert(detail::has_plant_types<Plant>::value,
                "simulate: the plant must define the types State, Input, Reference, Known and "
                "Row (the Plant concept, aug/sim/closed_loop.hpp)");
  static_assert(is_plant_v<Plant>,
                "simulate: the plant must have apply_events(t), State derivative(t, x, u) const, "
                "disturbance(t, x) const, known(d) const and EnvelopeCheck check(x) const (the "
                "Plant concept, aug/sim/closed_loop.hpp)");
  static_assert(is_loop_v<Loop, Plant>,
                "simulate: the controller must have update(x, ref, dt, known) returning a sample "
                "with a member u (the Loop concept, aug/sim/closed_loop.hpp)");
  using State = typename Plant::State;
  using Input = typename Plant::Input;
  using Reference = typename Plant::Reference;
  RunResult res;
  const double Ts = o.sample_time;
  // Samples 0..n with n Ts <= duration (never past it; 1e-9 absorbs the rounding of 60 / 0.001).
  const long n = static_cast<long>(std::floor(o.duration / Ts + 1e-9));

  if (o.mode == Mode::sampled) {
    State x = x0;
    for (long k = 0;; ++k) {
      const double t = double(k) * Ts;
      plant.apply_events(t);
      const bool stop = detail::envelope_stop(plant, o, x, t, res);
      const Reference ref = detail::reference_at<Reference>(refs, t, x);
      const Input d = plant.disturbance(t, x);
      const State y = detail::measured(plant, t, x);
      const auto cs = loop.update(y, ref, Ts, plant.known(d));
      const Input u_held = detail::applied(plant, t, Ts, x, ref, cs);
      record(plant.row(t, x, ref, cs, d));
      res.t_end = t;
      ++res.samples;
      if (stop || k == n || detail::refs_finished(refs)) break;
      auto sys = [&](const State& xs, State& dx, double ts) {
        dx = plant.derivative(ts, xs, u_held);
      };
      const AdvanceResult a = advance(sys, x, t, t + Ts);
      if (!a.ok) {
        res.status = RunStatus::solver;
        std::snprintf(res.reason, sizeof res.reason, "solver: %s at t=%.6g s", a.reason, t);
        break;
      }
    }
    return res;
  }

  if constexpr (!detail::has_continuous_form<Loop>::value) {
    res.status = RunStatus::solver;
    std::snprintf(res.reason, sizeof res.reason,
                  "continuous mode: this controller has no continuous form (use sampled mode)");
    return res;
  } else {
    // Continuous mode: [plant state; integrals] integrated together by RK4.
    constexpr int nx = State::RowsAtCompileTime;
    constexpr int nz = Loop::integral_count;
    using Augmented = Eigen::Matrix<double, nx + nz, 1>;
    using Integrals = typename Loop::Integrals;
    Augmented y;
    y << x0, loop.initial_integrals(x0);
    Reference ref = detail::reference_at<Reference>(refs, 0.0, x0);
    auto evaluate = [&](const Augmented& ya, double ts, Integrals& z_dot, Input& d) {
      const State xs = ya.template head<nx>();
      const Integrals z = ya.template tail<nz>();
      d = plant.disturbance(ts, xs);
      return loop.continuous(xs, ref, z, z_dot, plant.known(d));
    };
    auto sys = [&](const Augmented& ya, Augmented& dy, double ts) {
      Integrals z_dot;
      Input d;
      const auto cs = evaluate(ya, ts, z_dot, d);
      const State xs = ya.template head<nx>();
      dy << plant.derivative(ts, xs, cs.u), z_dot;
    };
    const Rk4<Augmented> rk4;
    for (long k = 0;; ++k) {
      const double t = double(k) * Ts;
      plant.apply_events(t);
      const State x = y.template head<nx>();
      const bool stop = detail::envelope_stop(plant, o, x, t, res);
      if (k > 0) ref = detail::reference_at<Reference>(refs, t, x);
      Integrals z_dot;
      Input d;
      const auto cs = evaluate(y, t, z_dot, d);
      record(plant.row(t, x, ref, cs, d));
      res.t_end = t;
      ++res.samples;
      if (stop || k == n || detail::refs_finished(refs)) break;
      const Status st = rk4.integrate_n(sys, y, t, t + Ts, o.rk4_substeps);
      if (!st.ok()) {
        res.status = RunStatus::solver;
        std::snprintf(res.reason, sizeof res.reason, "solver: rk4: %s at t=%.6g s",
                      st.error().reason, t);
        break;
      }
    }
    return res;
  }
}

}  // namespace aug::sim
