// SPDX-License-Identifier: MIT
#pragma once
// The simulated glider as a plant of the closed loop (aug/sim/closed_loop.hpp): the corrected
// model (aug/model/glider.hpp) in a world with the paper's matched disturbances, parameter events
// and the envelope of the model's valid region. One TraceRow per control sample.

#include <cstddef>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "aug/control/single_loop_controller.hpp"
#include "aug/model/flow_anchor.hpp"
#include "aug/model/glider.hpp"
#include "aug/record/trace.hpp"
#include "aug/sim/closed_loop.hpp"
#include "aug/world/actuators.hpp"
#include "aug/world/disturbance.hpp"
#include "aug/world/envelope.hpp"
#include "aug/world/ocean.hpp"
#include "aug/world/sensors.hpp"

namespace aug::sim {

/// The glider's world: what the plant meets besides its own dynamics.
struct GliderWorld {
  Disturbance disturbance{};
  std::vector<ParameterEvent> events{};
  EnvelopeLimits envelope{};
  /// Tell the controller the disturbance (the paper's "known disturbance" variant only).
  bool disturbance_known_to_controller = false;
  SensorSet sensors{};       ///< what the controller receives (default: the exact state)
  Ocean ocean{};             ///< density, hull volume and water velocity (default: still water)
  ActuatorSpec actuators{};  ///< ideal (the paper's: commands act as given) or servo drives

  [[nodiscard]] Status validate() const noexcept {
    double previous_t = 0;
    for (const auto& e : events) {
      if (!std::isfinite(e.t) || e.t < 0) return Error{"events.t", "must be >= 0", e.t};
      if (e.t < previous_t)  // applied in list order: an earlier time listed later would wait
        return Error{"events.t", "must not precede the previous event", e.t, true, previous_t};
      previous_t = e.t;
      if (e.parameter > kGliderParameterCount)
        return Error{"events.parameter", "is not an index of kGliderParameterFields",
                     double(e.parameter)};
      if (e.sets_parameter() && !std::isfinite(e.value))
        return Error{"events.value", "must be finite", e.value};
      if (!e.sets_parameter() && (!std::isfinite(e.hydro_factor) || !(e.hydro_factor > 0)))
        return Error{"events.hydro_factor", "must be > 0", e.hydro_factor};
    }
    if (const Status st = sensors.validate(); !st) return st;
    if (const Status st = ocean.validate(); !st) return st;
    if (const Status st = actuators.validate(); !st) return st;
    if (const Status st = disturbance.validate(); !st) return st;
    return envelope.validate();
  }

  /// validate(), and the plant's parameters after each event (from `plant` at t = 0) pass
  /// GliderParameters::validate(); the Error is that of the first event that breaks them, with
  /// the reason of the broken parameter.
  [[nodiscard]] Status validate(const GliderParameters<double>& plant) const noexcept {
    if (const Status st = validate(); !st) return st;
    GliderParameters<double> p = plant;
    for (const auto& e : events) {
      p = e.applied(p, plant);
      if (const Status st = p.validate(); !st) {
        if (e.sets_parameter()) return Error{"events.value", st.error().reason, e.value};
        return Error{"events.hydro_factor", st.error().reason, e.hydro_factor};
      }
    }
    return Ok{};
  }
};

/// Timing and world of one glider run.
struct ClosedLoopOptions : LoopOptions, GliderWorld {
  [[nodiscard]] Status validate() const noexcept {
    const Status st = LoopOptions::validate();
    return st ? GliderWorld::validate() : st;
  }
};

namespace detail {
template <class Sample, class = void>
struct has_x_used : std::false_type {};
template <class Sample>
struct has_x_used<Sample, std::void_t<decltype(std::declval<const Sample&>().x_used)>>
    : std::true_type {};
/// A guided controller's sample (aug/control/guided_controller.hpp): the references it flew.
template <class Sample, class = void>
struct has_guidance : std::false_type {};
template <class Sample>
struct has_guidance<Sample, std::void_t<decltype(std::declval<const Sample&>().z_dot_command)>>
    : std::true_type {};
}  // namespace detail

class GliderPlant {
 public:
  using State = GliderState<double>;
  using Input = GliderInput<double>;
  using Reference = control::GliderReference<double>;
  using Known = control::KnownDisturbance<double>;
  using Row = TraceRow;

