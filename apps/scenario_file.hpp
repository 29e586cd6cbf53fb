#pragma once
// Reading a scenario from a TOML file (format: docs/scenarios.md). Every key is checked:
// a malformed file, an unknown key, or a value of the wrong type or range throws ScenarioError
// with the file, the key (and its line) and the problem.

#include <toml++/toml.h>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "aug/core/error_message.hpp"
#include "aug/sim/names.hpp"
#include "aug/sim/scenario.hpp"
#include "scenario_input.hpp"

namespace aug::apps {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most RK4 substeps per sample a scenario may ask for (rk4_substeps).
inline constexpr long kMaxRk4Substeps = 1000;

namespace detail {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// One TOML table with the keys it may hold; reports anything else as unknown.
class Section {
 public:
  Section(const toml::table& table, std::string path, std::string file)
      : table_(table), path_(std::move(path)), file_(std::move(file)) {}
  /// A section whose errors on keys it does not hold are reported under `absent` instead (the
  /// [model] keys over the [plant] ones: a model parameter not in [model] is the plant's).
  Section(const toml::table& table, std::string path, std::string file, const Section& absent)
      : Section(table, std::move(path), std::move(file)) {
    absent_ = &absent;
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    if (absent_ && !key.empty() && !table_.get(key)) absent_->fail(key, problem);
    std::string where = file_ + ": ";
    const toml::node* n = key.empty() ? nullptr : table_.get(key);
    const std::string full = path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key);
    if (!full.empty()) where += "key '" + full + "'";
    if (n && n->source().begin.line > 0)
      where += " (line " + std::to_string(n->source().begin.line) + ")";
    throw ScenarioError(where + ": " + problem);
  }

  double number(const char* key, double fallback, bool required = false) {
    const toml::node* n = use(key);
    if (!n) {
      if (required) fail(key, "missing (a number is required)");
      return fallback;
    }
    if (!n->is_number()) fail(key, std::string("expected a number, got ") + type_name(*n));
    const double v = n->value<double>().value();
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }

  double positive(const char* key, double fallback, bool required = false) {
    const double v = number(key, fallback, required);
    if (!(v > 0)) fail(key, "must be > 0, got " + shortest(v));
    return v;
  }

  /// A whole number lo..hi (a number without a fraction); the message gives the range.
  long whole(const char* key, long fallback, long lo, long hi) {
    const double v = number(key, double(fallback));
    // hi + 1.0 is exact for hi = LONG_MAX (2^63): a value >= it does not fit a long.
    if (!(v >= double(lo) && v < double(hi) + 1.0 && v == std::floor(v) && long(v) <= hi))
      fail(key, "must be a whole number " + std::to_string(lo) + ".." + std::to_string(hi) +
                    ", got " + shortest(v));
    return long(v);
  }

  /// The shortest text that reads back as `v` (what the user wrote, not std::to_string's %f).
  static std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }

  bool flag(const char* key, bool fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, std::string("expected true or false, got ") + type_name(*n));
    return n->value<bool>().value();
  }

  std::string text(const char* key, const std::string& fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    if (!n->is_string()) fail(key, std::string("expected a string, got ") + type_name(*n));
    return n->value<std::string>().value();
  }

  /// One of the names of enumeration E (aug/sim/names.hpp); absent: `fallback`.
  template <class E>
  E choice(const char* key, E fallback) {
    const toml::node* n = table_.get(key);
    if (!n) {
      use(key);
      return fallback;
    }
    const std::string v = text(key, "");
    if (const auto e = sim::parse_name<E>(v)) return *e;
    fail(key, "'" + v + "' is not one of: " + sim::name_list<E>());
  }

  bool has(const char* key) const { return table_.get(key) != nullptr; }

  /// A sub-table, or nullptr when absent.
  const toml::table* table(const char* key) {
    const toml::node* n = use(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(key, std::string("expected a table, got ") + type_name(*n));
    return n->as_table();
  }

  Section section(const char* key) {
    static const toml::table empty;
    const toml::table* t = table(key);
    return Section(t ? *t : empty, path_.empty() ? key : path_ + "." + key, file_);
  }

  const toml::array* array_of_tables(const char* key) {
    const toml::node* n = use(key);
    if (!n) return nullptr;
    if (!n->is_array_of_tables())
      fail(key, "expected an array of tables ([[" + std::string(key) + "]])");
    return n->as_array();
  }

  /// Throws for any key that no reader asked for.
  void done() const {
    for (auto&& [k, v] : table_) {
      const std::string key(k.str());
      if (!used_.count(key)) fail(key, "unknown key");
    }
  }

 private:
  const toml::node* use(const char* key) {
    used_.insert(key);
    return table_.get(key);
  }
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::table:
        return "a table";
      case toml::node_type::array:
        return "an array";
      default:
        return "a date/time";
    }
  }

  const toml::table& table_;
  std::string path_, file_;
  std::set<std::string> used_;
  const Section* absent_ = nullptr;
};

/// Whether a validation Error's field is a GliderParameters field (kGliderParameterFields): an
/// error of a controller's model requirement is reported where the user wrote the parameter.
inline bool is_model_parameter(const std::string& field) {
  return is_glider_parameter(field);
}

/// Fails on the controller's validation error, under the key the user wrote. `model`: the [model]
/// keys over the [plant] ones (a model parameter is named model.<key> where [model] gives it,
/// else plant.<key>).
[[noreturn]] inline void fail_params(const Section& controller, const Section& model,
                                     const Error& e) {
  if (is_model_parameter(e.field)) model.fail(e.field, to_message(e));
  controller.fail(e.field, to_message(e));
}

