// SPDX-License-Identifier: MIT
#pragma once
// A pitch structure that works on this glider (docs/cascade.md): the outer sliding loop on
//   s1 = c1 e1 + e1_dot
// commands the moving-mass POSITION r_c (pitch is governed by the gravity moment
// -m_p g r_p1 cos(theta)), a command filter makes it a smooth reference r_ref, and an inner
// sliding loop on
//   s_r = c_r (r_p1 - r_ref) + (r_p1_dot - r_ref_dot)
// commands the mass acceleration w1 (input gain exactly 1, where the matched delta1 enters).
// The moving mass is then a controlled state, not the unstable zero dynamics of the paper's law.
//
// Command-filter compensation (Farrell et al. 2009): r_c reaches the mass through the filter and
// the inner loop, so the model's s1_dot is v + D (r_p1 - r_c) - g1 w1, not v (relative degree 3
// from v to s1: a super-twisting loop on s1 has a limit cycle for every gain). The compensator
//   xi_dot = -k_xi xi + D (r_p1 - r_c) - g1 (r_ref_ddot - c_r e_r_dot)
// (the inner loop's nominal mass acceleration, so the matched delta1 is not re-injected) takes
// that lag out: the outer algorithm runs on s1_bar = s1 - xi, with
//   s1_bar_dot = v + k_xi xi + model error            (relative degree one in v).
// Buoyancy is the paper's loop (BuoyancyController). Same STW / VGSTW algorithms in every loop.
//
// Variable gains: with Algorithm::variable_gain in the inner (or buoyancy) loop and an active
// inner_bounds (buoyancy_bounds), the loop's bounds g1(x), g2(x) are evaluated at the measured
// state every sample (sampled and continuous forms), so its gains k1(t,x), k2(t,x) follow the
// state-dependent bound of delta1 (delta2) (disturbance_bound_model.hpp).
//
// Multi-rate (sampled form only; docs/cascade.md "Multi-rate"): with outer_decimation = N the
// outer pitch loop, the buoyancy loop and the compensator xi run at every N-th update (the
// autopilot, e.g. 4 Hz), with their step N dt; between those samples r_c, u_b and xi are held
// (zero-order hold). The command filter and the inner mass-position loop (the mass servo) run at
// every update with dt. xi decays over the outer step; its forcing D (r_p1 - r_c) - g1 w1_nominal
// is averaged over the outer interval's fast samples (D, g1 of the outer sample), so its
// integral over the interval is the fast-rate one. N = 1 is the single-rate controller, bit for
// bit. continuous() is the continuous-time law and knows no sample times.
//
// Outer laws for the autopilot's own cycle (docs/autopilot-rate.md): outer_law = lqi, sliding or
// pilot replaces the sliding outer loop (and xi) by a law designed for the outer sample time
// T = N dt: the discrete LQI, the discrete super-twisting law on the LQI's surface
// (discrete_sliding_pitch_controller.hpp; with k1 = k2 = 0 and C = 0 it is the LQI to the bit,
// so one law serves both) or the operators' tan-pitch nudge (pilot_pitch_controller.hpp). Either
// returns r_c at each outer sample; the command filter, the inner loop and the buoyancy loop are
// the same. They are sampled laws: continuous() holds.

#include <Eigen/Core>
#include <limits>

#include "aug/control/cascade_params.hpp"
#include "aug/control/control_sample.hpp"
#include "aug/control/discrete_sliding_pitch_controller.hpp"
#include "aug/control/disturbance_bound_model.hpp"
#include "aug/control/pilot_pitch_controller.hpp"
#include "aug/control/pitch_controller.hpp"
#include "aug/model/flow_anchor.hpp"
#include "aug/model/pitch_sensitivity.hpp"

namespace aug::control {

template <class Scalar>
class CascadeController {
 public:
  using Params = CascadeParams<Scalar>;
  using State = GliderState<Scalar>;
  /// [z1 (outer pitch), z2 (buoyancy), z_r (inner), r_ref, r_ref_dot, xi (compensator)]
  static constexpr int integral_count = 6;
  using Integrals = Eigen::Matrix<Scalar, integral_count, 1>;