  /// The world's events must pass world.validate(p) (the plant they make is not checked here).
  /// Whether the ocean is active or moving and whether a disturbance acts are read here, once
  /// (per-sample switches); change the world's ocean or disturbance before building a plant.
  GliderPlant(const GliderParameters<double>& p, const GliderWorld& world)
      : model_(p),
        initial_(p),
        world_(&world),
        sensors_(world.sensors),
        ocean_active_(world.ocean.active()),
        ocean_moving_(world.ocean.moving()),
        disturbed_(world.disturbance.a1 != 0.0 || world.disturbance.a2 != 0.0),
        moment_(world.disturbance.has_moment()) {}

  /// The sensors' reading of x at this sample (call once per sample, in time order).
  /// v1, v3 are read through the water (a glider's speed comes from its flight model or a
  /// speed log, never over ground).
  State measure(double t, const State& x) {
    seen_ = sensors_.measure(ocean_moving_ ? through_water(t, x) : x);
    seen_valid_ = true;
    return seen_;
  }

  const GliderModel<double>& model() const noexcept { return model_; }

  /// The input the actuators apply over the sample [t, t + dt] for the controller's sample cs
  /// (aug/world/actuators.hpp): ideal, cs.u; servo, the drives' motion toward the structure's
  /// setpoints (the filtered mass reference, the ballast reference). Once per sample, in order.
  template <class Sample>
  Input actuate(double /*t*/, double dt, const State& x, const Reference& ref, const Sample& cs) {
    if (!world_->actuators.servo()) return cs.u;
    double m_b_set = ref.buoyancy.m_b_d;
    if constexpr (detail::has_guidance<Sample>::value) m_b_set = cs.m_b_d_used;
    applied_ = servo_.apply(world_->actuators, x, double(cs.r_p1_ref), m_b_set, dt,
                            world_->ocean.rho_ref * 1e-6);
    return applied_;
  }
  const ServoActuators& servo() const noexcept { return servo_; }

  /// Events due at t change the plant's parameters (in list order; ParameterEvent::applied).
  void apply_events(double t) noexcept {
    t_ = t;  // the sample's time (check() sees the water at it)
    const auto& ev = world_->events;
    while (next_event_ < ev.size() && ev[next_event_].t <= t + 1e-12) {
      model_ = GliderModel<double>(ev[next_event_].applied(model_.parameters(), initial_));
      ++next_event_;
    }
  }

  State derivative(double t, const State& x, const Input& u) const noexcept {
    const Input ud = disturbed_ ? Input(u + world_->disturbance.input(t, x)) : u;
    const double M_d = moment_ ? world_->disturbance.moment(t) : 0.0;
    if (!ocean_active_) return model_.derivative(t, x, ud, flow(t, x), M_d);
    const WaterVelocity<double> w = water(t, x);
    return model_at(t, x).derivative(t, x, ud, w, flow(t, x, w), M_d);
  }

  /// GliderModel::flow of x in the water at (t, x). The trace row of each sample and the
  /// integrator's stages are near one another: in water that does not move (the flow then
  /// depends on theta, v1 and v3 only) they share a FlowAnchor (libm now and then, within 3 ulp).
  Flow<double> flow(double t, const State& x) const noexcept { return flow(t, x, water(t, x)); }
  Flow<double> flow(double /*t*/, const State& x, const WaterVelocity<double>& w) const noexcept {
    if (ocean_moving_) return GliderModel<double>::flow(x, w);
    return anchor_.flow(x);
  }

  /// The plant's model with the displaced-fluid mass of the ocean at (t, z) (Ocean::m_df).
  GliderModel<double> model_at(double t, const State& x) const noexcept {
    if (!ocean_active_) return model_;
    GliderParameters<double> p = model_.parameters();
    p.m_df = world_->ocean.m_df(p.m_df, t, x[state::z], p.g);
    return GliderModel<double>(p);
  }
  /// The water's velocity at (t, z) in the hull's body axes.
  WaterVelocity<double> water(double t, const State& x) const noexcept {
    const Ocean& o = world_->ocean;
    if (!ocean_moving_) return {};
    return Ocean::in_body(o.motion(t, x[state::x], x[state::z]), x[state::theta]);
  }
  /// x with (v1, v3) through the water: what the hydrodynamics and the envelope see.
  State through_water(double t, const State& x) const noexcept {
    const WaterVelocity<double> w = water(t, x);
    State xw = x;
    xw[state::v1] -= w.u1;
    xw[state::v3] -= w.u3;
    return xw;
  }
  Input disturbance(double t, const State& x) const noexcept {
    return world_->disturbance.input(t, x);  // no sin() per sample without a disturbance
  }
  Known known(const Input& d) const noexcept {
    if (!world_->disturbance_known_to_controller) return {};
    return {d[input::w1], d[input::u_b]};
  }
  /// Inside the envelope, with the velocity through the water (of the last apply_events time).
  EnvelopeCheck check(const State& x) const noexcept {
    return check_envelope(world_->envelope, ocean_moving_ ? through_water(t_, x) : x);
  }