/// [plant] or [model]: every GliderParameters field under its name (kGliderParameterFields); an
/// absent key keeps its value in `p` (Graver's default for [plant], the plant's for [model]).
inline void read_parameters(Section& s, GliderParameters<double>& p) {
  for (const auto& f : kGliderParameterFields<double>)
    f.of(p) = s.number(f.name, f.of(p));
  const Status st = p.validate();
  if (!st) s.fail(st.error().field, to_message(st.error()));
  s.done();
}

/// The table's names as text ("m_h, m_p, ...").
inline std::string parameter_names() {
  std::string names;
  for (const auto& f : kGliderParameterFields<double>)
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

/// [[events]] entry `e`: at t the plant's hydrodynamics become hydro_factor x those at t = 0, or
/// its parameter `parameter` becomes `value`. `before` (the plant just before this event) becomes
/// the plant after it, which must be valid.
inline sim::ParameterEvent read_event(Section& e, const GliderParameters<double>& plant,
                                      GliderParameters<double>& before) {
  sim::ParameterEvent ev;
  ev.t = e.number("t", 0, true);
  if (ev.t < 0) e.fail("t", "must be >= 0");
  const bool factor = e.has("hydro_factor"), one = e.has("parameter") || e.has("value");
  if (factor && one)
    e.fail(e.has("parameter") ? "parameter" : "value",
           "give either hydro_factor or parameter and value, not both");
  if (!factor && !one)
    e.fail("hydro_factor", "missing (give hydro_factor, or parameter and value)");
  const char* key = "hydro_factor";
  if (factor) {
    ev.hydro_factor = e.positive("hydro_factor", 1, true);
  } else {
    if (!e.has("parameter")) e.fail("parameter", "missing (the name of the parameter value sets)");
    const std::string name = e.text("parameter", "");
    ev.parameter = glider_parameter_index(name);
    if (!ev.sets_parameter())
      e.fail("parameter", "'" + name + "' is not one of: " + parameter_names());
    ev.value = e.number("value", 0, true);
    key = "value";
  }
  e.done();
  before = ev.applied(before, plant);
  const Status st = before.validate();
  if (!st) e.fail(key, "the plant it makes is invalid: " + to_message(st.error()));
  return ev;
}

/// One channel's algorithm: [controllers.<name>.pitch] or [controllers.<name>.buoyancy].
/// With `bounds` (the cascade's inner and buoyancy loops), a variable_gain loop may also give
/// the state-dependent bound coefficients g1_theta ... g2_m_b (disturbance_bound_model.hpp).
inline control::AlgorithmParams<double> read_algorithm(
    Section s, control::Algorithm kind, control::Discretisation disc,
    control::DisturbanceBoundModel<double>* bounds = nullptr) {
  control::AlgorithmParams<double> a;
  a.kind = kind;
  disc = s.choice("discretisation", disc);  // a loop may override its table's discretisation
  const double z_max = s.positive("z_max", std::numeric_limits<double>::infinity());
  switch (kind) {
    case control::Algorithm::stw:
      a.stw.k1 = s.positive("k1", 0, true);
      a.stw.k2 = s.positive("k2", 0, true);
      a.stw.discretisation = disc;
      a.stw.limits.z_max = z_max;
      break;
    case control::Algorithm::generalized:
      a.generalized.k1 = s.positive("k1", 0, true);
      a.generalized.k2 = s.positive("k2", 0, true);
      a.generalized.k3 = s.number("k3", 0);
      if (a.generalized.k3 < 0) s.fail("k3", "must be >= 0");
      a.generalized.discretisation = disc;
      a.generalized.limits.z_max = z_max;
      break;
    case control::Algorithm::variable_gain:
      a.variable_gain.beta = s.positive("beta", 0, true);
      a.variable_gain.epsilon = s.positive("epsilon", 0, true);
      a.variable_gain.delta = s.positive("delta", 0, true);
      a.variable_gain.k3 = s.number("k3", 0);
      a.variable_gain.bounds.g1 = s.number("g1", 0);
      a.variable_gain.bounds.g2 = s.number("g2", 0);
      a.variable_gain.discretisation = disc;
      a.variable_gain.limits.z_max = z_max;
      if (bounds) {
        bounds->g1_theta = s.number("g1_theta", 0);
        bounds->g1_omega2 = s.number("g1_omega2", 0);
        bounds->g1_m_b = s.number("g1_m_b", 0);
        bounds->g2_theta = s.number("g2_theta", 0);
        bounds->g2_omega2 = s.number("g2_omega2", 0);
        bounds->g2_m_b = s.number("g2_m_b", 0);
        const Status bs = bounds->validate();
        if (!bs) s.fail(bs.error().field, to_message(bs.error()));
      }
      break;
  }
  const Status st = a.validate();
  if (!st) s.fail(st.error().field, to_message(st.error()));
  s.done();
  return a;
}

inline control::Algorithm read_kind(Section& s) {
  if (!s.has("algorithm"))
    s.fail("algorithm",
           "missing (one of: " + sim::name_list<control::Algorithm>() + " is required)");
  return s.choice("algorithm", control::Algorithm::stw);
}

/// Actuator limits of [actuators] (used by the cascade; the paper's law runs without limits).
struct Actuators {
  double r_p1_max = 0.1, r_p1_dot_max = 0.05, w1_max = 4.0, u_b_max = 0.025;
  double m_b_min = 0.0, m_b_max = 2.0;
  double saturation_time = 5.0;  ///< [s] at a limit before the run is flagged saturated
  bool servo = false;            ///< model = "servo": the drives of aug/sim/actuators.hpp
};

/// [controllers.<name>]: the paper's single-loop law, exactly as designed (no actuator limits).
inline sim::SingleLoopSpec read_controller(Section s, const std::string& name,
                                           const GliderParameters<double>& nominal,
                                           const Section& plant) {
  sim::SingleLoopSpec c;
  c.name = name;
  const control::Algorithm kind = read_kind(s);
  const auto disc = s.choice("discretisation", control::Discretisation::explicit_euler);
  auto& pitch = c.params.pitch;
  pitch.c1 = s.positive("c1", 0, true);
  pitch.input_gain = s.choice("input_gain", control::InputGain::unnormalised);
  const bool known = s.flag("known_disturbance", false);
  pitch.known_disturbance = known;
  pitch.nominal = nominal;
  pitch.algorithm = read_algorithm(s.section("pitch"), kind, disc);
  auto& buoy = c.params.buoyancy;
  buoy.known_disturbance = known;
  buoy.algorithm = read_algorithm(s.section("buoyancy"), kind, disc);
  const Status st = c.params.validate();
  if (!st) fail_params(s, plant, st.error());
  s.done();
  return c;
}

/// [cascade.<name>]: the cascade with its outer, inner and buoyancy loops and the actuators.
inline sim::CascadeSpec read_cascade(Section s, const std::string& name,
                                     const GliderParameters<double>& nominal, const Actuators& a,
                                     const Section& plant) {
  sim::CascadeSpec c;
  c.name = name;
  const control::Algorithm kind = read_kind(s);
  const auto disc = s.choice("discretisation", control::Discretisation::explicit_euler);
  auto& p = c.params;
  p.c1 = s.positive("c1", 0, true);
  p.c_r = s.positive("c_r", 0, true);
  p.k_xi = s.positive("k_xi", p.k_xi);
  p.filter.omega_f = s.positive("filter_omega", p.filter.omega_f);
  p.filter.zeta = s.positive("filter_zeta", p.filter.zeta);
  // Command the mass within 90 % of its rail: it overshoots its filtered reference slightly
  // (a servo drive stops at its setpoint: the whole range).
  p.r_p1_max = a.servo ? a.r_p1_max : sim::kCommandRailFraction * a.r_p1_max;
  p.filter.rate_max = a.r_p1_dot_max;
  // Servo drives: the mass follows r_ref at the drive's speed and the pump its setpoint, so the
  // inner loop's w1 and the buoyancy loop's u_b are not flown and their limits do not apply.
  p.w1_max = a.servo ? std::numeric_limits<double>::infinity() : a.w1_max;
  p.saturation_time = a.saturation_time;
  p.nominal = nominal;
  p.outer = read_algorithm(s.section("outer"), kind, disc);
  p.inner = read_algorithm(s.section("inner"), kind, disc, &p.inner_bounds);
  p.buoyancy.algorithm = read_algorithm(s.section("buoyancy"), kind, disc, &p.buoyancy_bounds);
  p.buoyancy.u_b_max = a.servo ? std::numeric_limits<double>::infinity() : a.u_b_max;
  p.buoyancy.m_b_min = a.m_b_min;
  p.buoyancy.m_b_max = a.m_b_max;
  const Status st = p.validate();
  if (!st) fail_params(s, plant, st.error());
  s.done();
  return c;
}

inline sim::GlideSpec read_glide(Section& s, const GliderParameters<double>& plant) {
  sim::GlideSpec g;
  g.glide_angle = s.number("glide_angle", 0, true) * kDeg;
  g.speed = s.positive("speed", 0.3);
  const auto trim = compute_trim(plant, g.glide_angle, g.speed);
  if (!trim) {
    const Error& e = trim.error();
    std::string why = e.reason;
    if (e.has_limit && std::string(e.field) == "xi_d")
      why += "; the shallowest feasible glide angle is " + std::to_string(e.limit / kDeg) + " deg";
    s.fail(std::string(e.field) == "V_d" ? "speed" : "glide_angle", "no steady glide: " + why);
  }
  return g;
}

/// [reference] shaping keys: theta_d(t) shaped towards the trim's pitch (on by default).
inline void read_shaping(Section& s, sim::Scenario& sc) {
  sc.shape_pitch = s.flag("shaping", sc.shape_pitch);
  auto& p = sc.shaping;
  p.omega = s.positive("shaping_omega", p.omega);
  p.rate_max = s.positive("shaping_rate_max_deg", p.rate_max / kDeg) * kDeg;
  p.accel_max = s.positive("shaping_accel_max_deg", p.accel_max / kDeg) * kDeg;
  const Status st = p.validate();
  if (!st) {
    const std::string f = st.error().field;
    s.fail(f == "omega" ? "shaping_omega" : "shaping_" + f + "_deg", to_message(st.error()));
  }
}

/// Whether the trim of a glide needs the moving mass or the ballast beyond the actuators.
inline bool reachable(const GliderParameters<double>& plant, double xi, double V,
                      const Actuators& a) {
  const auto t = compute_trim(plant, xi, V);
  return t && std::abs(t.value().r_p1) <= sim::kCommandRailFraction * a.r_p1_max &&
         t.value().m_b >= a.m_b_min && t.value().m_b <= a.m_b_max;
}

/// The reachable glide angles at speed V as text ("[-60.1, -6.3] and [6.3, 60.1] deg"), and the
/// reachable angle nearest to xi (NaN if none).
inline std::string reachable_range(const GliderParameters<double>& plant, double xi, double V,
                                   const Actuators& a, double& nearest) {
  std::string text;
  nearest = std::numeric_limits<double>::quiet_NaN();
  double lo = 0;
  bool inside = false;
  const auto close = [&](double hi) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s[%.1f, %.1f]", text.empty() ? "" : " and ", lo / kDeg,
                  hi / kDeg);
    text += buf;
  };
  const double step = 0.05 * kDeg;
  for (double x = -89.5 * kDeg; x <= 89.5 * kDeg; x += step) {
    const bool ok = reachable(plant, x, V, a);
    if (ok && (!std::isfinite(nearest) || std::abs(x - xi) < std::abs(nearest - xi))) nearest = x;
    if (ok && !inside) lo = x;
    if (!ok && inside) close(x - step);
    inside = ok;
  }
  if (inside) close(89.5 * kDeg);
  return text.empty() ? "none" : text + " deg";
}