  CascadeController() = default;

  static Result<CascadeController> create(const Params& p) noexcept {
    return aug::detail::create_by_init<CascadeController>(p);
  }

  /// In-place initialisation into existing storage (MCU start-up: no Result<CascadeController>
  /// and no second controller on the stack, docs/embedding.md): validates p, then rebuilds this
  /// controller from it, reset. On an error this controller is left unchanged.
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st;
    p_ = p;
    model_.set_parameters(p.nominal);
    inner_state_bounds_ = p.inner_bounds.active() && p.inner.kind == Algorithm::variable_gain;
    buoyancy_state_bounds_ =
        p.buoyancy_bounds.active() && p.buoyancy.algorithm.kind == Algorithm::variable_gain;
    // Each part built in place (validated with p: none can fail here).
    Status built = outer_.init(p.outer);
    if (built) built = inner_.init(p.inner);
    filter_ = CommandFilter<Scalar>(p.filter);
    if (built) built = buoyancy_.init(p.buoyancy);
    if (built) built = init_outer_law(p);
    reset();
    return built;
  }

  /// Sampled form. The filter starts at the measured mass position on the first update. With
  /// outer_decimation N > 1 the outer and buoyancy loops and xi run at every N-th accepted update
  /// (the first included) with step N dt and hold r_c, u_b and xi in between (see the header).
  [[nodiscard]] ControlSample<Scalar> update(const State& x, const GliderReference<Scalar>& ref,
                                             Scalar dt,
                                             const KnownDisturbance<Scalar>& d = {}) noexcept {
    ControlSample<Scalar> out;
    out.z1 = outer_.z();
    out.z2 = buoyancy_.z();
    if (!finite_inputs(x, ref) || !aug::detail::is_finite(dt) || !(dt > Scalar(0))) {
      fault_ = true;
      return hold(out);
    }
    if (!started_) {
      filter_state_ = {x[state::r_p1], Scalar(0)};
      started_ = true;
      // The LQI's integral set so that its first command is where the mass is (no jump).
      if ((p_.outer_law == OuterLaw::lqi || p_.outer_law == OuterLaw::sliding) &&
          !sliding_.bumpless_start(x, ref.pitch)) {
        fault_ = true;
        return hold(out);
      }
    }
    const int N = p_.outer_decimation;
    const bool outer_sample = phase_ == 0, last_of_interval = phase_ == N - 1;
    const Scalar dt_outer = N == 1 ? dt : Scalar(N) * dt;
    Scalar v_inner{}, u_b = last_u_[input::u_b];
    if (outer_sample && p_.outer_law != OuterLaw::super_twisting) {
      if (!sampled_outer_law(x, ref.pitch, dt_outer)) return hold(out);
    } else if (outer_sample) {
      Outer o;
      outer_equivalent(x, ref.pitch, o, anchor_.flow(x));
      Scalar v_outer{};
      if (!outer_.step(o.s1 - xi_, dt_outer, outer_limits(o), v_outer)) return hold(out);
      held_outer_ = o;
      r_c_ = o.r_command(v_outer);
      r_p1_sum_ = Scalar(0);
      u_eq_sum_ = Scalar(0);
    }
    const Scalar r_c = r_c_;
    const Inner in = inner_equivalent(x, filter_state_, r_c);
    PerturbationBounds<Scalar> inner_b{}, buoyancy_b{};
    if (!inner_.step(in.s_r, dt, inner_limits(in.u_eq), v_inner, inner_bounds_at(x, inner_b)))
      return hold(out);
    const Scalar w1 = in.u_eq + v_inner;
    const Scalar used = in.u_eq + inner_.z();
    const Scalar inner_margin = p_.w1_max < std::numeric_limits<Scalar>::infinity()
                                    ? (used < Scalar(0) ? -used : used) / p_.w1_max
                                    : Scalar(0);
    r_p1_sum_ += x[state::r_p1];
    u_eq_sum_ += in.u_eq;
    if (last_of_interval && p_.outer_law == OuterLaw::super_twisting) {
      // xi over the outer step (explicit Euler, like z1), its forcing averaged over the interval.
      Outer mean = held_outer_;
      mean.r_p1 = N == 1 ? x[state::r_p1] : r_p1_sum_ / Scalar(N);
      const Scalar u_eq_mean = N == 1 ? in.u_eq : u_eq_sum_ / Scalar(N);
      xi_ += dt_outer * xi_rate(mean, r_c, u_eq_mean, xi_);
    }
    out.r_p1_ref = drive_setpoint(r_c);
    filter_state_ = filter_.step(filter_state_, r_c, dt);
    if (outer_sample)
      u_b = buoyancy_.update(x[state::m_b], ref.buoyancy, dt_outer, d.delta2,
                             buoyancy_bounds_at(x, buoyancy_b));
    out.u[input::w1] = w1;
    out.u[input::u_b] = u_b;
    // The sliding variables now (the outer loops saw them at their last sample).
    out.s1 = outer_sample && p_.outer_law == OuterLaw::super_twisting
                 ? held_outer_.s1
                 : p_.c1 * (x[state::theta] - ref.pitch.theta_d) +
                       (x[state::omega2] - ref.pitch.theta_d_dot);
    out.s2 = outer_sample ? buoyancy_.last().s2 : x[state::m_b] - ref.buoyancy.m_b_d;
    out.s_m = in.s_r;
    out.saturated = track_saturation(dt);
    const Scalar buoyancy_margin = buoyancy_.last().margin;
    out.margin = inner_margin > buoyancy_margin ? inner_margin : buoyancy_margin;
    out.held = buoyancy_.held();  // the buoyancy loop may refuse on its own (non-finite result)
    out.fault = fault();
    last_u_ = out.u;
    last_r_c_ = r_c;
    phase_ = last_of_interval ? 0 : phase_ + 1;
    return out;
  }

