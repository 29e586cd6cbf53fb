// SPDX-License-Identifier: MIT
#pragma once
// Monte Carlo over a scenario (docs/monte_carlo.md): the [uncertainty] section's distributions,
// drawn per draw from a stream that depends only on the seed S and the draw's index (so any
// number of threads or shards gives the same draws), applied to a copy of the scenario; and the
// [success] criterion. The distributions are our own code over std::mt19937_64 (whose output the
// standard fixes): std's distributions differ between library versions.

#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "aug/model/trim.hpp"
#include "aug/scenario/run_outcome.hpp"
#include "scenario/keys.hpp"
#include "scenario/plant.hpp"
#include "scenario_file.hpp"
#include "scenario_input.hpp"
#include "toml_section.hpp"

namespace aug::apps {
enum class Distribution { uniform, normal, truncated_normal, log_uniform };
}  // namespace aug::apps

template <>
struct aug::sim::EnumNames<aug::apps::Distribution> {
  static constexpr NameList<aug::apps::Distribution, 4> list{{
      {aug::apps::Distribution::uniform, "uniform"},
      {aug::apps::Distribution::normal, "normal"},
      {aug::apps::Distribution::truncated_normal, "truncated_normal"},
      {aug::apps::Distribution::log_uniform, "log_uniform"},
  }};
};