/// Refuses (or, with [reference] clip = true, clips) a glide whose trim is beyond the actuators.
inline void check_reachable(Section& s, const GliderParameters<double>& plant, sim::GlideSpec& g,
                            const Actuators& a, bool allow_clip, bool& clipped) {
  clipped = false;
  if (reachable(plant, g.glide_angle, g.speed, a)) return;
  const auto t = compute_trim(plant, g.glide_angle, g.speed).value();
  double nearest = 0;
  const std::string range = reachable_range(plant, g.glide_angle, g.speed, a, nearest);
  if (allow_clip && std::isfinite(nearest)) {
    g.glide_angle = nearest;
    clipped = true;
    return;
  }
  char why[256];
  std::snprintf(why, sizeof why,
                "beyond the actuators: the trim needs r_p1 = %.4g m (commanded rail +-%.4g m) and "
                "m_b = %.4g kg (tank %.4g..%.4g kg); reachable glide angles at %.3g m/s: ",
                t.r_p1, sim::kCommandRailFraction * a.r_p1_max, t.m_b, a.m_b_min, a.m_b_max,
                g.speed);
  s.fail("glide_angle", why + range + (allow_clip ? "" : " (or set clip = true)"));
}

/// [ocean]: the water's density in depth and time, the hull's volume, the vertical water velocity
/// (docs/scenarios.md); absent: still water of density rho, the plant exactly as without it.
inline void read_ocean(Section o, sim::Ocean& ocean, const std::string& file) {
  ocean.rho_ref = o.positive("rho", ocean.rho_ref);
  ocean.rho_surface = ocean.rho_ref;
  ocean.profile = o.choice("profile", sim::DensityProfile::constant);
  const bool thermocline = ocean.profile == sim::DensityProfile::thermocline;
  if (thermocline || o.has("d_temperature")) {
    ocean.rho_surface = o.positive("rho_surface", ocean.rho_surface);
    ocean.d_rho = o.number("d_rho", ocean.d_rho);
    ocean.z_c = o.number("z_c", ocean.z_c);
    ocean.width = o.positive("width", ocean.width);
  }
  for (const char* key : {"rho_surface", "d_rho", "z_c", "width"})
    if (!thermocline && o.has(key) && !o.has("d_temperature"))
      o.fail(key, "only with profile = \"thermocline\" (or d_temperature)");
  if (const toml::array* points = o.array_of_tables("density")) {
    if (ocean.profile != sim::DensityProfile::table)
      o.fail("density", "[[ocean.density]] points need profile = \"table\"");
    int i = 0;
    for (const auto& node : *points) {
      Section p(*node.as_table(), "ocean.density[" + std::to_string(i++) + "]", file);
      sim::DensityPoint pt;
      pt.depth = p.number("depth", 0, true);
      pt.rho = p.positive("rho", 0, true);
      p.done();
      ocean.table.push_back(pt);
    }
  }
  ocean.change_rho = o.number("change_rho", 0);
  ocean.change_start = o.number("change_start", 0);
  ocean.change_duration = o.number("change_duration", 0);
  ocean.compressibility = o.number("compressibility", 0);
  ocean.thermal_expansion = o.number("thermal_expansion", 0);
  ocean.d_temperature = o.number("d_temperature", 0);
  if (o.has("vertical_velocity")) {
    auto v = o.section("vertical_velocity");
    auto& w = ocean.vertical;
    w.amplitude = v.number("amplitude", 0, true);
    w.wavelength = v.positive("wavelength", w.wavelength);
    w.period = v.number("period", w.period);
    if (v.has("phase_deg") && v.has("seed")) v.fail("seed", "give phase_deg or seed, not both");
    w.phase = v.number("phase_deg", 0) * kDeg;
    if (v.has("seed")) {
      const double seed = v.number("seed", 0);
      if (!(seed >= 0 && seed <= 9007199254740992.0 && seed == std::floor(seed)))
        v.fail("seed", "must be a whole number >= 0");
      w.phase = sim::seeded_phase(static_cast<std::uint64_t>(seed));
    }
    v.done();
  }
  const auto seeded = [](Section& sec, double& phase) {
    if (sec.has("phase_deg") && sec.has("seed"))
      sec.fail("seed", "give phase_deg or seed, not both");
    phase = sec.number("phase_deg", 0) * kDeg;
    if (sec.has("seed")) {
      const double seed = sec.number("seed", 0);
      if (!(seed >= 0 && seed <= 9007199254740992.0 && seed == std::floor(seed)))
        sec.fail("seed", "must be a whole number >= 0");
      phase = sim::seeded_phase(static_cast<std::uint64_t>(seed));
    }
  };
  if (o.has("current")) {  // [ocean.current]: u (uniform) or [[ocean.current.profile]] points
    auto c = o.section("current");
    auto& cur = ocean.current;
    const toml::array* points = c.array_of_tables("profile");
    if (points && c.has("u"))
      c.fail("u", "give u (uniform) or [[ocean.current.profile]], not both");
    if (!points && !c.has("u")) c.fail("u", "missing (or give [[ocean.current.profile]] points)");
    cur.uniform = c.number("u", 0);
    if (points) {
      int i = 0;
      for (const auto& node : *points) {
        Section p(*node.as_table(), "ocean.current.profile[" + std::to_string(i++) + "]", file);
        sim::CurrentPoint pt;
        pt.depth = p.number("depth", 0, true);
        pt.u = p.number("u", 0, true);
        if (!cur.table.empty() && !(pt.depth > cur.table.back().depth))
          p.fail("depth", "must increase down the profile");
        p.done();
        cur.table.push_back(pt);
      }
      if (cur.table.size() < 2) c.fail("profile", "a profile needs at least 2 points");
    }
    if (const Status st = ocean.validate(); !st) {
      const std::string f = st.error().field;
      if (f.rfind("ocean.current.", 0) == 0)
        c.fail(f.rfind("ocean.current.profile", 0) == 0 ? "profile" : "u", to_message(st.error()));
    }
    c.done();
  }
  if (o.has("waves")) {  // [ocean.waves]: surface-wave orbital velocity
    auto w = o.section("waves");
    ocean.waves.amplitude = w.number("amplitude", 0, true);
    ocean.waves.period = w.positive("period", ocean.waves.period);
    seeded(w, ocean.waves.phase);
    if (const Status st = ocean.validate(); !st) {
      const std::string f = st.error().field;
      if (f.rfind("ocean.waves.", 0) == 0)
        w.fail(f.substr(f.rfind('.') + 1), to_message(st.error()));
    }
    w.done();
  }
  if (const Status st = ocean.validate(); !st) {
    const std::string field = st.error().field;  // "ocean.<key>[.<key>]"
    const std::string key = field.substr(field.rfind('.') + 1);
    if (field.rfind("ocean.vertical_velocity.", 0) == 0)
      o.section("vertical_velocity").fail(key, to_message(st.error()));
    o.fail(field.rfind("ocean.density", 0) == 0 ? "density" : key, to_message(st.error()));
  }
  o.done();
}