  /// Whether the next update() is an outer sample (the outer and buoyancy loops run).
  bool next_is_outer_sample() const noexcept { return phase_ == 0; }

  /// Continuous form at integrals y = [z1, z2, z_r, r_ref, r_ref_dot, xi]; dy/dt into y_dot.
  [[nodiscard]] ControlSample<Scalar> continuous(
      const State& x, const GliderReference<Scalar>& ref, const Integrals& y, Integrals& y_dot,
      const KnownDisturbance<Scalar>& d = {}) const noexcept {
    ControlSample<Scalar> out;
    y_dot.setZero();
    out.z1 = y[0];
    out.z2 = y[1];
    out.fault = fault();
    if (!finite_inputs(x, ref) || !y.allFinite() || p_.outer_law != OuterLaw::super_twisting) {
      out.held = true;
      return out;
    }
    Outer o;
    outer_equivalent(x, ref.pitch, o, GliderModel<Scalar>::flow(x));
    const Derivative<Scalar> dv = outer_.evaluate(o.s1 - y[5], y[0], outer_limits(o));
    const Scalar r_c = o.r_command(dv.v);
    const FilterState<Scalar> fs{y[3], y[4]};
    const Inner in = inner_equivalent(x, fs, r_c);
    PerturbationBounds<Scalar> inner_b{}, buoyancy_b{};
    const Derivative<Scalar> di =
        inner_.evaluate(in.s_r, y[2], inner_limits(in.u_eq), inner_bounds_at(x, inner_b));
    const BuoyancyOutput<Scalar> b = buoyancy_.continuous(
        x[state::m_b], ref.buoyancy, y[1], d.delta2, buoyancy_bounds_at(x, buoyancy_b));
    out.u << in.u_eq + di.v, b.u_b;
    out.s1 = o.s1;
    out.s2 = b.s2;
    out.s_m = in.s_r;
    out.saturated = saturated_;
    out.held = !(dv.valid && di.valid && b.valid);
    y_dot << dv.z_dot, b.z_dot, di.z_dot, fs.r_dot, filter_.acceleration(fs, r_c),
        xi_rate(o, r_c, in.u_eq, y[5]);
    return out;
  }

