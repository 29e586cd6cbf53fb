// SPDX-License-Identifier: MIT
#pragma once
// The one scenario runner: trim -> reference -> controller -> closed loop -> metrics, for one
// named controller of a scenario. aug_sim, the tests, the benchmarks and the no-allocation test
// all fly scenarios through run(). Needs SUNDIALS (target aug::cvode) for the CVODE integrator.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "aug/control/cascade_zeros.hpp"
#include "aug/control/pitch_reference_shaper.hpp"
#include "aug/core/error_message.hpp"
#include "aug/estimation/estimated_controller.hpp"
#include "aug/mission/energy.hpp"
#include "aug/mission/mission.hpp"
#include "aug/mission/yo_log.hpp"
#include "aug/model/trim.hpp"
#include "aug/record/metrics.hpp"
#include "aug/scenario/names.hpp"
#include "aug/scenario/scenario.hpp"
#include "aug/sim/cvode_plant_integrator.hpp"
#include "aug/world/glider_plant.hpp"

namespace aug::sim {

/// A completed run in spec whose sliding loops use more than this share of an actuator's limit
/// in the steady window (Metrics::margin_peak) ends `low_margin`: z converges to minus the
/// disturbance, so the loop has less than a fifth of its authority left for a larger one
/// (docs/autopilot-rate.md "Margin warning").
constexpr double kMarginWarning = 0.8;

struct RunOutcome {
  RunResult result{};
  Metrics metrics{};
  EnergyUse energy{};             ///< the run's energy by consumer [J]
  std::vector<YoStats> yos{};     ///< a mission's yos (empty without a mission)
  bool mission_complete = false;  ///< every yo (and the surfacing) flown
};

/// The trims a run flies by, each computed once per run. The start is the plant's trim (the
/// vehicle starts in steady flight through the water); everything the autopilot computes (its
/// references, the outer law's design, the EKF) uses the model's, the model it knows. The
/// cascades' `nominal` is this model (the reader and aug_mc set it so).
struct RunTrims {
  Trim<double> start{};      ///< the plant's trim of [initial]
  Trim<double> reference{};  ///< the model's trim of [reference]
  /// The model's trim of [initial] (what an EKF starts from), or why only the plant has one.
  Result<Trim<double>> believed = Error{"initial", "not computed", 0.0};
  Trim<double> dive{}, climb{};  ///< a mission's legs, the model's (else the reference's)

  /// Throws std::invalid_argument naming the glide ([initial], [reference], the mission's legs)
  /// that has no trim (the reader has checked the shipped and read files).
  static RunTrims of(const Scenario& sc) {
    const auto get = [](const GliderParameters<double>& p, double xi, double V, const char* what) {
      const auto t = compute_trim(p, xi, V);
      if (!t) throw std::invalid_argument(what + to_message(t.error()));
      return t.value();
    };
    RunTrims t;
    t.start = get(sc.plant, sc.initial.glide_angle, sc.initial.speed, "initial: ");
    t.reference = get(sc.model, sc.reference.glide_angle, sc.reference.speed, "reference: ");
    t.believed = compute_trim(sc.model, sc.initial.glide_angle, sc.initial.speed);
    t.dive = t.climb = t.reference;
    if (sc.mission.active) {
      const MissionSpec& ms = sc.mission;
      t.dive = get(sc.model, ms.dive_glide_angle, ms.dive_speed, "mission: dive: ");
      t.climb = get(sc.model, ms.climb_glide_angle, ms.climb_speed, "mission: climb: ");
    }
    return t;
  }
};

/// The start state and references of a scenario, and the trims they come from.
struct Manoeuvre {
  GliderState<double> x0 = GliderState<double>::Zero();
  control::GliderReference<double> ref{};
  RunTrims trims{};
};

/// The start state is the plant's trim at the initial depth, the references the model's trim.
inline Manoeuvre manoeuvre(const Scenario& sc, const RunTrims& trims) {
  Manoeuvre m;
  m.trims = trims;
  m.x0 = trims.start.state();
  m.x0[state::z] = sc.initial_depth;
  // In moving water the trim is flown through the water: over ground the water's velocity adds.
  const WaterVelocity<double> w =
      sc.loop.ocean.moving()
          ? Ocean::in_body(sc.loop.ocean.motion(0.0, m.x0[state::x], m.x0[state::z]),
                           m.x0[state::theta])
          : WaterVelocity<double>{};
  m.x0[state::v1] += w.u1;
  m.x0[state::v3] += w.u3;
  m.ref.pitch.theta_d = trims.reference.theta;
  m.ref.buoyancy.m_b_d = trims.reference.m_b;
  return m;
}

namespace detail {
template <class Spec>
const Spec& find_spec(const std::vector<Spec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return s;
  throw std::invalid_argument("no controller '" + name + "'");
}

/// A guided controller on a mission: each leg's depth-rate command is its trim's (the model's),
/// and the guidance holds its correction through each inflection (docs/cascade.md "Guidance").
template <class Guided>
class LegGuided {
 public:
  using Sample = typename Guided::Sample;
  LegGuided(const Guided& guided, const MissionReferences& legs, double z_dot_dive,
            double z_dot_climb) noexcept
      : guided_(guided), legs_(legs), z_dot_dive_(z_dot_dive), z_dot_climb_(z_dot_climb) {}
  Sample update(const GliderState<double>& y, const control::GliderReference<double>& ref,
                double dt, const control::KnownDisturbance<double>& d) noexcept {
    guided_.set_leg(legs_.leg() == Leg::dive ? z_dot_dive_ : z_dot_climb_, legs_.in_inflection());
    return guided_.update(y, ref, dt, d);
  }

