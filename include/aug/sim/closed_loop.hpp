#pragma once
// The closed loop: a two-channel control structure (e.g. control::SingleLoopController) flying
// the glider plant, with the world's disturbances and parameter events.
//  - sampled:    the controller runs every Ts with zero-order hold; the plant is advanced between
//                samples by a plant integrator (RK4 substeps or CVODE), which never sees sign().
//  - continuous: the super-twisting integrals are states of the closed-loop ODE next to the
//                plant, integrated by fixed-step RK4 (the Simulink-style reproduction).
// A recorder receives one TraceRow per control sample; the run stops when the state leaves the
// envelope (unless told to go on until the state is no longer finite).

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "aug/control/single_loop_controller.hpp"
#include "aug/model/glider.hpp"
#include "aug/sim/disturbance.hpp"
#include "aug/sim/envelope.hpp"
#include "aug/sim/rk4.hpp"
#include "aug/sim/trace.hpp"

namespace aug::sim {

enum class Mode { sampled, continuous };

struct ClosedLoopOptions {
  double duration = 60.0;     ///< [s]
  double sample_time = 1e-3;  ///< control sample time Ts [s]
  Mode mode = Mode::sampled;
  int rk4_substeps = 1;  ///< RK4 steps per sample (plant in sampled mode, ODE in continuous)
  Disturbance disturbance{};
  std::vector<ParameterEvent> events{};
  EnvelopeLimits envelope{};
  /// Keep integrating after the first envelope exit, until the state stops being finite.
  bool continue_past_envelope = false;
  /// Tell the controller the disturbance (the paper's "known disturbance" variant only).
  bool disturbance_known_to_controller = false;