  /// Integrals for the continuous form starting at x: the current z, and the filter at the
  /// measured mass position, at rest, unless the sampled form already started it; the current xi
  /// (zero after reset).
  Integrals initial_integrals(const State& x) const noexcept {
    Integrals y = integrals();
    if (!started_) y.template segment<2>(3) << x[state::r_p1], Scalar(0);
    return y;
  }
  Integrals integrals() const noexcept {
    Integrals y;
    y << outer_.z(), buoyancy_.z(), inner_.z(), filter_state_.r, filter_state_.r_dot, xi_;
    return y;
  }
  /// The command-filter compensation state xi [rad/s]: the outer loop slides on s1 - xi.
  Scalar compensation() const noexcept { return xi_; }
  /// The current filtered mass-position reference (sampled form) [m].
  FilterState<Scalar> mass_reference() const noexcept { return filter_state_; }
  Scalar mass_command() const noexcept { return last_r_c_; }
  /// The inner (mass) loop's algorithm, e.g. for its current variable gains.
  const SuperTwistingAlgorithm<Scalar>& inner_algorithm() const noexcept {
    return inner_.algorithm();
  }
  const BuoyancyController<Scalar>& buoyancy() const noexcept { return buoyancy_; }
  /// The perturbation bounds the inner / buoyancy loop uses at state x (its constant bounds when
  /// the loop's model is inactive; zero for an algorithm other than variable_gain).
  PerturbationBounds<Scalar> inner_bounds(const State& x) const noexcept {
    PerturbationBounds<Scalar> b{};
    const PerturbationBounds<Scalar>* pb = inner_bounds_at(x, b);
    return pb ? *pb : p_.inner.variable_gain.bounds;
  }
  PerturbationBounds<Scalar> buoyancy_bounds(const State& x) const noexcept {
    PerturbationBounds<Scalar> b{};
    const PerturbationBounds<Scalar>* pb = buoyancy_bounds_at(x, b);
    return pb ? *pb : p_.buoyancy.algorithm.variable_gain.bounds;
  }

  bool fault() const noexcept {
    return fault_ || outer_.fault() || inner_.fault() || buoyancy_.fault() || sliding_.fault() ||
           pilot_.fault();
  }
  /// Clears the fault flags; integrals and filter are kept.
  void clear_fault() noexcept {
    fault_ = false;
    outer_.clear_fault();
    inner_.clear_fault();
    buoyancy_.clear_fault();
    sliding_.clear_fault();
    pilot_.clear_fault();
  }
  void reset() noexcept {
    outer_.reset();
    inner_.reset();
    buoyancy_.reset();
    sliding_.reset();
    pilot_.reset();
    outer_at_limit_ = false;
    filter_state_ = {};
    anchor_.reset();
    xi_ = Scalar(0);
    started_ = false;
    fault_ = false;
    last_u_.setZero();
    last_r_c_ = Scalar(0);
    r_c_ = Scalar(0);
    held_outer_ = Outer{};
    r_p1_sum_ = u_eq_sum_ = Scalar(0);
    phase_ = 0;
    for (Scalar& t : at_limit_)
      t = Scalar(0);
    saturated_ = false;
  }

 private:
  // Out of line, like validate_outer_law().
  [[gnu::noinline]] Status init_outer_law(const Params& p) noexcept {
    if (p.outer_law == OuterLaw::lqi || p.outer_law == OuterLaw::sliding)
      return sliding_.init(p.sliding);
    if (p.outer_law == OuterLaw::pilot) return pilot_.init(p.pilot);
    return Ok{};
  }

  // The outer sample of an lqi, sliding or pilot outer law: r_c from the law, at the rail or not.
  // The LQI's gains hold for its design's T only: another outer step is refused (a fault).
  bool sampled_outer_law(const State& x, const PitchReference<Scalar>& ref,
                         Scalar dt_outer) noexcept {
    if (p_.outer_law != OuterLaw::pilot) {
      const Scalar T = p_.sliding.lqi.T, dT = dt_outer - T;
      if (!((dT < Scalar(0) ? -dT : dT) <= Scalar(1e-6) * T)) {
        fault_ = true;
        return false;
      }
      const auto o = sliding_.update(x, ref);
      if (o.held) return false;
      r_c_ = o.r_c;
      outer_at_limit_ = o.at_rail;
    } else {
      const auto o = pilot_.update(x, ref);
      if (o.held) return false;
      r_c_ = o.r_c;
      outer_at_limit_ = o.at_rail;
    }
    return true;
  }