/// One leg of [mission]: its glide angle and speed (prefix "dive" or "climb"), with a steady glide
/// of the plant and the model within the actuators, else refused naming the key.
inline void read_leg(Section& s, const std::string& leg, double sign, double& xi, double& V,
                     const sim::Scenario& sc, const Actuators& act) {
  const std::string angle_key = leg + "_glide_angle", speed_key = leg + "_speed";
  xi = s.number(angle_key.c_str(), 0, true) * kDeg;
  if (!(xi * sign > 0))
    s.fail(angle_key, sign < 0 ? "must be < 0 (a dive)" : "must be > 0 (a climb)");
  V = s.positive(speed_key.c_str(), 0.3);
  for (const GliderParameters<double>* p : {&sc.plant, &sc.model}) {
    const auto trim = compute_trim(*p, xi, V);
    if (!trim) {
      const Error& e = trim.error();
      s.fail(std::string(e.field) == "V_d" ? speed_key : angle_key,
             std::string("no steady glide: ") + e.reason);
    }
    if (!reachable(*p, xi, V, act)) {
      double nearest = 0;
      char why[256];
      std::snprintf(why, sizeof why,
                    "infeasible leg trim: needs r_p1 = %.4g m (commanded rail +-%.4g m) and m_b = "
                    "%.4g kg (tank %.4g..%.4g kg); reachable glide angles at %.3g m/s: ",
                    trim.value().r_p1, sim::kCommandRailFraction * act.r_p1_max, trim.value().m_b,
                    act.m_b_min, act.m_b_max, V);
      s.fail(angle_key, why + reachable_range(*p, xi, V, act, nearest));
    }
  }
}