  Status validate() const noexcept {
    if (!std::isfinite(duration) || !(duration > 0))
      return Error{"duration", "must be > 0", duration};
    if (!std::isfinite(sample_time) || !(sample_time > 0))
      return Error{"sample_time", "must be > 0", sample_time};
    if (sample_time > duration)
      return Error{"sample_time", "must not exceed the duration", sample_time, true, duration};
    if (duration / sample_time > 1e9)
      return Error{"sample_time", "too many samples for the duration", sample_time};
    if (rk4_substeps < 1) return Error{"rk4_substeps", "must be >= 1", double(rk4_substeps)};
    double previous_t = 0;
    for (const auto& e : events) {
      if (!std::isfinite(e.t) || e.t < 0) return Error{"events.t", "must be >= 0", e.t};
      if (e.t < previous_t)  // applied in list order: an earlier time listed later would wait
        return Error{"events.t", "must not precede the previous event", e.t, true, previous_t};
      previous_t = e.t;
      if (!std::isfinite(e.hydro_factor) || !(e.hydro_factor > 0))
        return Error{"events.hydro_factor", "must be > 0", e.hydro_factor};
    }
    if (!std::isfinite(disturbance.a1))
      return Error{"disturbance.a1", "must be finite", disturbance.a1};
    if (!std::isfinite(disturbance.a2))
      return Error{"disturbance.a2", "must be finite", disturbance.a2};
    if (!std::isfinite(disturbance.omega))
      return Error{"disturbance.omega", "must be finite", disturbance.omega};
    return envelope.validate();
  }
};

enum class RunStatus { ok, envelope, solver };

struct RunResult {
  RunStatus status = RunStatus::ok;
  char reason[384] = {};  ///< empty when ok
  double t_end = 0;       ///< time of the last recorded row [s]
  double first_exit_time = std::numeric_limits<double>::quiet_NaN();  ///< first envelope exit [s]
  long samples = 0;                                                   ///< rows recorded
};

/// What a plant integrator reports for one sample interval.
struct AdvanceResult {
  bool ok = true;
  char reason[320] = {};
};

/// The plant integrator of the sampled mode: fixed-step RK4 with n substeps per sample.
struct Rk4PlantIntegrator {
  int substeps = 1;
  template <class System>
  AdvanceResult operator()(System& sys, GliderState<double>& x, double t0,
                           double t1) const noexcept {
    AdvanceResult r;
    const Status s = Rk4<GliderState<double>>{}.integrate_n(sys, x, t0, t1, substeps);
    if (!s.ok()) {
      r.ok = false;
      std::snprintf(r.reason, sizeof r.reason, "rk4: %s", s.error().reason);
    }
    return r;
  }
};

namespace detail {
inline void apply_events(const ClosedLoopOptions& o, const Hydrodynamics<double>& nominal,
                         GliderModel<double>& plant, double t, std::size_t& next) {
  while (next < o.events.size() && o.events[next].t <= t + 1e-12) {
    plant.set_hydrodynamics(nominal.scaled(o.events[next].hydro_factor));
    ++next;
  }
}

template <class Sample>
TraceRow make_row(double t, const GliderModel<double>& plant, const GliderState<double>& x,
                  const control::GliderReference<double>& ref, const Sample& cs, double d1,
                  double d2) {
  TraceRow r;
  r.t = t;
  r.x = x;
  r.m_em = plant.m_em(x);
  r.alpha = GliderModel<double>::alpha(x);
  r.xi = GliderModel<double>::xi(x);
  r.V = GliderModel<double>::speed(x);
  r.theta_ref = ref.pitch.theta_d;
  GliderState<double> xr = x;
  xr[state::m_b] = ref.buoyancy.m_b_d;
  r.m_em_ref = plant.m_em(xr);
  r.w1 = cs.u[input::w1];
  r.u_b = cs.u[input::u_b];
  r.delta1 = d1;
  r.delta2 = d2;
  r.s1 = cs.s1;
  r.s2 = cs.s2;
  r.z1 = cs.z1;
  r.z2 = cs.z2;
  return r;
}

/// Bookkeeping of envelope exits; returns true when the run must stop.
inline bool envelope_stop(const ClosedLoopOptions& o, const GliderState<double>& x, double t,
                          RunResult& res) {
  const EnvelopeCheck c = check_envelope(o.envelope, x);
  if (c.inside) return false;
  if (res.status == RunStatus::ok) {
    res.status = RunStatus::envelope;
    res.first_exit_time = t;
    std::snprintf(res.reason, sizeof res.reason, "envelope: %s at t=%.6g s", c.reason, t);
  }
  bool finite = true;
  for (int i = 0; i < state::size; ++i)
    finite = finite && std::isfinite(x[i]);
  return !o.continue_past_envelope || !finite;
}
}  // namespace detail

/// Runs the closed loop from x0. `loop` is a two-channel structure with update()/continuous()
/// (control::SingleLoopController or the cascade), already created and reset. `advance` is the
/// sampled-mode plant integrator; `record(const TraceRow&)` receives each sample.
template <class Loop, class Advance, class Record>
RunResult simulate(const GliderParameters<double>& plant_params, Loop& loop,
                   const GliderState<double>& x0, const control::GliderReference<double>& ref,
                   const ClosedLoopOptions& o, Advance&& advance, Record&& record) {
  RunResult res;
  GliderModel<double> plant(plant_params);
  const Hydrodynamics<double> nominal = plant_params.hydro;
  std::size_t next_event = 0;
  const double Ts = o.sample_time;
  // Samples 0..n with n Ts <= duration (never past it; 1e-9 absorbs the rounding of 60 / 0.001).
  const long n = static_cast<long>(std::floor(o.duration / Ts + 1e-9));
  const bool known = o.disturbance_known_to_controller;

  if (o.mode == Mode::sampled) {
    GliderState<double> x = x0;
    for (long k = 0;; ++k) {
      const double t = double(k) * Ts;
      detail::apply_events(o, nominal, plant, t, next_event);
      const bool stop = detail::envelope_stop(o, x, t, res);
      const double d1 = o.disturbance.delta1(t, x), d2 = o.disturbance.delta2(t, x);
      const control::KnownDisturbance<double> kd{known ? d1 : 0.0, known ? d2 : 0.0};
      const auto cs = loop.update(x, ref, Ts, kd);
      record(detail::make_row(t, plant, x, ref, cs, d1, d2));
      res.t_end = t;
      ++res.samples;
      if (stop || k == n) break;
      const GliderInput<double> u_held = cs.u;
      auto sys = [&](const GliderState<double>& xs, GliderState<double>& dx, double ts) {
        dx = plant.derivative(ts, xs, u_held + o.disturbance.input(ts, xs));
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

  // Continuous mode: [plant state; integrals] integrated together by RK4.
  constexpr int nz = Loop::integral_count;
  using Augmented = Eigen::Matrix<double, state::size + nz, 1>;
  using Integrals = typename Loop::Integrals;
  Augmented y;
  y << x0, loop.initial_integrals(x0);
  auto evaluate = [&](const Augmented& ya, double ts, Integrals& z_dot, double& d1, double& d2) {
    const GliderState<double> xs = ya.template head<state::size>();
    const Integrals z = ya.template tail<nz>();
    d1 = o.disturbance.delta1(ts, xs);
    d2 = o.disturbance.delta2(ts, xs);
    const control::KnownDisturbance<double> kd{known ? d1 : 0.0, known ? d2 : 0.0};
    return loop.continuous(xs, ref, z, z_dot, kd);
  };
  auto sys = [&](const Augmented& ya, Augmented& dy, double ts) {
    Integrals z_dot;
    double d1, d2;
    const auto cs = evaluate(ya, ts, z_dot, d1, d2);
    const GliderState<double> xs = ya.template head<state::size>();
    dy << plant.derivative(ts, xs, cs.u + GliderInput<double>(d1, d2)), z_dot;
  };
  const Rk4<Augmented> rk4;
  for (long k = 0;; ++k) {
    const double t = double(k) * Ts;
    detail::apply_events(o, nominal, plant, t, next_event);
    const GliderState<double> x = y.template head<state::size>();
    const bool stop = detail::envelope_stop(o, x, t, res);
    Integrals z_dot;
    double d1, d2;
    const auto cs = evaluate(y, t, z_dot, d1, d2);
    record(detail::make_row(t, plant, x, ref, cs, d1, d2));
    res.t_end = t;
    ++res.samples;
    if (stop || k == n) break;
    // Only refuses invalid arguments (checked by validate()); a non-finite state is caught by
    // the next envelope check. (Minimal fix for [[nodiscard]]: this file is being refactored.)
    static_cast<void>(rk4.integrate_n(sys, y, t, t + Ts, o.rk4_substeps));
  }
  return res;
}

}  // namespace aug::sim