  // Outer loop: s1_dot = c1 e1_dot + omega2_dot(r) - theta_d_ddot with omega2_dot(r) linearised
  // in the mass position, omega2_dot ~ f0 + D (r - r_p1), D = d omega2_dot / d r_p1 < 0.
  struct Outer {
    Scalar s1{}, q{}, D{}, g1{}, r_p1{};
    // r_c such that the model's s1_dot equals v.
    Scalar r_command(Scalar v) const noexcept { return r_p1 + (v - q) / D; }
  };
  struct Inner {
    Scalar s_r{}, u_eq{};
  };

  // fl: x's flow (GliderModel::flow; the sampled form's FlowAnchor, within 3 ulp of it).
  void outer_equivalent(const State& x, const PitchReference<Scalar>& ref, Outer& o,
                        const Flow<Scalar>& fl) const noexcept {
    const Scalar e1_dot = x[state::omega2] - ref.theta_d_dot;
    o.s1 = p_.c1 * (x[state::theta] - ref.theta_d) + e1_dot;
    o.r_p1 = x[state::r_p1];
    // omega2_dot, D = d omega2_dot / d r_p1 and g1 in closed form, one body_forces() evaluation.
    const PitchSensitivity<Scalar> ps = pitch_sensitivity(model_, x, fl);
    o.D = ps.D;
    o.q = ps.omega2_dot + p_.c1 * e1_dot - ref.theta_d_ddot;
    o.g1 = ps.g1;
  }

  // The part of the model's s1_dot that v does not set, minus the decay of xi:
  // s1_dot = v + D (r_p1 - r_c) - g1 w1, with the inner loop's nominal w1 (u_eq).
  Scalar xi_rate(const Outer& o, Scalar r_c, Scalar w1_nominal, Scalar xi) const noexcept {
    return -p_.k_xi * xi + o.D * (o.r_p1 - r_c) - o.g1 * w1_nominal;
  }

  // The rail |r_c| <= r_p1_max as limits on v = q + D (r_c - r_p1) (D < 0 flips the order).
  OutputLimits<Scalar> outer_limits(const Outer& o) const noexcept {
    OutputLimits<Scalar> l = outer_.limits();
    const Scalar a = o.q + o.D * (p_.r_p1_max - o.r_p1), b = o.q + o.D * (-p_.r_p1_max - o.r_p1);
    l.v_min = a < b ? a : b;
    l.v_max = a < b ? b : a;
    return l;
  }

  // Inner loop: s_r_dot = c_r e_r_dot + w1 - r_ref_ddot, so w1 = r_ref_ddot - c_r e_r_dot + v.
  Inner inner_equivalent(const State& x, const FilterState<Scalar>& fs, Scalar r_c) const noexcept {
    const Scalar e_r = x[state::r_p1] - fs.r, e_r_dot = x[state::r_p1_dot] - fs.r_dot;
    return {p_.c_r * e_r + e_r_dot, filter_.acceleration(fs, r_c) - p_.c_r * e_r_dot};
  }

  // The state-dependent bounds at x into `b` and a pointer to them, or nullptr (the loop keeps
  // its constant bounds: the path of an inactive model is the one without any model).
  const PerturbationBounds<Scalar>* inner_bounds_at(const State& x,
                                                    PerturbationBounds<Scalar>& b) const noexcept {
    if (!inner_state_bounds_) return nullptr;
    b = p_.inner_bounds.evaluate(p_.inner.variable_gain.bounds, x);
    return &b;
  }
  const PerturbationBounds<Scalar>* buoyancy_bounds_at(
      const State& x, PerturbationBounds<Scalar>& b) const noexcept {
    if (!buoyancy_state_bounds_) return nullptr;
    b = p_.buoyancy_bounds.evaluate(p_.buoyancy.algorithm.variable_gain.bounds, x);
    return &b;
  }

