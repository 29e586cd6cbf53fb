// SPDX-License-Identifier: MIT
#pragma once
// The one scenario runner: trim -> reference -> controller -> closed loop -> metrics, for one
// named controller of a scenario. aug_sim, the tests, the benchmarks and the no-allocation test
// all fly scenarios through run(). It refuses with a Failure, never an exception of its own.
// Needs SUNDIALS (target aug::cvode) for the CVODE integrator.

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "aug/control/pitch_reference_shaper.hpp"
#include "aug/core/error_message.hpp"
#include "aug/estimation/estimated_controller.hpp"
#include "aug/mission/energy.hpp"
#include "aug/mission/mission.hpp"
#include "aug/mission/yo_log.hpp"
#include "aug/record/metrics.hpp"
#include "aug/scenario/cascade_for_run.hpp"
#include "aug/scenario/run_outcome.hpp"
#include "aug/scenario/run_trims.hpp"
#include "aug/scenario/scenario.hpp"
#include "aug/sim/cvode_plant_integrator.hpp"
#include "aug/world/glider_plant.hpp"

namespace aug::sim {

namespace detail {
template <class Spec>
const Spec* find_spec(const std::vector<Spec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return &s;
  return nullptr;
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
Expected<RunOutcome> fly(const Scenario& sc, Loop& loop, const ClosedLoopOptions& o,
                         const Manoeuvre& m, Refs& refs, Record& record) {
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
    if (const Status st = cvode.status(); !st) return Failure{"cvode: " + to_message(st.error())};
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
  judge(sc, mission, out);
  return out;
}

/// The pitch reference shaper of the scenario (checked by the reader; a Failure names it).
inline Expected<control::PitchReferenceShaper<double>> make_shaper(const Scenario& sc) {
  const auto created = control::PitchReferenceShaper<double>::create(sc.shaping);
  if (!created) return Failure{"reference: " + to_message(created.error())};
  return created.value();
}

/// The references of a run: the reference trim from t = 0, its pitch shaped from the initial
/// trim's (aug/control/pitch_reference_shaper.hpp) unless the scenario asks for the step.
/// A mission's references: the legs' trims of the model, the pitch shaped at each switch unless
/// the scenario asks for steps (aug/mission/mission.hpp).
template <class Loop, class Record>
Expected<RunOutcome> fly_shaped(const Scenario& sc, const RunTrims& trims, Loop& loop,
                                const ClosedLoopOptions& o, Record& record) {
  const Manoeuvre m = manoeuvre(sc, trims);
  if (!sc.shape_pitch && !sc.mission.active) {
    const control::GliderReference<double> step = m.ref;
    return fly(sc, loop, o, m, step, record);
  }
  auto created = make_shaper(sc);
  if (!created) return created.failure();
  control::PitchReferenceShaper<double> shaper = std::move(created).value();
  if (sc.mission.active) {
    const LegTrims legs{trims.dive.theta, trims.dive.m_b, trims.climb.theta, trims.climb.m_b};
    MissionReferences refs(sc.mission, legs, sc.shape_pitch ? &shaper : nullptr, m.x0[state::theta],
                           o.sample_time);
    return fly(sc, loop, o, m, refs, record);
  }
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

/// The EKF an estimating autopilot starts with: its model, started in the model's trim of the
/// initial glide (what it believes), measurement noise from the scenario's sensors.
inline Expected<estimation::GliderEkf<double>> make_ekf(const Scenario& sc, const RunTrims& trims,
                                                        bool (&measured)[8]) {
  estimation::GliderEkfParams<double> p;
  p.nominal = sc.model;
  if (!trims.believed) return Failure{"initial: " + to_message(trims.believed.error())};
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
  if (!ekf) return Failure{"sensors: " + to_message(ekf.error())};
  return ekf.value();
}

/// Flies `loop` on the sensors as they are, or on the EKF's estimate.
template <class Loop, class Record>
Expected<RunOutcome> fly_estimated(const Scenario& sc, const RunTrims& trims, Loop& loop,
                                   const ClosedLoopOptions& o, Record& record) {
  if (sc.estimator == Estimator::none) return fly_shaped(sc, trims, loop, o, record);
  bool measured[8];
  const auto ekf = make_ekf(sc, trims, measured);
  if (!ekf) return ekf.failure();
  estimation::EstimatedController<Loop> estimated(ekf.value(), loop, measured);
  return fly_shaped(sc, trims, estimated, o, record);
}
}  // namespace detail

/// Flies controller `name` of the scenario's structure; `record(const TraceRow&)` sees each row.
/// A Failure names what refused: a name the scenario does not define, events that would leave the
/// plant invalid (GliderWorld::validate(plant)), a glide without a trim, a cascade that cannot be
/// made for this run (cascade_params()), or a controller's create().
template <class Record>
Expected<RunOutcome> run(const Scenario& sc, const std::string& name, Record&& record) {
  ClosedLoopOptions o = sc.loop;
  // The events must leave a valid plant (the reader has said which one does not).
  if (const Status st = o.GliderWorld::validate(sc.plant); !st)
    return Failure{to_message(st.error())};
  const auto trims = RunTrims::of(sc);
  if (!trims) return trims.failure();
  if (sc.structure == Structure::paper) {
    const SingleLoopSpec* spec = detail::find_spec(sc.single_loops, name);
    if (!spec) return Failure{"no controller '" + name + "'"};
    o.disturbance_known_to_controller =
        spec->params.pitch.known_disturbance || spec->params.buoyancy.known_disturbance;
    const auto created = control::SingleLoopController<double>::create(spec->params);
    if (!created) return Failure{name + ": " + to_message(created.error())};
    auto loop = created.value();
    return detail::fly_estimated(sc, trims.value(), loop, o, record);
  }
  const CascadeSpec* spec = detail::find_spec(sc.cascades, name);
  if (!spec) return Failure{"no controller '" + name + "'"};
  const auto params = cascade_params(sc, *spec, trims.value());
  if (!params) return params.failure();
  const auto created = control::CascadeController<double>::create(params.value());
  if (!created) return Failure{name + ": " + to_message(created.error())};
  auto loop = created.value();
  return detail::fly_estimated(sc, trims.value(), loop, o, record);
}

}  // namespace aug::sim
