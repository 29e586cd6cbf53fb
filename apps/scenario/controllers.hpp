// SPDX-License-Identifier: MIT
#pragma once
// [controllers.<name>] (the paper's single loop) and [cascade.<name>] (the cascade), each loop's
// algorithm and gains (docs/scenarios.md).

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"
#include "keys.hpp"

namespace aug::apps::scenario {

/// The sections a controller's validation error may be the user's in: its own table, [model]
/// over [plant] (a model parameter is named model.<key> where [model] gives it, else
/// plant.<key>) and [actuators] (the cascade's limits).
struct ControllerKeys {
  const Section& model;
  const Section& actuators;
};

/// Fails on the controller's validation error, under the key the user wrote.
template <class T, std::size_t N>
[[noreturn]] void fail_params(const Section& controller, const ControllerKeys& keys, const Error& e,
                              const Key<T> (&rows)[N]) {
  if (is_glider_parameter(e.field)) keys.model.fail(e.field, to_message(e));
  if (row_of_field(rows, e.field)) controller.fail(e, rows);
  if (row_of_field(kActuatorKeys, e.field)) keys.actuators.fail(e, kActuatorKeys);
  controller.fail(e.field, to_message(e));  // a loop's gain: it was checked as its loop was read
}

/// One channel's algorithm: [controllers.<name>.pitch] or [controllers.<name>.buoyancy].
/// With `bounds` (the cascade's inner and buoyancy loops), a variable_gain loop may also give
/// the state-dependent bound coefficients g1_theta ... g2_m_b (disturbance_bound_model.hpp).
inline AlgorithmParams read_algorithm(Section s, control::Algorithm kind,
                                      control::Discretisation disc,
                                      control::DisturbanceBoundModel<double>* bounds = nullptr) {
  AlgorithmParams a;
  a.kind = kind;
  disc = s.choice("discretisation", disc);  // a loop may override its table's discretisation
  const double z_max = s.positive("z_max", std::numeric_limits<double>::infinity());
  control::visit_params(a, [&](auto& params) {
    for (const auto& g : std::decay_t<decltype(params)>::gain_fields())
      s.read(gain_key(g), params);
    params.discretisation = disc;
    params.limits.z_max = z_max;
  });
  if (kind == control::Algorithm::variable_gain && bounds) {
    s.read_all(kBoundKeys, *bounds);
    if (const Status bs = bounds->validate(); !bs) s.fail(bs.error(), kBoundKeys);
  }
  // The gains' names are their keys (gain_fields()), as are z_max's and the limits'.
  if (const Status st = a.validate(); !st) s.fail(st.error().field, to_message(st.error()));
  s.done();
  return a;
}

inline control::Algorithm read_kind(Section& s) {
  if (!s.has("algorithm"))
    s.fail("algorithm",
           "missing (one of: " + sim::name_list<control::Algorithm>() + " is required)");
  return s.choice("algorithm", control::Algorithm::stw);
}

/// [controllers.<name>]: the paper's single-loop law, exactly as designed (no actuator limits).
inline sim::SingleLoopSpec read_controller(Section s, const std::string& name,
                                           const GliderParameters<double>& nominal,
                                           const ControllerKeys& keys) {
  sim::SingleLoopSpec c;
  c.name = name;
  const control::Algorithm kind = read_kind(s);
  const auto disc = s.choice("discretisation", control::Discretisation::explicit_euler);
  s.read_all(kSingleLoopKeys, c.params);
  auto& pitch = c.params.pitch;
  pitch.input_gain = s.choice("input_gain", control::InputGain::unnormalised);
  const bool known = s.flag("known_disturbance", false);
  pitch.known_disturbance = known;
  pitch.nominal = nominal;
  pitch.algorithm = read_algorithm(s.section("pitch"), kind, disc);
  auto& buoy = c.params.buoyancy;
  buoy.known_disturbance = known;
  buoy.algorithm = read_algorithm(s.section("buoyancy"), kind, disc);
  if (const Status st = c.params.validate(); !st) fail_params(s, keys, st.error(), kSingleLoopKeys);
  s.done();
  return c;
}

/// outer_law and its tables: [cascade.<name>.lqi] (weights of lqi and sliding),
/// [cascade.<name>.sliding] (the super-twisting gains) or [cascade.<name>.pilot]. The lqi and
/// sliding gains are designed for the run's outer sample time in sim::design_outer_law
/// (aug/scenario/cascade_for_run.hpp).
inline void read_outer_law(Section& s, sim::CascadeSpec& c) {
  auto& p = c.params;
  p.outer_law = s.choice("outer_law", control::OuterLaw::super_twisting);
  Section lqi = s.section("lqi"), sliding = s.section("sliding"), pilot = s.section("pilot");
  const bool designed =
      p.outer_law == control::OuterLaw::lqi || p.outer_law == control::OuterLaw::sliding;
  if (designed) {
    control::LqiDesign& d = c.outer_design.lqi;
    if (lqi.has("q_theta")) d.q_theta = lqi.positive("q_theta", 0);
    d.q_omega = lqi.number("q_omega", d.q_omega);
    if (!(d.q_omega >= 0)) lqi.fail("q_omega", "must be >= 0 [s^2/rad^2]");
    d.q_integral = lqi.positive("q_integral", d.q_integral);
    d.r = lqi.positive("r", d.r);
    c.holding = lqi.flag("holding", c.holding);
    d.integral_dead_zone = lqi.number("integral_dead_zone_deg", 0) * kDeg;
    if (!(d.integral_dead_zone >= 0 && d.integral_dead_zone < 10 * kDeg))
      lqi.fail("integral_dead_zone_deg", "must lie in [0, 10) [deg]");
    // Placeholders until the run designs the gains: the cascade validates as complete.
    p.sliding.lqi.T = 1;
    p.sliding.lqi.r_p1_max = p.r_p1_max;
  }
  if (p.outer_law == control::OuterLaw::sliding) {
    auto& d = c.outer_design;
    d.k1 = sliding.number("k1", d.k1);
    if (!(d.k1 >= 0 && std::isfinite(d.k1))) sliding.fail("k1", "must be >= 0 [m^0.5/s]");
    d.k2 = sliding.number("k2", d.k2);
    if (!(d.k2 >= 0 && std::isfinite(d.k2))) sliding.fail("k2", "must be >= 0 [m/s^2]");
  }
  if (p.outer_law == control::OuterLaw::pilot) {
    p.pilot.k_p = pilot.positive("k_p", p.pilot.k_p);
    p.pilot.deadband = pilot.number("deadband", p.pilot.deadband);
    p.pilot.r_p1_max = p.r_p1_max;
    if (const Status st = p.pilot.validate(); !st)
      pilot.fail(st.error().field, to_message(st.error()));
  }
  lqi.done();
  sliding.done();
  pilot.done();
}

/// [cascade.<name>]: the cascade with its outer, inner and buoyancy loops and the actuators;
/// its own outer_sample_time (a whole multiple of `sample_time`) where it gives one.
inline sim::CascadeSpec read_cascade(Section s, const std::string& name,
                                     const GliderParameters<double>& nominal, const Actuators& a,
                                     const ControllerKeys& keys, double sample_time) {
  sim::CascadeSpec c;
  c.name = name;
  const control::Algorithm kind = read_kind(s);
  const auto disc = s.choice("discretisation", control::Discretisation::explicit_euler);
  auto& p = c.params;
  s.read_all(kCascadeKeys, p);
  if (s.has("outer_sample_time")) {
    c.outer_sample_time = s.positive("outer_sample_time", 0);
    if (!sim::outer_decimation(c.outer_sample_time, sample_time))
      s.fail("outer_sample_time", "must be a whole multiple >= 1 of sample_time (" +
                                      Section::shortest(sample_time) + " s), got " +
                                      Section::shortest(c.outer_sample_time) + " s");
  }
  // Command the mass within 90 % of its rail: it overshoots its filtered reference slightly
  // (a servo drive stops at its setpoint: the whole range).
  p.r_p1_max = a.servo ? a.r_p1_max : sim::kCommandRailFraction * a.r_p1_max;
  p.filter.rate_max = a.r_p1_dot_max;
  // Servo drives: the mass follows r_ref at the drive's speed and the pump its setpoint, so the
  // inner loop's w1 and the buoyancy loop's u_b are not flown and their limits do not apply.
  p.w1_max = a.servo ? std::numeric_limits<double>::infinity() : a.w1_max;
  p.saturation_time = a.saturation_time;
  p.nominal = nominal;
  read_outer_law(s, c);
  // The sliding outer loop's gains, [cascade.<name>.outer], only where it flies (a stand-in that
  // validates otherwise; an [outer] table beside another outer law is an unknown key).
  if (p.outer_law == control::OuterLaw::super_twisting) {
    p.outer = read_algorithm(s.section("outer"), kind, disc);
  } else {
    p.outer.kind = control::Algorithm::stw;
    p.outer.stw.k1 = p.outer.stw.k2 = 1;
  }
  p.inner = read_algorithm(s.section("inner"), kind, disc, &p.inner_bounds);
  // The buoyancy loop: the sliding loop, or the pump driven to the set volume (no gains).
  Section buoyancy = s.section("buoyancy");
  p.buoyancy.law = buoyancy.choice("law", control::BuoyancyLaw::super_twisting);
  if (p.buoyancy.law == control::BuoyancyLaw::volume) {
    if (buoyancy.has("hysteresis")) {
      c.pump_hysteresis = buoyancy.number("hysteresis", 0);
      if (!(c.pump_hysteresis >= 0 && std::isfinite(c.pump_hysteresis)))
        buoyancy.fail("hysteresis", "must be >= 0 [kg]");
    }
    buoyancy.done();
  } else {
    p.buoyancy.algorithm = read_algorithm(buoyancy, kind, disc, &p.buoyancy_bounds);
  }
  p.buoyancy.u_b_max = a.servo ? std::numeric_limits<double>::infinity() : a.u_b_max;
  p.buoyancy.m_b_min = a.m_b_min;
  p.buoyancy.m_b_max = a.m_b_max;
  if (const Status st = p.validate(); !st) fail_params(s, keys, st.error(), kCascadeKeys);
  s.done();
  return c;
}

/// The named tables of [<table>.<name>], each read by read_one(section, name); whether any.
template <class ReadOne>
bool read_named(Section& top, const toml::table& root, const char* table, ReadOne read_one) {
  auto cs = top.section(table);
  std::vector<std::string> names;
  if (const toml::table* t = root[table].as_table())
    for (auto&& [k, v] : *t)
      names.emplace_back(k.str());
  for (const auto& name : names) {
    if (name.empty() ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
      cs.fail(name, "controller names use a-z, 0-9, '_' and '-' only");
    read_one(cs.section(name.c_str()), name);
  }
  cs.done();
  return !names.empty();
}

/// [controllers.*] and [cascade.*]: only the tables of the structure that flies are required;
/// both may be present.
inline void read_controllers(Section& top, const toml::table& root, sim::Scenario& sc,
                             const Actuators& act, const std::string& file) {
  static const toml::table no_table;
  const auto keys_of = [&](const char* name) {
    const toml::table* t = root[name].as_table();
    return t ? t : &no_table;
  };
  const Section plant_keys(*keys_of("plant"), "plant", file);
  const Section model_keys(*keys_of("model"), "model", file, plant_keys);
  const Section actuator_keys(*keys_of("actuators"), "actuators", file);
  const ControllerKeys keys{model_keys, actuator_keys};
  const bool has_single_loops = read_named(top, root, "controllers", [&](Section s, const auto& n) {
    sc.single_loops.push_back(read_controller(std::move(s), n, sc.model, keys));
  });
  const bool has_cascades = read_named(top, root, "cascade", [&](Section s, const auto& n) {
    sc.cascades.push_back(read_cascade(std::move(s), n, sc.model, act, keys, sc.loop.sample_time));
  });
  if (sc.structure == sim::Structure::paper && !has_single_loops)
    top.fail("controllers", "structure = \"paper\" needs [controllers.<name>] tables");
  if (sc.structure == sim::Structure::cascade && !has_cascades)
    top.fail("cascade", "structure = \"cascade\" needs [cascade.<name>] tables");
}

}  // namespace aug::apps::scenario