/// [mission]: the yo rule (docs/scenarios.md); bad input refused naming the key.
inline void read_mission(Section s, sim::Scenario& sc, const Actuators& act) {
  sim::MissionSpec& m = sc.mission;
  m.active = true;
  read_leg(s, "dive", -1, m.dive_glide_angle, m.dive_speed, sc, act);
  read_leg(s, "climb", +1, m.climb_glide_angle, m.climb_speed, sc, act);
  m.z_dive = s.positive("z_dive", 0, true);
  m.z_climb = s.number("z_climb", 0, true);
  if (!s.has("yos")) s.fail("yos", "missing (the number of yos, >= 1)");
  m.yos = s.whole("yos", 1, 1, 1000000);
  m.max_distance = s.positive("max_distance", m.max_distance);
  m.surface = s.flag("surface", m.surface);
  m.surface_depth = s.positive("surface_depth", m.surface_depth);
  m.transient = s.number("transient", m.transient);
  if (!(m.transient >= 0)) s.fail("transient", "must be >= 0 s");
  const std::string z_dive = Section::shortest(m.z_dive), z_climb = Section::shortest(m.z_climb);
  if (!(m.z_climb < m.z_dive))
    s.fail("z_climb", "must be shallower than z_dive = " + z_dive + " m, got " + z_climb + " m");
  if (!(m.z_climb > m.surface_depth))
    s.fail("z_climb", "must be deeper than surface_depth = " + Section::shortest(m.surface_depth) +
                          " m (else the climb surfaces before it inflects), got " + z_climb + " m");
  if (!(m.z_dive < sc.loop.envelope.sea_floor))
    s.fail("z_dive", "must be above the sea floor (envelope.sea_floor = " +
                         Section::shortest(sc.loop.envelope.sea_floor) + " m), got " + z_dive +
                         " m");
  if (!(sc.initial_depth < m.z_dive))
    s.fail("z_dive", "must be deeper than the start ([initial] depth = " +
                         Section::shortest(sc.initial_depth) + " m): the mission starts diving");
  s.done();
  sc.reference = {m.dive_glide_angle, m.dive_speed};  // the stall's speed; the first leg
}