namespace aug::apps {

/// splitmix64 (Steele, Lea, Flood 2014): a well-mixed 64-bit value from any 64-bit value.
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The stream of variable `k` of draw `index` of a Monte Carlo seeded `seed`: each variable has
/// its own stream, so adding a variable does not change the others' values.
inline std::mt19937_64 draw_stream(std::uint64_t seed, std::uint64_t index, std::uint64_t k) {
  return std::mt19937_64(splitmix64(splitmix64(splitmix64(seed) ^ index) ^ (k + 1)));
}

/// A uniform number in [0, 1) from 53 bits of the stream.
inline double unit_uniform(std::mt19937_64& g) {
  return double(g() >> 11) * 0x1.0p-53;
}

/// A standard normal (Box-Muller on two uniforms; log of a value in (0, 1]).
inline double standard_normal(std::mt19937_64& g) {
  const double u1 = 1.0 - unit_uniform(g), u2 = unit_uniform(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

/// One uncertain quantity: its distribution, in absolute units or as a factor of the nominal.
struct UncertainVariable {
  std::string name;  ///< e.g. "plant.K_M", "disturbance.a1" (the mc_runs.csv column)
  Distribution dist = Distribution::uniform;
  bool factor = false;  ///< the draw multiplies the scenario's nominal value
  double lo = 0, hi = 0, mean = 0, sigma = 0;
  double unit = 1;  ///< the column shows value / unit (degrees for an absolute glide angle)

  double draw(std::mt19937_64& g) const {
    switch (dist) {
      case Distribution::uniform:
        return lo + (hi - lo) * unit_uniform(g);
      case Distribution::log_uniform:
        return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * unit_uniform(g));
      case Distribution::normal:
        return mean + sigma * standard_normal(g);
      case Distribution::truncated_normal:
        // Rejection: the reader has checked that [lo, hi] holds >= 1e-3 of the normal's mass.
        for (int i = 0; i < 1000000; ++i) {
          const double x = mean + sigma * standard_normal(g);
          if (x >= lo && x <= hi) return x;
        }
        return std::clamp(mean, lo, hi);
    }
    return mean;
  }
};

/// Which runs count as successes ([success]).
struct SuccessCriterion {
  bool ok = true, saturated = false, stalled = false, off_target = false;  ///< statuses accepted
  bool low_margin = true;  ///< in spec with a margin warning: a success unless the file says
  double theta_sse_max = std::numeric_limits<double>::infinity();       ///< [rad]
  double theta_settling_max = std::numeric_limits<double>::infinity();  ///< [s]
  double m_em_settling_max = std::numeric_limits<double>::infinity();   ///< [s]
};

/// The [uncertainty] and [success] sections of a scenario file.
struct UncertaintySpec {
  std::vector<UncertainVariable> variables;  ///< in the file's order of sections, keys sorted
  bool sensor_seed = false;                  ///< each draw gets its own sensor-noise seed
  SuccessCriterion success{};
};

/// The statuses of a draw's run: the closed loop's, and "refused" (the drawn scenario cannot be
/// flown: an invalid plant, a trim out of reach).
inline const char* status_name(int s) {
  static const char* const names[] = {"ok",      "envelope",   "solver",     "saturated",
                                      "stalled", "off_target", "low_margin", "refused"};
  return names[s];
}
constexpr int kStatusRefused = 7;

namespace detail {

/// The nominal value a variable's factor multiplies, and where its drawn value goes.
inline double* target(sim::Scenario& sc, const std::string& group, const std::string& key,
                      std::size_t sensor = 0) {
  if (group == "plant" || group == "model") {
    GliderParameters<double>& p = group == "plant" ? sc.plant : sc.model;
    const std::size_t i = glider_parameter_index(key);
    if (i < kGliderParameterCount) return &kGliderParameterFields<double>[i].of(p);
    return nullptr;
  }
  if (group == "disturbance") {
    for (const auto& k : scenario::kDisturbanceKeys)
      if (key == k.key) return &k.of(sc.loop.disturbance);
    return nullptr;
  }
  if (group == "initial" || group == "reference") {
    sim::GlideSpec& g = group == "initial" ? sc.initial : sc.reference;
    if (key == "glide_angle") return &g.glide_angle;
    if (key == "speed") return &g.speed;
    return nullptr;
  }
  if (group == "sensors") return &sc.loop.sensors.by_state[sensor].sigma;
  return nullptr;
}

inline std::size_t sensor_index(const std::string& key) {
  for (int i : sim::SensorSet::quantities)
    if (key == state::name(i)) return std::size_t(i);
  return std::size_t(-1);
}

inline std::string group_keys(const std::string& group) {
  if (group == "plant" || group == "model") return scenario::parameter_names() + ", hydro";
  if (group == "disturbance") {
    std::string names;
    for (const auto& k : scenario::kDisturbanceKeys)
      names += (names.empty() ? "" : ", ") + std::string(k.key);
    return names;
  }
  if (group == "initial" || group == "reference") return "glide_angle, speed";
  std::string names;
  for (int i : sim::SensorSet::quantities)
    names += (names.empty() ? "" : ", ") + std::string(state::name(i));
  return names + ", seed";
}

inline UncertainVariable read_variable(Section& v, const std::string& name, bool angle) {
  UncertainVariable u;
  u.name = name;
  u.dist = v.choice("distribution", Distribution::uniform);
  const std::string scale = v.text("scale", "absolute");
  if (scale != "absolute" && scale != "factor")
    v.fail("scale", "'" + scale + "' is not one of: absolute, factor");
  u.factor = scale == "factor";
  const double unit = angle && !u.factor ? kDeg : 1.0;  // angles in degrees, like [initial]
  u.unit = unit;
  const bool bounded = u.dist != Distribution::normal;
  const bool gaussian = u.dist == Distribution::normal || u.dist == Distribution::truncated_normal;
  for (const char* k : {"lo", "hi"})
    if (!bounded && v.has(k)) v.fail(k, "only with a uniform, log_uniform or truncated_normal");
  for (const char* k : {"mean", "sigma"})
    if (!gaussian && v.has(k)) v.fail(k, "only with a normal or truncated_normal");
  if (bounded) {
    u.lo = v.number("lo", 0, true) * unit;
    u.hi = v.number("hi", 0, true) * unit;
    if (!(u.lo <= u.hi))
      v.fail("hi", "must be >= lo (" + Section::shortest(u.lo / unit) + "), got " +
                       Section::shortest(u.hi / unit));
  }
  if (gaussian) {
    u.mean = v.number("mean", 0, true) * unit;
    u.sigma = v.number("sigma", 0, true) * unit;
    if (u.sigma < 0) v.fail("sigma", "must be >= 0, got " + Section::shortest(u.sigma / unit));
  }
  if (u.dist == Distribution::log_uniform && !(u.lo > 0))
    v.fail("lo", "a log_uniform needs lo > 0, got " + Section::shortest(u.lo / unit));
  if (u.dist == Distribution::truncated_normal) {
    const auto cdf = [&](double x) {
      return u.sigma > 0 ? 0.5 * std::erfc(-(x - u.mean) / (u.sigma * std::sqrt(2.0)))
                         : (x >= u.mean ? 1.0 : 0.0);
    };
    if (!(cdf(u.hi) - cdf(u.lo) >= 1e-3) && !(u.sigma == 0 && u.mean >= u.lo && u.mean <= u.hi))
      v.fail("lo", "[lo, hi] holds less than 0.1 % of the normal (mean and sigma)");
  }
  v.done();
  return u;
}

}  // namespace detail

/// Reads [uncertainty] and [success] of `file` (the rest of the file is read_scenario_file's).
inline UncertaintySpec read_uncertainty(const std::filesystem::path& path) {
  const std::string file = path.string();
  toml::table root = parse_scenario_toml(file);
  Section top(root, "", file);
  UncertaintySpec spec;
  auto u = top.section("uncertainty");
  static const char* const groups[] = {"plant",   "model",     "disturbance",
                                       "initial", "reference", "sensors"};
  for (const char* group : groups) {
    if (!u.has(group)) continue;
    auto g = u.section(group);
    std::vector<std::string> keys;
    if (const toml::table* t = root["uncertainty"][group].as_table())
      for (auto&& [k, v] : *t)
        keys.emplace_back(k.str());
    for (const auto& key : keys) {
      if (std::string(group) == "sensors" && key == "seed") {
        spec.sensor_seed = g.flag("seed", false);
        continue;
      }
      sim::Scenario probe;
      const bool known =
          key == "hydro" && (std::string(group) == "plant" || std::string(group) == "model");
      if (!known &&
          !(std::string(group) == "sensors" ? detail::sensor_index(key) != std::size_t(-1)
                                            : detail::target(probe, group, key) != nullptr))
        g.fail(key, "unknown parameter '" + key + "' (one of: " + detail::group_keys(group) + ")");
      auto v = g.section(key.c_str());
      spec.variables.push_back(
          detail::read_variable(v, std::string(group) + "." + key, key == "glide_angle"));
    }
    g.done();
  }
  u.done();
  auto s = top.section("success");
  spec.success.saturated = s.flag("accept_saturated", false);
  spec.success.stalled = s.flag("accept_stalled", false);
  spec.success.off_target = s.flag("accept_off_target", false);
  spec.success.low_margin = s.flag("accept_low_margin", true);
  spec.success.theta_sse_max =
      s.positive("theta_sse_max_deg", spec.success.theta_sse_max / kDeg) * kDeg;
  spec.success.theta_settling_max =
      s.positive("theta_settling_max", spec.success.theta_settling_max);
  spec.success.m_em_settling_max = s.positive("m_em_settling_max", spec.success.m_em_settling_max);
  s.done();
  return spec;
}

/// The values of one draw, in the order of spec.variables (then the sensor seed, if drawn).
struct Draw {
  std::uint64_t index = 0;
  std::vector<double> values;  ///< as the column shows them: degrees for glide angles
  std::uint64_t sensor_seed = 0;
};

inline Draw draw(const UncertaintySpec& spec, std::uint64_t seed, std::uint64_t index) {
  Draw d;
  d.index = index;
  for (std::size_t k = 0; k < spec.variables.size(); ++k) {
    auto g = draw_stream(seed, index, k);
    d.values.push_back(spec.variables[k].draw(g));
  }
  auto g = draw_stream(seed, index, spec.variables.size());
  d.sensor_seed = g() >> 11;  // fits a double exactly, like the file's seed
  return d;
}

/// The scenario of a draw: `nominal` with the drawn values; the controllers' model copies follow
/// [model] draws. Throws std::invalid_argument when the drawn scenario cannot be flown.
inline sim::Scenario drawn_scenario(const sim::Scenario& nominal, const UncertaintySpec& spec,
                                    const Draw& d) {
  sim::Scenario sc = nominal;
  for (std::size_t k = 0; k < spec.variables.size(); ++k) {
    const UncertainVariable& u = spec.variables[k];
    const std::string group = u.name.substr(0, u.name.find('.'));
    const std::string key = u.name.substr(u.name.find('.') + 1);
    const double x = d.values[k];
    if (key == "hydro") {  // every coefficient, by the factor (or absolute: the same number)
      GliderParameters<double>& p = group == "plant" ? sc.plant : sc.model;
      const GliderParameters<double>& p0 = group == "plant" ? nominal.plant : nominal.model;
      p.hydro = p0.hydro.scaled(x);
      continue;
    }
    const std::size_t sensor = group == "sensors" ? detail::sensor_index(key) : 0;
    double* t = detail::target(sc, group, key, sensor);
    *t = u.factor ? *t * x : x;
    if (group == "sensors") sc.loop.sensors.by_state[sensor].present = true;
  }
  if (spec.sensor_seed) sc.loop.sensors.seed = d.sensor_seed;
  if (const Status st = sc.plant.validate(); !st)
    throw std::invalid_argument("plant: " + to_message(st.error()));
  if (const Status st = sc.model.validate(); !st)
    throw std::invalid_argument("model: " + to_message(st.error()));
  for (auto& c : sc.cascades)
    c.params.nominal = sc.model;
  for (auto& c : sc.single_loops)
    c.params.pitch.nominal = sc.model;
  if (sc.guided)  // down positive: a dive sinks
    sc.guidance.z_dot_command =
        (sc.reference.glide_angle < 0 ? 1 : -1) * std::abs(nominal.guidance.z_dot_command);
  // Trims out of the cascade's reach are refused, as the reader refuses them.
  for (const auto& c : sc.cascades) {
    const auto check = [&](const GliderParameters<double>& p, const sim::GlideSpec& g,
                           const char* what) {
      const auto t = compute_trim(p, g.glide_angle, g.speed);
      if (!t) throw std::invalid_argument(std::string(what) + ": " + to_message(t.error()));
      if (sc.structure == sim::Structure::cascade &&
          (std::abs(t.value().r_p1) > c.params.r_p1_max ||
           t.value().m_b < c.params.buoyancy.m_b_min || t.value().m_b > c.params.buoyancy.m_b_max))
        throw std::invalid_argument(std::string(what) +
                                    ": the trim is beyond the actuators (r_p1 or m_b)");
    };
    check(sc.plant, sc.initial, "initial");
    check(sc.model, sc.reference, "reference");
    break;
  }
  return sc;
}

/// Whether a run counts as a success.
inline bool succeeded(const SuccessCriterion& c, int status, const sim::Metrics& m) {
  const bool status_ok = (status == int(sim::RunStatus::ok) && c.ok) ||
                         (status == int(sim::RunStatus::saturated) && c.saturated) ||
                         (status == int(sim::RunStatus::stalled) && c.stalled) ||
                         (status == int(sim::RunStatus::off_target) && c.off_target) ||
                         (status == int(sim::RunStatus::low_margin) && c.low_margin);
  const auto within = [](double v, double max) { return std::isinf(max) || v <= max; };
  return status_ok && within(m.theta_sse, c.theta_sse_max) &&
         within(m.theta_settling_time, c.theta_settling_max) &&
         within(m.m_em_settling_time, c.m_em_settling_max);
}

}  // namespace aug::apps