 private:
  Guided guided_;
  const MissionReferences& legs_;
  double z_dot_dive_, z_dot_climb_;
};
template <class T>
struct is_leg_guided : std::false_type {};
template <class G>
struct is_leg_guided<LegGuided<G>> : std::true_type {};

template <class Loop, class Refs, class Record>
RunOutcome fly(const Scenario& sc, Loop& loop, const ClosedLoopOptions& o, const Manoeuvre& m,
               Refs& refs, Record& record) {
  constexpr bool mission = std::is_same_v<std::decay_t<Refs>, MissionReferences>;
  // Without guidance the depth-rate reference is the reference trim's steady depth rate.
  const auto trim_z_dot = [&](const Trim<double>& trim) {
    return GliderModel<double>(sc.model).derivative(0.0, trim.state(),
                                                    GliderInput<double>::Zero())[state::z];
  };
  const double z_dot_trim = trim_z_dot(m.trims.reference);
  double z_dot_leg[2] = {z_dot_trim, z_dot_trim};
  if constexpr (mission) {
    z_dot_leg[0] = trim_z_dot(m.trims.dive);
    z_dot_leg[1] = trim_z_dot(m.trims.climb);
  }
  if constexpr (!control::is_guided<Loop>::value && !is_leg_guided<Loop>::value) {
    if (sc.guided) {  // [guidance]: the outermost loop, on what the sensors give
      control::GuidedController<Loop> guided(loop, sc.guidance);
      if constexpr (mission) {
        LegGuided<control::GuidedController<Loop>> legs(guided, refs, z_dot_leg[0], z_dot_leg[1]);
        return fly(sc, legs, o, m, refs, record);
      } else {
        return fly(sc, guided, o, m, refs, record);
      }
    }
  }
  const double t_end = std::floor(o.duration / o.sample_time + 1e-9) * o.sample_time;
  MetricsAccumulator metrics = MetricsAccumulator::for_run(o.sample_time, t_end);
  metrics.set_stall({sc.reference.speed, sc.stall_speed_fraction, sc.stall_time});
  metrics.set_glide({sc.reference.glide_angle, sc.reference.speed});
  if constexpr (mission) metrics.set_mission();  // YoLog::apply_to: the whole mission's instead
  const double theta_target = m.ref.pitch.theta_d;
  EnergyAccumulator energy(sc.energy, sc.plant.m_p, sc.plant.g, sc.loop.ocean.rho_ref * 1e-6);
  std::optional<YoLog> yos;
  if constexpr (mission) yos.emplace(sc.mission);
  auto rec = [&](TraceRow r) {
    if constexpr (mission) {  // this sample's leg (the generator ran before the controller)
      r.theta_target = refs.theta_target();
      r.leg = double(int(refs.leg()));
      r.yo = double(refs.yo());
      r.xi_target = refs.xi_target();
      r.z_target = refs.z_target();
      if (!std::isfinite(r.z_dot_ref)) r.z_dot_ref = z_dot_leg[refs.leg() == Leg::dive ? 0 : 1];
    } else {
      r.theta_target = theta_target;
      r.leg = sc.reference.glide_angle < 0 ? 0 : 1;
      r.xi_target = sc.reference.glide_angle;
      if (!std::isfinite(r.z_dot_ref)) r.z_dot_ref = z_dot_trim;
    }
    energy.add(r);
    r.E_pump = energy.use().pump;
    r.E_drive = energy.use().drive;
    r.E_hotel = energy.use().hotel;
    metrics.add(r);
    if constexpr (mission) yos->add(r);
    record(static_cast<const TraceRow&>(r));
  };
  RunOutcome out;
  if (sc.integrator == Integrator::cvode) {
    CvodePlantIntegrator<> cvode(sc.cvode);
    if (const Status st = cvode.status(); !st) throw std::runtime_error(to_message(st.error()));
    out.result = simulate(sc.plant, loop, m.x0, refs, o, cvode, rec);
  } else {
    out.result = simulate(sc.plant, loop, m.x0, refs, o, Rk4PlantIntegrator{o.rk4_substeps}, rec);
  }
  out.metrics = metrics.result(out.result.status == RunStatus::ok);
  out.energy = energy.use();
  if constexpr (mission) {
    out.mission_complete = out.result.status == RunStatus::ok && refs.complete();
    yos->finish(out.mission_complete);
    out.yos = yos->yos();
    yos->apply_to(out.metrics);  // the whole mission's, not the last leg's
  }
  // The verdict of a completed run. A single manoeuvre is judged on its tracking: off its target
  // pitch (never settled within 2 %, or beyond pitch_tolerance over the last 10 s) it is
  // `saturated` when an actuator also sat at its limit too long (out of authority), else
  // `off_target`; at a limit while the pitch still arrives is no fault (saturated_time keeps it).
  // A mission, whose legs have their own metrics, keeps the time-at-limit rule.
  const bool completed = out.result.status == RunStatus::ok;
  char off[160] = {};
  if constexpr (!mission) {
    const double e = out.metrics.theta_sse, deg = 180 / 3.14159265358979323846;
    if (!std::isfinite(out.metrics.theta_settling_time))
      std::snprintf(off, sizeof off,
                    "the pitch never settled within 2 %% of its step (mean error over the last "
                    "10 s %.3g deg)",
                    e * deg);
    else if (!(e <= sc.pitch_tolerance))
      std::snprintf(off, sizeof off,
                    "mean |theta - theta_target| over the last 10 s is %.3g deg, beyond "
                    "pitch_tolerance_deg = %.3g",
                    e * deg, sc.pitch_tolerance * deg);
  }
  const bool missed = off[0] != '\0';
  if (completed && std::isfinite(out.metrics.saturated_time) && (mission || missed)) {
    out.result.status = RunStatus::saturated;
    std::snprintf(out.result.reason, sizeof out.result.reason,
                  "saturated: an actuator at its limit for longer than the allowed time, flagged "
                  "at t=%.6g s%s%s",
                  out.metrics.saturated_time, missed ? "; off target: " : "", off);
  } else if (completed && std::isfinite(out.metrics.stalled_time)) {
    out.result.status = RunStatus::stalled;
    std::snprintf(out.result.reason, sizeof out.result.reason,
                  "stalled: the speed through the water below %.3g m/s (%.0f %% of the reference "
                  "trim's) for longer than %.3g s, flagged at t=%.6g s (minimum %.3g m/s)",
                  sc.stall_speed_fraction * sc.reference.speed, 100 * sc.stall_speed_fraction,
                  sc.stall_time, out.metrics.stalled_time, out.metrics.speed_min);
  } else if (completed && missed) {
    out.result.status = RunStatus::off_target;
    std::snprintf(out.result.reason, sizeof out.result.reason, "off target: %s", off);
  } else if (completed && out.metrics.margin_peak > kMarginWarning) {
    out.result.status = RunStatus::low_margin;
    std::snprintf(out.result.reason, sizeof out.result.reason,
                  "low margin: a sliding loop uses %.0f %% of its actuator's limit in the steady "
                  "window (|u_eq + z| / limit, warning above %.0f %%)",
                  100 * out.metrics.margin_peak, 100 * kMarginWarning);
  }
  return out;
}

/// The references of a run: the reference trim from t = 0, its pitch shaped from the initial
/// trim's (aug/control/pitch_reference_shaper.hpp) unless the scenario asks for the step.
/// A mission's references: the legs' trims of the model, the pitch shaped at each switch unless
/// the scenario asks for steps (aug/mission/mission.hpp).
template <class Loop, class Record>
RunOutcome fly_mission(const Scenario& sc, const Manoeuvre& m, Loop& loop,
                       const ClosedLoopOptions& o, Record& record) {
  const MissionSpec& ms = sc.mission;
  const LegTrims trims{m.trims.dive.theta, m.trims.dive.m_b, m.trims.climb.theta,
                       m.trims.climb.m_b};
  const auto created = control::PitchReferenceShaper<double>::create(sc.shaping);
  if (!created) throw std::invalid_argument("reference: " + to_message(created.error()));
  MissionReferences refs(ms, trims, sc.shape_pitch ? &created.value() : nullptr, m.x0[state::theta],
                         o.sample_time);
  return fly(sc, loop, o, m, refs, record);
}

template <class Loop, class Record>
RunOutcome fly_shaped(const Scenario& sc, const RunTrims& trims, Loop& loop,
                      const ClosedLoopOptions& o, Record& record) {
  const Manoeuvre m = manoeuvre(sc, trims);
  if (sc.mission.active) return fly_mission(sc, m, loop, o, record);
  if (!sc.shape_pitch) {
    const control::GliderReference<double> step = m.ref;
    return fly(sc, loop, o, m, step, record);
  }
  const auto created = control::PitchReferenceShaper<double>::create(sc.shaping);
  if (!created) throw std::invalid_argument("reference: " + to_message(created.error()));
  control::PitchReferenceShaper<double> shaper = created.value();
  shaper.reset(m.x0[state::theta]);
  const double Ts = o.sample_time;
  auto refs = [&](double) {
    control::GliderReference<double> r = m.ref;
    r.pitch = shaper.reference();  // this sample's; then advance to the next sample
    (void)shaper.step(m.ref.pitch.theta_d, Ts);
    return r;
  };
  return fly(sc, loop, o, m, refs, record);
}
}  // namespace detail

/// Flies controller `name` of the scenario's structure; `record(const TraceRow&)` sees each row.
/// Throws std::invalid_argument for a name the scenario does not define, or for events that would
/// leave the plant invalid (GliderWorld::validate(plant)).
namespace detail {
/// The EKF an estimating autopilot starts with: its model, started in the model's trim of the
/// initial glide (what it believes), measurement noise from the scenario's sensors.
inline estimation::GliderEkf<double> make_ekf(const Scenario& sc, const RunTrims& trims,
                                              bool (&measured)[8]) {
  estimation::GliderEkfParams<double> p;
  p.nominal = sc.model;
  if (!trims.believed)
    throw std::invalid_argument("initial: " + to_message(trims.believed.error()));
  p.initial_state = trims.believed.value().state();
  static constexpr int glider_index[8] = {state::theta,    state::omega2, state::z,  state::r_p1,
                                          state::r_p1_dot, state::m_b,    state::v1, state::v3};
  for (int i = 0; i < 8; ++i) {
    const SensorModel& s = sc.loop.sensors.by_state[std::size_t(glider_index[i])];
    // v1, v3 only from a velocity log (a [sensors.v1] / [sensors.v3] table); the rest always.
    measured[i] = i < estimation::measurement::v1 || s.present;
    if (s.present && s.sigma > 0) p.measurement_noise[i] = s.sigma;
  }
  const auto ekf = estimation::GliderEkf<double>::create(p);
  if (!ekf) throw std::invalid_argument("sensors: " + to_message(ekf.error()));
  return ekf.value();
}

/// Flies `loop` on the sensors as they are, or on the EKF's estimate.
template <class Loop, class Record>
RunOutcome fly_estimated(const Scenario& sc, const RunTrims& trims, Loop& loop,
                         const ClosedLoopOptions& o, Record& record) {
  if (sc.estimator == Estimator::none) return fly_shaped(sc, trims, loop, o, record);
  bool measured[8];
  const estimation::GliderEkf<double> ekf = make_ekf(sc, trims, measured);
  estimation::EstimatedController<Loop> estimated(ekf, loop, measured);
  return fly_shaped(sc, trims, estimated, o, record);
}
}  // namespace detail

/// The outer law of cascade `spec` (lqi or sliding) designed for this run: its sample time T =
/// the outer sample time (after any command-line change), the model's trim of the reference, the
/// cascade's command filter and rail. One design function, so the gains always fit the rate
/// flown. The LQI is the sliding law with k1 = k2 = 0 and no surface (the same commands).
inline control::DiscreteSlidingParams<double> design_outer_law(
    const Scenario& sc, const RunTrims& trims, const CascadeSpec& spec,
    const control::CascadeParams<double>& p) {
  control::DiscreteSlidingDesign d = spec.outer_design;
  d.lqi.T = p.outer_decimation * sc.loop.sample_time;
  d.lqi.nominal = p.nominal;
  d.lqi.trim = trims.reference;
  // A servo drive takes the mass to its setpoint (the held model) and reaches T x its speed in a
  // cycle; ideal drives follow the cascade's command filter.
  const ActuatorSpec& drive = sc.loop.actuators;
  d.lqi.mass = drive.servo() ? MassModel::held : MassModel::command_filter;
  // The window is kept 1.5 deadbands wide at least: a command within the deadband of the mass
  // never starts the drive (at T = 0.25 s one cycle's travel is 0.64 mm of a 1 mm deadband).
  if (drive.servo())
    d.lqi.drive_reach = std::max(d.lqi.T * drive.mass_speed, 1.5 * drive.mass_deadband);
  d.lqi.filter = p.filter;
  d.lqi.r_p1_max = p.r_p1_max;
  if (!(d.lqi.q_theta > 0)) d.lqi.q_theta = lqi_q_theta(d.lqi.T);
  const auto fail = [&](const char* table, const Error& e) {
    char t[32];
    std::snprintf(t, sizeof t, "%.6g", d.lqi.T);
    throw std::invalid_argument("cascade." + spec.name + "." + table + ": the design at T = " + t +
                                " s failed: " + to_message(e));
  };
  control::DiscreteSlidingParams<double> out;
  if (p.outer_law == control::OuterLaw::sliding) {
    const auto designed = control::design_discrete_sliding<double>(d);
    if (!designed) fail("sliding", designed.error());
    out = designed.value().params;
  } else {
    const auto designed = control::design_lqi<double>(d.lqi);
    if (!designed) fail("lqi", designed.error());
    out.lqi = designed.value().params;  // C = 0, lambda = 0, k1 = k2 = 0: the LQI
  }
  // The holding law for the noise the run's sensors declare (ideal drives: with a servo's
  // deadband it is not measured yet).
  if (spec.holding && !drive.servo()) {
    const auto& s = sc.loop.sensors.by_state;
    control::PitchNoise noise;
    noise.theta = s[state::theta].sigma;
    noise.omega2 = s[state::omega2].sigma;
    noise.v1 = s[state::v1].sigma;
    noise.v3 = s[state::v3].sigma;
    noise.r_p1 = s[state::r_p1].sigma;
    noise.r_p1_dot = s[state::r_p1_dot].sigma;
    const auto hold = control::design_holding<double>(d.lqi, noise);
    if (!hold) fail("lqi", hold.error());
    out.hold = hold.value().params;
  }
  return out;
}

/// The sliding outer loop needs v -> s1_bar minimum phase (control/cascade_zeros.hpp) at both
/// ends of the manoeuvre; a k_xi past the edge is refused, naming the key and the edge.
inline void check_minimum_phase(const RunTrims& trims, const CascadeSpec& spec,
                                const control::CascadeParams<double>& p) {
  const Result<Trim<double>> ends[2] = {trims.believed, trims.reference};
  for (const auto& trim : ends) {
    if (!trim) continue;  // only the plant reaches the initial glide: nothing of the model's
    if (const Status st = control::check_minimum_phase(p, trim.value()); !st)
      throw std::invalid_argument("cascade." + spec.name + ".k_xi: " + to_message(st.error()));
  }
}

/// The volume law's hysteresis when the file gives none: five standard deviations of the
/// ballast sensor's noise (the noise alone starts the pump once in ~1.7 million samples), at
/// least 1 g.
inline double pump_hysteresis(const Scenario& sc) {
  return std::max(5 * sc.loop.sensors.by_state[state::m_b].sigma, 1e-3);
}

template <class Record>
RunOutcome run(const Scenario& sc, const std::string& name, Record&& record) {
  ClosedLoopOptions o = sc.loop;
  // The events must leave a valid plant (the reader has said which one does not).
  if (const Status st = o.GliderWorld::validate(sc.plant); !st)
    throw std::invalid_argument(to_message(st.error()));
  const RunTrims trims = RunTrims::of(sc);
  if (sc.structure == Structure::paper) {
    const SingleLoopSpec& spec = detail::find_spec(sc.single_loops, name);
    o.disturbance_known_to_controller =
        spec.params.pitch.known_disturbance || spec.params.buoyancy.known_disturbance;
    const auto created = control::SingleLoopController<double>::create(spec.params);
    if (!created) throw std::invalid_argument(name + ": " + to_message(created.error()));
    auto loop = created.value();
    return detail::fly_estimated(sc, trims, loop, o, record);
  }
  const CascadeSpec& spec = detail::find_spec(sc.cascades, name);
  control::CascadeParams<double> params = spec.params;
  const Result<int> decimation = outer_decimation(sc, &spec);  // the outer loop's rate
  if (!decimation)
    throw std::invalid_argument((spec.outer_sample_time > 0 ? "cascade." + name + "." : "") +
                                to_message(decimation.error()));
  params.outer_decimation = decimation.value();
  if (params.outer_law != control::OuterLaw::super_twisting && sc.loop.mode == Mode::continuous)
    throw std::invalid_argument("cascade." + name +
                                ": outer_law = " + std::string(name_of(params.outer_law)) +
                                " is a sampled law: mode continuous cannot fly it");
  if (params.buoyancy.law == control::BuoyancyLaw::volume) {
    if (sc.loop.mode == Mode::continuous)
      throw std::invalid_argument("cascade." + name +
                                  ".buoyancy: law = volume is a sampled law: mode continuous "
                                  "cannot fly it");
    params.buoyancy.hysteresis =
        std::isnan(spec.pump_hysteresis) ? pump_hysteresis(sc) : spec.pump_hysteresis;
  }
  if (params.outer_law == control::OuterLaw::lqi || params.outer_law == control::OuterLaw::sliding)
    params.sliding = design_outer_law(sc, trims, spec, params);
  if (params.outer_law == control::OuterLaw::super_twisting)
    check_minimum_phase(trims, spec, params);
  const auto created = control::CascadeController<double>::create(params);
  if (!created) throw std::invalid_argument(name + ": " + to_message(created.error()));
  auto loop = created.value();
  return detail::fly_estimated(sc, trims, loop, o, record);
}

}  // namespace aug::sim