/// [energy]: the consumers' parameters (docs/scenarios.md; defaults: typical values).
inline void read_energy(Section s, sim::EnergyModel& e) {
  e.pump_efficiency = s.number("pump_efficiency", e.pump_efficiency);
  e.valve_power = s.number("valve_power", e.valve_power);
  e.valve_rate = s.number("valve_rate", e.valve_rate);
  e.drive_efficiency = s.number("drive_efficiency", e.drive_efficiency);
  e.regeneration = s.flag("regeneration", e.regeneration);
  e.regeneration_efficiency = s.number("regeneration_efficiency", e.regeneration_efficiency);
  e.hotel_power = s.number("hotel_power", e.hotel_power);
  e.deadband = s.number("deadband", e.deadband);
  if (const Status st = e.validate(); !st) {
    const std::string f = st.error().field;
    s.fail(f.substr(f.find('.') + 1), to_message(st.error()));
  }
  s.done();
}

/// [stall] (speed_fraction, time) and [guidance] (vertical-speed guidance; off unless given).
/// [actuators] model = "servo" and its drive keys (docs/actuators.md); "ideal" refuses them.
inline void read_servo(Section& a, Actuators& act, sim::ActuatorSpec& spec,
                       const std::string& file) {
  spec.model = a.choice("model", sim::ActuatorModel::ideal);
  act.servo = spec.servo();
  static const char* const servo_keys[] = {"mass_deadband", "mass_backlash", "pump_rate",
                                           "pump_table", "pump_deadband"};
  if (!act.servo) {
    for (const char* k : servo_keys)
      if (a.has(k)) a.fail(k, "needs model = \"servo\" (the ideal actuators have no drive)");
    return;
  }
  spec.r_p1_max = act.r_p1_max;
  spec.mass_speed = act.r_p1_dot_max;  // the drive's constant speed
  spec.mass_deadband = a.number("mass_deadband", spec.mass_deadband);
  spec.mass_backlash = a.number("mass_backlash", spec.mass_backlash);
  spec.pump_deadband = a.number("pump_deadband", spec.pump_deadband);
  spec.m_b_min = act.m_b_min;
  spec.m_b_max = act.m_b_max;
  if (a.has("pump_rate") && a.has("pump_table"))
    a.fail("pump_table", "give either pump_rate or [[actuators.pump_table]], not both");
  if (a.has("pump_rate")) spec.pump_rates = {{0.0, a.positive("pump_rate", 32)}};
  if (const toml::array* t = a.array_of_tables("pump_table")) {
    spec.pump_rates.clear();
    int i = 0;
    for (const auto& node : *t) {
      Section p(*node.as_table(), "actuators.pump_table[" + std::to_string(i++) + "]", file);
      sim::PumpRatePoint pt;
      pt.depth = p.number("depth", 0, true);
      pt.rate = p.number("rate", 0, true);
      p.done();
      spec.pump_rates.push_back(pt);
    }
  }
  if (const Status st = spec.validate(); !st) {
    std::string key = st.error().field;  // "actuators.<key>[.<key>]"
    key = key.substr(key.find('.') + 1);
    if (key.rfind("pump_rate.", 0) == 0) key = a.has("pump_table") ? "pump_table" : "pump_rate";
    a.fail(key, to_message(st.error()));
  }
}

inline void read_stall_and_guidance(Section& top, sim::Scenario& sc, const Actuators& act) {
  {
    auto st = top.section("stall");
    sc.stall_speed_fraction = st.positive("speed_fraction", sc.stall_speed_fraction);
    if (!(sc.stall_speed_fraction < 1)) st.fail("speed_fraction", "must be in (0, 1)");
    sc.stall_time = st.positive("time", sc.stall_time);
    st.done();
  }
  if (!top.has("guidance")) return;
  auto g = top.section("guidance");
  auto& p = sc.guidance;
  if (sc.mission.active) {  // each leg's command is its trim's depth rate (run.hpp LegGuided)
    if (g.has("vertical_speed"))
      g.fail("vertical_speed",
             "not with [mission]: each leg holds its own trim's depth rate (V sin|xi|)");
    p.z_dot_command = sc.mission.dive_speed * std::sin(-sc.mission.dive_glide_angle);
  } else {
    const double v = g.positive("vertical_speed", 0, true);
    p.z_dot_command = sc.reference.glide_angle < 0 ? v : -v;  // down positive: a dive sinks
  }
  p.k_p = g.number("k_p", p.k_p);
  p.k_i = g.number("k_i", p.k_i);
  p.tau = g.number("tau", p.tau);
  p.delta_max = g.positive("delta_max", p.delta_max);
  p.m_b_min = act.m_b_min;
  p.m_b_max = act.m_b_max;
  if (const Status st = p.validate(); !st) {
    const std::string f = st.error().field;
    g.fail(f == "m_b_max" ? "delta_max" : f, to_message(st.error()));
  }
  g.done();
  sc.guided = true;
}

}  // namespace detail