  OutputLimits<Scalar> inner_limits(Scalar u_eq) const noexcept {
    OutputLimits<Scalar> l = inner_.limits();
    l.v_min = -p_.w1_max - u_eq;
    l.v_max = p_.w1_max - u_eq;
    return l;
  }

  // What a servo drive is asked for: the reference the inner loop tracks at this sample (the
  // sliding outer loop's design includes the filter) or a sampled outer law's own command,
  // which its design takes the drive to reach (a Slocum's battery setpoint).
  Scalar drive_setpoint(Scalar r_c) const noexcept {
    return p_.outer_law == OuterLaw::super_twisting ? filter_state_.r : r_c;
  }

  // A refused sample: the last commands are held, nothing else changes (the fault is latched).
  ControlSample<Scalar> hold(ControlSample<Scalar>& out) const noexcept {
    out.u = last_u_;
    out.r_p1_ref = drive_setpoint(last_r_c_);
    out.held = true;
    out.fault = fault();
    return out;
  }

  static bool finite_inputs(const State& x, const GliderReference<Scalar>& r) noexcept {
    using aug::detail::is_finite;
    for (int i = 0; i < state::dynamic_size; ++i)
      if (!is_finite(x[i])) return false;
    return is_finite(r.pitch.theta_d) && is_finite(r.pitch.theta_d_dot) &&
           is_finite(r.pitch.theta_d_ddot) && is_finite(r.buoyancy.m_b_d) &&
           is_finite(r.buoyancy.m_b_d_dot);
  }

  // Time each actuator has spent at its limit (outer: the rail, inner: w1, buoyancy: pump or
  // tank), net of a quarter of the time off it; saturated_ once any exceeds saturation_time
  // (sticky until reset()).
  bool track_saturation(Scalar dt) noexcept {
    const bool outer_at = p_.outer_law == OuterLaw::super_twisting
                              ? outer_.algorithm().state().saturation() != Saturation::none
                              : outer_at_limit_;
    const bool at[3] = {outer_at, inner_.algorithm().state().saturation() != Saturation::none,
                        buoyancy_.algorithm().state().saturation() != Saturation::none};
    for (int i = 0; i < 3; ++i) {
      // Net time at the limit: a quarter of the time off it is forgiven, so an actuator that
      // keeps returning to its limit (e.g. against a periodic disturbance) is caught too.
      at_limit_[i] = at[i] ? at_limit_[i] + dt : at_limit_[i] - dt / Scalar(4);
      if (at_limit_[i] < Scalar(0)) at_limit_[i] = Scalar(0);
      if (at_limit_[i] > p_.saturation_time) saturated_ = true;
    }
    return saturated_;
  }

  Params p_{};
  GliderModel<Scalar> model_{};
  detail::SlidingChannel<Scalar> outer_{}, inner_{};
  CommandFilter<Scalar> filter_{};
  BuoyancyController<Scalar> buoyancy_{};
  DiscreteSlidingPitchController<Scalar> sliding_{};  // outer_law = lqi or sliding
  PilotPitchController<Scalar> pilot_{};              // outer_law = pilot
  bool outer_at_limit_ = false;                       // the lqi or pilot law's r_c at the rail
  FilterState<Scalar> filter_state_{};
  // The flow of the measured states, successive samples near one another: libm now and then.
  FlowAnchor<Scalar> anchor_{};
  Scalar xi_{};
  GliderInput<Scalar> last_u_ = GliderInput<Scalar>::Zero();
  Scalar last_r_c_{};
  // Multi-rate: the outer sample's model terms and command (held until the next outer sample),
  // the interval's sums of r_p1 and u_eq (xi's forcing), the update's place in the interval.
  Outer held_outer_{};
  Scalar r_c_{}, r_p1_sum_{}, u_eq_sum_{};
  int phase_ = 0;
  Scalar at_limit_[3] = {};
  bool saturated_ = false;
  // Whether the inner / buoyancy loop's bounds follow the state (set by init(), read per sample).
  bool inner_state_bounds_ = false, buoyancy_state_bounds_ = false;
  bool started_ = false;
  bool fault_ = false;
};

}  // namespace aug::control