  template <class Sample>
  TraceRow row(double t, const State& x, const Reference& ref, const Sample& cs,
               const Input& d) const noexcept {
    TraceRow r;
    r.t = t;
    r.x = x;
    if constexpr (detail::has_x_used<Sample>::value)
      r.x_seen = cs.x_used;  // an estimator's state: what the control law used
    else
      r.x_seen = seen_valid_ ? seen_ : x;
    // The plant at (t, z): a copy with the ocean's displaced-fluid mass only in an active ocean.
    std::optional<GliderModel<double>> at_depth;
    if (ocean_active_) at_depth.emplace(model_at(t, x));
    const GliderModel<double>& model = at_depth ? *at_depth : model_;
    // alpha, xi, V through the water, and sin/cos(theta) for z_dot: one flow() evaluation.
    const Flow<double> fl = flow(t, x);
    r.m_em = model.m_em(x);
    r.alpha = fl.alpha;
    r.xi = x[state::theta] - fl.alpha;  // GliderModel::xi without a second atan2
    r.V = fl.V;
    r.theta_ref = ref.pitch.theta_d;
    r.theta_target = ref.pitch.theta_d;  // a shaped run's recorder sets the trim's pitch
    State xr = x;
    xr[state::m_b] = ref.buoyancy.m_b_d;
    if constexpr (detail::has_guidance<Sample>::value) {
      xr[state::m_b] = cs.m_b_d_used;  // the guidance's ballast reference
      r.z_dot_ref = cs.z_dot_command;
    }
    r.m_em_ref = model.m_em(xr);
    r.rho = ocean_active_ ? world_->ocean.rho(t, x[state::z]) : world_->ocean.rho_ref;
    r.m_df = model.parameters().m_df;
    if (ocean_moving_) {
      const WaterMotion wm = world_->ocean.motion(t, x[state::x], x[state::z]);
      r.w_water = wm.w;
      r.u_water = wm.u;
    }
    r.z_dot = -x[state::v1] * fl.st + x[state::v3] * fl.ct;
    // Servo actuators: what the drives applied (the controller's w1 is not flown).
    r.w1 = world_->actuators.servo() ? applied_[input::w1] : cs.u[input::w1];
    r.u_b = world_->actuators.servo() ? applied_[input::u_b] : cs.u[input::u_b];
    r.delta1 = d[input::w1];
    r.delta2 = d[input::u_b];
    r.M_d = moment_ ? world_->disturbance.moment(t) : 0.0;
    r.s1 = cs.s1;
    r.s2 = cs.s2;
    r.z1 = cs.z1;
    r.z2 = cs.z2;
    r.s_m = cs.s_m;
    r.saturated = cs.saturated ? 1.0 : 0.0;
    r.margin = double(cs.margin);
    return r;
  }

 private:
  GliderModel<double> model_;
  GliderParameters<double> initial_;  ///< the plant at t = 0 (what hydro_factor scales)
  const GliderWorld* world_;
  Sensors sensors_;
  State seen_ = State::Zero();
  bool seen_valid_ = false;
  ServoActuators servo_{};
  Input applied_ = Input::Zero();
  std::size_t next_event_ = 0;
  mutable FlowAnchor<double> anchor_{};  ///< flow() in still or density-only water
  double t_ = 0;
  // The world's per-sample switches, read once (the world is fixed for the plant's life).
  bool ocean_active_ = false;
  bool ocean_moving_ = false;
  bool disturbed_ = false;
  bool moment_ = false;
};
static_assert(is_plant_v<GliderPlant>, "GliderPlant models the Plant concept");

/// The glider closed loop from plant parameters and options (builds the GliderPlant).
template <class Loop, class Refs, class Advance, class Record>
RunResult simulate(const GliderParameters<double>& plant_params, Loop& loop,
                   const GliderState<double>& x0, Refs&& refs, const ClosedLoopOptions& o,
                   Advance&& advance, Record&& record) {
  GliderPlant plant(plant_params, o);
  return simulate(plant, loop, x0, std::forward<Refs>(refs), static_cast<const LoopOptions&>(o),
                  std::forward<Advance>(advance), std::forward<Record>(record));
}

}  // namespace aug::sim