/// The TOML of a scenario file; ScenarioError for a file the reader refuses before parsing (a
/// directory, a device, over 1 MB, nested too deep for the parser) or malformed TOML.
inline toml::table parse_scenario_toml(const std::string& file) {
  try {
    return toml::parse(read_scenario_text(file), file);
  } catch (const ScenarioInputError& e) {
    throw ScenarioError(e.what());
  } catch (const toml::parse_error& e) {
    throw ScenarioError(file + ": line " + std::to_string(e.source().begin.line) +
                        ": malformed TOML: " + std::string(e.description()));
  }
}

/// Reads and checks a scenario file. The scenario's name is the file's stem.
inline sim::Scenario read_scenario_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  toml::table root = parse_scenario_toml(file);
  detail::Section top(root, "", file);
  sim::Scenario sc;
  sc.name = path.stem().string();
  sc.description = top.text("description", "");
  sc.thin = static_cast<int>(top.whole("thin", 1, 1, 1000000));
  auto& loop = sc.loop;
  loop.duration = top.positive("duration", 60.0);
  loop.sample_time = top.positive("sample_time", 1e-3);
  // The cascade's outer (pitch, buoyancy) sample time: a whole multiple of sample_time; absent:
  // 0, the sample time (also when --sample-time changes it).
  if (top.has("outer_sample_time")) sc.outer_sample_time = top.positive("outer_sample_time", 0);
  if (const Result<int> n = sim::outer_decimation(sc); !n)
    top.fail("outer_sample_time", "must be a whole multiple >= 1 of sample_time (" +
                                      detail::Section::shortest(loop.sample_time) + " s), got " +
                                      detail::Section::shortest(sc.outer_sample_time) + " s");
  loop.mode = top.choice("mode", sim::Mode::sampled);
  sc.integrator = top.choice("integrator", sim::Integrator::rk4);
  // At most kMaxRk4Substeps: more takes hours per run; a finer control needs a lower sample_time.
  loop.rk4_substeps = int(top.whole("rk4_substeps", 1, 1, kMaxRk4Substeps));

  {
    auto p = top.section("plant");
    detail::read_parameters(p, sc.plant);
    sc.model = sc.plant;  // [model]: what it does not say is the plant's
    auto m = top.section("model");
    detail::read_parameters(m, sc.model);
  }
  // The run starts in the plant's trim; the references are the model's (docs/scenarios.md).
  auto initial_keys = top.section("initial");
  auto reference_keys = top.section("reference");
  sc.initial = detail::read_glide(initial_keys, sc.plant);
  sc.initial_depth = initial_keys.number("depth", 0);
  if (sc.initial_depth < 0) initial_keys.fail("depth", "must be >= 0 (below the sea surface)");
  // Beyond the deepest ocean the depth is no glider's, and g z (the pump's work) overflows.
  if (sc.initial_depth > 11000)
    initial_keys.fail("depth", "must be <= 11000 m (the deepest ocean)");
  const bool mission = top.has("mission");  // its legs are the references
  if (mission) {
    for (const char* key : {"glide_angle", "speed", "clip"})
      if (reference_keys.has(key))
        reference_keys.fail(key,
                            "with [mission] the legs are the references ([reference] "
                            "holds only the shaping keys)");
  } else {
    sc.reference = detail::read_glide(reference_keys, sc.model);
  }
  detail::read_shaping(reference_keys, sc);
  const bool clip = !mission && reference_keys.flag("clip", false);
  {
    // [sensors]: seed, estimator, and one table per measured quantity (docs/scenarios.md).
    auto ss = top.section("sensors");
    auto& set = loop.sensors;
    const double seed = ss.number("seed", 1);
    if (!(seed >= 0 && seed <= 9007199254740992.0 && seed == std::floor(seed)))
      ss.fail("seed", "must be a whole number >= 0");
    set.seed = static_cast<std::uint64_t>(seed);
    sc.estimator = ss.choice("estimator", sim::Estimator::none);
    for (int i : sim::SensorSet::quantities) {
      const char* name = state::name(i);
      if (!ss.has(name)) continue;
      auto q = ss.section(name);
      sim::SensorModel& m = set.by_state[std::size_t(i)];
      m.present = true;
      m.sigma = q.number("sigma", 0);
      m.bias = q.number("bias", 0);
      m.quantum = q.number("quantum", 0);
      const double delay = q.number("delay", 0);
      if (!(delay >= 0 && delay <= sim::SensorModel::max_delay && delay == std::floor(delay)))
        q.fail("delay", "must be a whole number of samples, 0..64");
      m.delay = int(delay);
      if (const Status st = m.validate(); !st) q.fail(st.error().field, to_message(st.error()));
      q.done();
    }
    ss.done();
  }
  {
    auto d = top.section("disturbance");
    loop.disturbance.a1 = d.number("a1", 0);
    loop.disturbance.a2 = d.number("a2", 0);
    loop.disturbance.omega = d.number("omega", loop.disturbance.omega);
    d.done();
  }
  detail::read_ocean(top.section("ocean"), loop.ocean, file);
  loop.ocean.waves.g = sc.plant.g;  // the waves' dispersion relation
  if (const toml::array* events = top.array_of_tables("events")) {
    int i = 0;
    GliderParameters<double> plant_now = sc.plant;  // the plant as the events leave it
    for (const auto& node : *events) {
      detail::Section e(*node.as_table(), "events[" + std::to_string(i++) + "]", file);
      loop.events.push_back(detail::read_event(e, sc.plant, plant_now));
    }
  }
  {
    auto e = top.section("envelope");
    loop.envelope.v1_min = e.number("v1_min", loop.envelope.v1_min);
    loop.envelope.alpha_max =
        e.positive("alpha_max_deg", loop.envelope.alpha_max / detail::kDeg) * detail::kDeg;
    loop.envelope.r_p1_max = e.positive("r_p1_max", loop.envelope.r_p1_max);
    loop.envelope.sea_floor = e.positive("sea_floor", loop.envelope.sea_floor);
    e.done();
  }
  detail::Actuators act;
  {
    auto a = top.section("actuators");
    act.r_p1_max = a.positive("r_p1_max", act.r_p1_max);
    act.r_p1_dot_max = a.positive("r_p1_dot_max", act.r_p1_dot_max);
    act.w1_max = a.positive("w1_max", act.w1_max);
    act.u_b_max = a.positive("u_b_max", act.u_b_max);
    act.m_b_min = a.number("m_b_min", act.m_b_min);
    act.m_b_max = a.positive("m_b_max", act.m_b_max);
    act.saturation_time = a.positive("saturation_time", act.saturation_time);
    if (!(act.m_b_min < act.m_b_max)) a.fail("m_b_max", "must exceed m_b_min");
    detail::read_servo(a, act, loop.actuators, file);
    a.done();
  }
  bool initial_clipped = false;
  detail::check_reachable(initial_keys, sc.plant, sc.initial, act, false, initial_clipped);
  if (!mission)
    detail::check_reachable(reference_keys, sc.model, sc.reference, act, clip,
                            sc.reference_clipped);
  if (!(sc.initial_depth < loop.envelope.sea_floor))
    initial_keys.fail("depth", "must be above the sea floor (envelope.sea_floor)");
  if (mission) {
    detail::read_mission(top.section("mission"), sc, act);
  }
  detail::read_energy(top.section("energy"), sc.energy);
  initial_keys.done();
  reference_keys.done();
  sc.structure = top.choice("structure", sim::Structure::cascade);
  detail::read_stall_and_guidance(top, sc, act);
  {
    auto c = top.section("cvode");
    sc.cvode.method = c.choice("method", sim::CvodeMethod::bdf);
    sc.cvode.rtol = c.positive("rtol", sc.cvode.rtol);
    sc.cvode.atol = c.positive("atol", sc.cvode.atol);
    sc.cvode.max_steps =
        c.whole("max_steps", sc.cvode.max_steps, 1, std::numeric_limits<long>::max());
    sc.cvode.max_step = c.number("max_step", sc.cvode.max_step);
    sc.cvode.iteration = c.choice("iteration", sc.cvode.iteration);
    sc.cvode.max_order = int(c.whole("max_order", sc.cvode.max_order, 0, 12));
    sc.cvode.jacobian_reuse = int(c.whole("jacobian_reuse", sc.cvode.jacobian_reuse, 0, 1000000));
    sc.cvode.initial_step = c.number("initial_step", sc.cvode.initial_step);
    const Status st = sim::validate(sc.cvode);
    if (!st) c.fail(st.error().field, to_message(st.error()));
    c.done();
  }
  // Only the tables of the structure that flies are required; both may be present.
  static const toml::table no_table;
  const toml::table* plant_table = root["plant"].as_table();
  const toml::table* model_table = root["model"].as_table();
  const detail::Section plant_keys(plant_table ? *plant_table : no_table, "plant", file);
  const detail::Section model_keys(model_table ? *model_table : no_table, "model", file,
                                   plant_keys);
  const auto read_named = [&](const char* table, auto read_one) {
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
  };
  const bool has_single_loops = read_named("controllers", [&](detail::Section s, const auto& n) {
    sc.single_loops.push_back(detail::read_controller(std::move(s), n, sc.model, model_keys));
  });
  const bool has_cascades = read_named("cascade", [&](detail::Section s, const auto& n) {
    sc.cascades.push_back(detail::read_cascade(std::move(s), n, sc.model, act, model_keys));
  });
  if (sc.structure == sim::Structure::paper && !has_single_loops)
    top.fail("controllers", "structure = \"paper\" needs [controllers.<name>] tables");
  if (sc.structure == sim::Structure::cascade && !has_cascades)
    top.fail("cascade", "structure = \"cascade\" needs [cascade.<name>] tables");
  if (act.servo && sc.structure != sim::Structure::cascade)
    top.section("actuators")
        .fail("model",
              "\"servo\" needs structure = \"cascade\" (the paper's law commands no position)");
  if (act.servo && loop.mode != sim::Mode::sampled)
    top.section("actuators")
        .fail("model", "\"servo\" needs the sampled mode (drives act per sample)");
  const Status st = loop.validate();
  if (!st) top.fail(st.error().field, to_message(st.error()));
  if (loop.mode == sim::Mode::continuous && sc.guided)
    top.fail("mode", "[guidance] needs the sampled mode (it runs once per control sample)");
  if (loop.mode == sim::Mode::continuous &&
      (!loop.sensors.exact() || sc.estimator != sim::Estimator::none))
    top.fail("mode",
             "sensors and estimators need the sampled mode (a continuous controller has "
             "no samples)");
  // aug_mc's and aug_tune's sections (apps/uncertainty.hpp, docs/monte_carlo.md): a file that
  // has them runs here as its nominal scenario.
  for (const char* k : {"uncertainty", "success", "tune"})
    (void)top.table(k);
  top.done();
  return sc;
}

}  // namespace aug::apps
