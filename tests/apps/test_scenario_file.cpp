// SPDX-License-Identifier: MIT
#include "../../apps/scenario_file.hpp"

#include <unistd.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/sanitizer.hpp"
#include "../support/scratch.hpp"
#include "run_scenario.hpp"

namespace {
// A temporary path of this process, removed with its scratch folder when the process exits.
std::filesystem::path unique_temp(const std::string& name) {
  return aug::test::scratch_path(name);
}
}  // namespace

namespace {

namespace fs = std::filesystem;
using aug::apps::read_scenario_file;
using aug::apps::ScenarioError;
using aug::sim::RunStatus;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

const fs::path kScenarios = fs::path(AUG_SOURCE_DIR) / "data" / "scenarios";
const fs::path kFixtures = fs::path(AUG_SOURCE_DIR) / "tests" / "apps" / "scenario_fixtures";

std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kScenarios))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Completed: ok, or off target (a run cut short before its pitch settles ends off target).
bool completed(RunStatus s) {
  return s == RunStatus::ok || s == RunStatus::off_target;
}

// What aug_sim does for one (scenario, controller) pair: sim::run, the rows kept.
aug::sim::RunResult run(aug::sim::Scenario sc, const std::string& name,
                        aug::sim::Integrator integrator, aug::sim::Structure structure,
                        std::vector<aug::sim::TraceRow>& rows) {
  sc.integrator = integrator;
  sc.structure = structure;
  rows.clear();
  return aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) { rows.push_back(r); })
      .result;
}

// The message of the ScenarioError that reading `fixture` throws ("" if it does not throw).
std::string error_of(const std::string& fixture) {
  try {
    read_scenario_file(kFixtures / fixture);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

TEST_CASE("scenario files: every shipped scenario parses and runs", "[apps][scenario]") {
  const auto files = shipped_scenarios();
  std::set<std::string> names;
  for (const auto& f : files)
    names.insert(f.stem().string());
  CHECK(names.count("nominal") == 1);
  CHECK(names.count("disturbance") == 1);
  CHECK(names.count("parameter_variation") == 1);

  for (const auto& file : files) {
    INFO(file.string());
    aug::sim::Scenario sc;
    REQUIRE_NOTHROW(sc = read_scenario_file(file));
    CHECK(sc.name == file.stem().string());
    CHECK_FALSE(sc.description.empty());
    REQUIRE_FALSE((sc.single_loops.empty() && sc.cascades.empty()));
    sc.loop.duration = 0.2;
    REQUIRE(sc.loop.validate().ok());
    const auto integrators = {aug::sim::Integrator::rk4, aug::sim::Integrator::cvode};
    // The structure that flies (the cascade): completes 0.2 s past its first outer cycle (a
    // shaped reference starts at the initial pitch: the outer law acts from its second sample).
    for (const auto& spec : sc.cascades) {
      INFO("cascade " << spec.name);
      aug::sim::Scenario one = sc;
      const double To = aug::sim::outer_sample_time(sc, &spec);
      const double duration = To > sc.loop.sample_time ? To + 0.2 : 0.2;
      one.loop.duration = duration;
      const long expected = std::lround(duration / sc.loop.sample_time) + 1;
      for (auto integ : integrators) {
        std::vector<aug::sim::TraceRow> rows;
        const auto res = run(one, spec.name, integ, aug::sim::Structure::cascade, rows);
        INFO("reason: " << res.reason);
        CHECK(completed(res.status));
        CHECK(res.samples == expected);
        CHECK(rows.back().t == Approx(duration).margin(1e-9));
        // It flew: the pitch started moving towards the climb reference (a held glide holds),
        // or the mass moved (the LQI at 1 ms first nudges it forward, pitching down).
        if (sc.reference.glide_angle > sc.initial.glide_angle)
          CHECK((rows.back().x[aug::state::omega2] > 0 ||
                 std::abs(rows.back().x[aug::state::r_p1] - rows.front().x[aug::state::r_p1]) >
                     1e-6));
      }
    }
    if (sc.structure == aug::sim::Structure::cascade) CHECK_FALSE(sc.cascades.empty());
    // The paper's single loop: may hit the moving-mass rail within 0.2 s, but never fails to
    // integrate, and the trace ends at the reported time.
    for (const auto& spec : sc.single_loops) {
      INFO("paper controller " << spec.name);
      for (auto integ : integrators) {
        std::vector<aug::sim::TraceRow> rows;
        const auto res = run(sc, spec.name, integ, aug::sim::Structure::paper, rows);
        INFO("reason: " << res.reason);
        CHECK(res.status != RunStatus::solver);
        CHECK(res.samples == long(rows.size()));
        CHECK(rows.back().t == res.t_end);
        CHECK(res.t_end > 0.1);
        if (completed(res.status)) CHECK(res.samples == std::lround(0.2 / sc.loop.sample_time) + 1);
      }
    }
  }
}

TEST_CASE("scenario runs: a refusal of the runner reaches the apps as its message",
          "[apps][scenario]") {
  auto sc = read_scenario_file(kScenarios / "nominal.toml");
  const auto none = [](const aug::sim::TraceRow&) {};
  CHECK_THROWS_WITH(aug::apps::run_scenario(sc, "no_such", none), "no controller 'no_such'");
  sc.cascades.front().outer_sample_time = 1.5 * sc.loop.sample_time;
  CHECK_THROWS_WITH(
      aug::apps::run_scenario(sc, sc.cascades.front().name, none),
      Catch::StartsWith("cascade." + sc.cascades.front().name + ".outer_sample_time = "));
}

TEST_CASE("scenario files: the shipped files say what the paper says", "[apps][scenario]") {
  const auto nominal = read_scenario_file(kScenarios / "nominal.toml");
  CHECK(nominal.initial.glide_angle == Approx(-25 * kDeg));
  CHECK(nominal.initial.speed == 0.3);
  CHECK(nominal.reference.glide_angle == Approx(25 * kDeg));
  CHECK(nominal.loop.sample_time == 0.001);
  CHECK(nominal.loop.duration == 60.0);
  CHECK(nominal.loop.mode == aug::sim::Mode::sampled);
  CHECK(nominal.integrator == aug::sim::Integrator::rk4);
  CHECK(nominal.loop.envelope.alpha_max == Approx(20 * kDeg));
  CHECK(nominal.loop.events.empty());
  CHECK(nominal.loop.disturbance.a1 == 0.0);
  REQUIRE(nominal.single_loops.size() >= 2);
  const auto vg = std::find_if(nominal.single_loops.begin(), nominal.single_loops.end(),
                               [](const auto& c) { return c.name == "vgstw"; });
  REQUIRE(vg != nominal.single_loops.end());
  CHECK(vg->params.pitch.c1 == 1.4);
  CHECK(vg->params.pitch.algorithm.kind == aug::control::Algorithm::generalized);
  CHECK(vg->params.pitch.algorithm.generalized.k1 == 9.0);
  CHECK(vg->params.pitch.algorithm.generalized.k2 == 0.2);
  CHECK(vg->params.pitch.algorithm.generalized.k3 == 0.01);
  CHECK(vg->params.buoyancy.algorithm.generalized.k2 == 0.008);

  const auto dist = read_scenario_file(kScenarios / "disturbance.toml");
  CHECK(dist.loop.disturbance.a1 == 5.0);
  CHECK(dist.loop.disturbance.a2 == 0.1);
  CHECK(dist.loop.disturbance.omega == Approx(kPi));

  const auto pv = read_scenario_file(kScenarios / "parameter_variation.toml");
  REQUIRE(pv.loop.events.size() == 1);
  CHECK(pv.loop.events[0].t == 30.0);
  CHECK(pv.loop.events[0].hydro_factor == 1.3);
}

TEST_CASE("scenario files: the minimal fixture is valid", "[apps][scenario]") {
  // Every malformed fixture is this file with one thing broken, so each error below is that one.
  const auto sc = read_scenario_file(kFixtures / "minimal.toml");
  CHECK(sc.name == "minimal");
  CHECK(sc.loop.duration == 0.2);
  REQUIRE(sc.single_loops.size() == 1);
  CHECK(sc.single_loops[0].params.pitch.algorithm.stw.k1 == 9.0);
}

TEST_CASE("scenario files: each kind of error names the file, the key and the problem",
          "[apps][scenario]") {
  struct Case {
    const char* fixture;
    const char* message;  // everything after "<file>: "
  };
  const Case cases[] = {
      {"unknown_key.toml", "key 'durration' (line 3): unknown key"},
      {"unknown_nested_key.toml", "key 'controllers.stw.pitch.kk1' (line 16): unknown key"},
      {"wrong_type.toml", "key 'sample_time' (line 3): expected a number, got a string"},
      {"negative_sample_time.toml", "key 'sample_time' (line 3): must be > 0, got -0.001"},
      {"negative_gain.toml", "key 'controllers.stw.pitch.k1' (line 14): must be > 0, got -1"},
      {"negative_hydro_factor.toml",
       "key 'events[0].hydro_factor' (line 7): must be > 0, got -1.3"},
      {"unknown_enum.toml", "key 'integrator' (line 3): 'euler' is not one of: rk4, cvode"},
      {"missing_c1.toml", "key 'controllers.stw.c1': missing (a number is required)"},
  };
  for (const Case& c : cases) {
    const std::string file = (kFixtures / c.fixture).string();
    const std::string msg = error_of(c.fixture);
    INFO(msg);
    CHECK(starts_with(msg, file + ": " + c.message));
  }
}

TEST_CASE("scenario files: syntax errors give the line", "[apps][scenario]") {
  const std::string file = (kFixtures / "syntax_error.toml").string();
  const std::string msg = error_of("syntax_error.toml");
  INFO(msg);
  CHECK(starts_with(msg, file + ": line 3: malformed TOML: "));

  const std::string missing = (kFixtures / "no_such_file.toml").string();
  std::string what;
  try {
    read_scenario_file(missing);
  } catch (const std::exception& e) {
    what = e.what();
  }
  INFO(what);
  CHECK(starts_with(what, missing + ": "));
}

TEST_CASE("scenario files: an infeasible glide angle names the shallowest feasible one",
          "[apps][scenario]") {
  const std::string file = (kFixtures / "infeasible_glide.toml").string();
  const std::string msg = error_of("infeasible_glide.toml");
  INFO(msg);
  CHECK(starts_with(msg, file + ": key 'reference.glide_angle' (line 8): no steady glide: "));
  // Default polar: the shallowest climb is atan of the positive root, 6.31 deg (aug_trim says the
  // same for dives, -6.31 deg).
  CHECK(msg.find("the shallowest feasible glide angle is 6.31") != std::string::npos);
  CHECK(msg.find(" deg") != std::string::npos);
}

namespace {
// nominal.toml with its reference glide angle replaced and `extra` added to [reference].
fs::path nominal_with_reference(double glide_angle_deg, const std::string& extra) {
  std::ifstream in(kScenarios / "nominal.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("[reference]");
  REQUIRE(at != std::string::npos);
  const auto key = text.find("glide_angle", at);
  const auto eol = text.find('\n', key);
  text.replace(key, eol - key, "glide_angle = " + std::to_string(glide_angle_deg) + "\n" + extra);
  const fs::path p = unique_temp("aug_test_reach.toml");
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("scenario files: a reference beyond the rail is refused with the reachable range",
          "[apps][scenario][authority]") {
  // +65 deg needs r_p1 = -0.1045 m: beyond the 0.09 m the cascade commands on a 0.1 m rail.
  std::string msg;
  try {
    read_scenario_file(nominal_with_reference(65, ""));
  } catch (const ScenarioError& e) {
    msg = e.what();
  }
  INFO(msg);
  CHECK(msg.find("key 'reference.glide_angle'") != std::string::npos);
  CHECK(msg.find("beyond the actuators") != std::string::npos);
  CHECK(msg.find("reachable glide angles at 0.3 m/s: [-61.") != std::string::npos);
  // Asked to clip: the nearest reachable glide angle is flown, and the scenario says so.
  const auto sc = read_scenario_file(nominal_with_reference(65, "clip = true"));
  CHECK(sc.reference_clipped);
  CHECK(sc.reference.glide_angle / kDeg == Approx(61.6).margin(0.1));
  CHECK_FALSE(read_scenario_file(kScenarios / "nominal.toml").reference_clipped);
}

TEST_CASE("closed loop: an actuator held at its limit is saturated only when the pitch misses",
          "[apps][scenario][authority]") {
  // A +-40 deg reversal keeps the mass command at the rail for longer than saturation_time
  // (from t = 7.3 s; never in the shipped manoeuvre); the pitch settles at 13.1 s.
  auto sc = read_scenario_file(nominal_with_reference(-40, ""));
  sc.initial.glide_angle = 40 * kDeg;
  sc.loop.duration = 30;
  std::vector<aug::sim::TraceRow> rows;
  // Over 30 s the pitch arrives (0.005 deg): time at the rail is no fault, the metric keeps it.
  const auto arrived = aug::apps::run_scenario(sc, "stw", [](const aug::sim::TraceRow&) {});
  CHECK(arrived.result.status == RunStatus::ok);
  CHECK(arrived.metrics.saturated_time == Approx(7.3).margin(0.1));
  // Cut at 10 s, before the pitch settles: out of authority, with the time and the miss.
  sc.loop.duration = 10;
  const auto res = run(sc, "stw", aug::sim::Integrator::rk4, aug::sim::Structure::cascade, rows);
  CHECK(res.status == RunStatus::saturated);
  CHECK_THAT(std::string(res.reason), Catch::Contains("flagged at t=7.") &&
                                          Catch::Contains("off target: the pitch never settled"));
  const auto first = std::find_if(rows.begin(), rows.end(),
                                  [](const aug::sim::TraceRow& r) { return r.saturated == 1; });
  REQUIRE(first != rows.end());
  for (auto it = rows.begin(); it != first; ++it)
    CHECK(std::abs(it->x[aug::state::r_p1]) <= 0.1);  // flagged before the end stop
  auto nominal = read_scenario_file(kScenarios / "nominal.toml");
  nominal.loop.duration = 20;
  CHECK(run(nominal, "stw", aug::sim::Integrator::rk4, aug::sim::Structure::cascade, rows).status ==
        RunStatus::ok);
}

namespace {
using aug::GliderParameters;
using aug::kGliderParameterFields;

// minimal.toml with `extra` appended (new tables: [plant], [model], [[events]]), as a file.
fs::path minimal_with(const std::string& extra, const std::string& name = "aug_test_params") {
  std::ifstream in(kFixtures / "minimal.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path p = unique_temp(name + ".toml");
  std::ofstream(p) << text << "\n" << extra;
  return p;
}

std::string error_reading(const fs::path& p) {
  try {
    read_scenario_file(p);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

bool same(const GliderParameters<double>& a, const GliderParameters<double>& b) {
  for (const auto& f : kGliderParameterFields<double>)
    if (f.of(a) != f.of(b)) return false;
  return true;
}

std::string number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  const std::string s = os.str();
  return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
}

std::vector<aug::sim::TraceRow> fly_paper(const aug::sim::Scenario& sc) {
  std::vector<aug::sim::TraceRow> rows;
  const auto res = run(sc, "stw", aug::sim::Integrator::rk4, aug::sim::Structure::paper, rows);
  REQUIRE(completed(res.status));
  return rows;
}
}  // namespace

TEST_CASE("scenario files: [plant] and [model] accept every parameter by its field name",
          "[apps][scenario][parameters]") {
  const GliderParameters<double> graver;
  for (const auto& f : kGliderParameterFields<double>) {
    INFO(f.name);
    const double d = f.of(graver);
    const double v = d + 0.01 * (std::abs(d) + 1);  // a small valid change of each
    const std::string line = std::string(f.name) + " = " + number(v) + "\n";
    // In [plant]: the simulated glider, and the model follows it.
    auto sc = read_scenario_file(minimal_with("[plant]\n" + line));
    CHECK(f.of(sc.plant) == v);
    CHECK(same(sc.model, sc.plant));
    CHECK(same(sc.single_loops[0].params.pitch.nominal, sc.plant));
    // In [model]: only the controllers' copy; the plant stays Graver's.
    sc = read_scenario_file(minimal_with("[model]\n" + line));
    CHECK(f.of(sc.model) == v);
    CHECK(same(sc.plant, graver));
    CHECK(same(sc.single_loops[0].params.pitch.nominal, sc.model));
  }
  // Unknown keys are still refused, in either table.
  for (const char* table : {"plant", "model"}) {
    const std::string msg =
        error_reading(minimal_with("[" + std::string(table) + "]\nK_d0 = 1.0\n"));
    INFO(msg);
    CHECK(msg.find("key '" + std::string(table) + ".K_d0' (line 21): unknown key") !=
          std::string::npos);
  }
  // A bad value names the key the user wrote.
  std::string msg = error_reading(minimal_with("[model]\nK_D0 = -1.0\n"));
  INFO(msg);
  CHECK(msg.find("key 'model.K_D0' (line 21): K_D0 = -1: drag must be >= 0") != std::string::npos);
  msg = error_reading(minimal_with("[plant]\nm_h = 0.0\n"));
  CHECK(msg.find("key 'plant.m_h' (line 21): m_h = 0: must be finite and > 0") !=
        std::string::npos);
}

TEST_CASE("scenario files: a controller's model error is named where the parameter was written",
          "[apps][scenario][parameters]") {
  // The pitch law needs r_p3 > 0 in its model; r_p3 = 0 is a valid plant.
  std::string msg = error_reading(minimal_with("[model]\nr_p3 = 0.0\n"));
  INFO(msg);
  CHECK(msg.find("key 'model.r_p3' (line 21): r_p3 = 0: must be > 0") != std::string::npos);
  msg = error_reading(minimal_with("[plant]\nr_p3 = 0.0\n"));
  INFO(msg);
  CHECK(msg.find("key 'plant.r_p3' (line 21): r_p3 = 0: must be > 0") != std::string::npos);
  // The plant without the mass offset, flown by a controller whose model has it: accepted.
  const auto sc = read_scenario_file(minimal_with("[plant]\nr_p3 = 0.0\n[model]\nr_p3 = 0.05\n"));
  CHECK(sc.plant.r_p3 == 0.0);
  CHECK(sc.single_loops[0].params.pitch.nominal.r_p3 == 0.05);
}

TEST_CASE("scenario files: a model apart from the plant flies differently",
          "[apps][scenario][parameters]") {
  const double K_D0 = 1.3 * 2.15;
  // The plant's drag 30 % up; the controller knows it (equal) or does not ([model] nominal).
  const auto equal = read_scenario_file(minimal_with("[plant]\nK_D0 = " + number(K_D0) + "\n"));
  const auto apart = read_scenario_file(
      minimal_with("[plant]\nK_D0 = " + number(K_D0) + "\n[model]\nK_D0 = 2.15\n"));
  CHECK(apart.plant.hydro.K_D0 == K_D0);
  CHECK(apart.model.hydro.K_D0 == 2.15);
  CHECK(same(apart.single_loops[0].params.pitch.nominal, apart.model));
  CHECK(same(equal.single_loops[0].params.pitch.nominal, equal.plant));
  const auto a = fly_paper(equal), b = fly_paper(apart);
  REQUIRE(a.size() == b.size());
  // Both start in the plant's trim (the vehicle flies steadily at t = 0) ...
  const auto x0 = aug::compute_trim(apart.plant, -25 * kDeg, 0.3).value().state();
  CHECK((a[0].x - x0).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((b[0].x - x0).cwiseAbs().maxCoeff() < 1e-15);
  // ... and aim at the trim their model computes.
  CHECK(a[0].theta_target == aug::compute_trim(equal.plant, 25 * kDeg, 0.3).value().theta);
  CHECK(b[0].theta_target == aug::compute_trim(apart.model, 25 * kDeg, 0.3).value().theta);
  CHECK(b[0].theta_target != a[0].theta_target);
  CHECK((a.back().x - b.back().x).cwiseAbs().maxCoeff() > 1e-6);

  // Writing the plant's values into [model] changes nothing.
  const auto base = read_scenario_file(kFixtures / "minimal.toml");
  const auto explicit_model =
      read_scenario_file(minimal_with("[model]\nK_D0 = 2.15\nr_p3 = 0.05\n"));
  const auto c = fly_paper(base), d = fly_paper(explicit_model);
  REQUIRE(c.size() == d.size());
  for (std::size_t k = 0; k < c.size(); ++k)
    REQUIRE(c[k].x == d[k].x);
}

TEST_CASE("scenario files: an event sets one plant parameter at its time",
          "[apps][scenario][events]") {
  const auto base = read_scenario_file(kFixtures / "minimal.toml");
  const auto sc = read_scenario_file(
      minimal_with("[[events]]\nt = 0.1\nparameter = \"K_D0\"\nvalue = 2.795\n"));
  REQUIRE(sc.loop.events.size() == 1);
  const auto& ev = sc.loop.events[0];
  CHECK(ev.t == 0.1);
  CHECK(ev.sets_parameter());
  CHECK(std::string(kGliderParameterFields<double>[ev.parameter].name) == "K_D0");
  CHECK(ev.value == 2.795);
  CHECK(same(sc.plant, base.plant));  // the plant at t = 0, and the model, are unchanged
  CHECK(same(sc.model, base.model));
  const auto a = fly_paper(base), b = fly_paper(sc);
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() == 201);
  for (std::size_t k = 0; k <= 100; ++k) {
    INFO("k = " << k);
    REQUIRE(a[k].x == b[k].x);
  }
  CHECK(a[101].x != b[101].x);
  CHECK((a.back().x - b.back().x).cwiseAbs().maxCoeff() > 1e-9);
  // A hydro_factor event still reads as before.
  const auto f = read_scenario_file(minimal_with("[[events]]\nt = 0.1\nhydro_factor = 1.3\n"));
  REQUIRE(f.loop.events.size() == 1);
  CHECK_FALSE(f.loop.events[0].sets_parameter());
  CHECK(f.loop.events[0].hydro_factor == 1.3);
}

TEST_CASE("scenario files: a bad event is refused naming its key", "[apps][scenario][events]") {
  struct Case {
    const char* event;    // the [[events]] entry's keys after t = 0.1
    const char* message;  // expected in the error
  };
  const Case cases[] = {
      {"parameter = \"K_X\"\nvalue = 1.0\n",
       "key 'events[0].parameter' (line 22): 'K_X' is not one of: m_h, m_p, m_df, m_f1, m_f3, J2, "
       "r_p3, g, r_b, K_L0, K_L, K_D0, K_D, K_M0, K_M, K_q1, K_q2"},
      {"parameter = \"K_L\"\nvalue = -1.0\n",
       "key 'events[0].value' (line 23): the plant it makes is invalid: K_L = -1: lift slope must "
       "be > 0"},
      {"parameter = \"m_p\"\nvalue = nan\n", "key 'events[0].value' (line 23): must be finite"},
      {"parameter = \"K_D0\"\n", "key 'events[0].value': missing (a number is required)"},
      {"value = 2.0\n", "key 'events[0].parameter': missing"},
      {"parameter = 3\nvalue = 2.0\n",
       "key 'events[0].parameter' (line 22): expected a string, got an integer"},
      {"hydro_factor = 1.3\nparameter = \"K_D0\"\nvalue = 2.0\n",
       "key 'events[0].parameter' (line 23): give either hydro_factor or parameter and value, not "
       "both"},
      {"", "key 'events[0].hydro_factor': missing (give hydro_factor, or parameter and value)"},
      {"parameter = \"K_D0\"\nvalue = 2.0\nfactor = 1.0\n",
       "key 'events[0].factor' (line 24): unknown key"},
  };
  for (const Case& c : cases) {
    const std::string msg =
        error_reading(minimal_with(std::string("[[events]]\nt = 0.1\n") + c.event));
    INFO(msg);
    CHECK(msg.find(c.message) != std::string::npos);
  }
  // Each event acts on the plant the earlier ones left: the second makes it invalid.
  const std::string msg =
      error_reading(minimal_with("[[events]]\nt = 0.1\nparameter = \"m_df\"\nvalue = 51.0\n"
                                 "[[events]]\nt = 0.15\nparameter = \"m_f1\"\nvalue = -1.0\n"));
  INFO(msg);
  CHECK(msg.find("key 'events[1].value' (line 27): the plant it makes is invalid: m_f1 = -1") !=
        std::string::npos);
}

TEST_CASE(
    "model mismatch: 20 seeded plants, every hydrodynamic coefficient +-30 % and the added "
    "masses +-20 % in the plant only, fly the shipped manoeuvres",
    "[apps][scenario][robustness]") {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> hydro(0.7, 1.3), added(0.8, 1.2);
  const char* files[] = {"nominal.toml", "disturbance.toml", "parameter_variation.toml"};
  double worst_sse = 0;
  int saturated = 0;
  for (int draw = 0; draw < 20; ++draw) {
    auto sc = read_scenario_file(kScenarios / files[draw % 3]);
    auto& h = sc.plant.hydro;
    for (double* c : {&h.K_L0, &h.K_L, &h.K_D0, &h.K_D, &h.K_M0, &h.K_M, &h.K_q1, &h.K_q2})
      *c *= hydro(rng);
    sc.plant.m_f1 *= added(rng);
    sc.plant.m_f3 *= added(rng);
    REQUIRE(sc.plant.validate().ok());
    for (const auto& name : sc.controller_names()) {
      INFO("draw " << draw << " " << files[draw % 3] << " " << name);
      std::vector<aug::sim::TraceRow> rows;
      const auto out = aug::apps::run_scenario(sc, name, [](const aug::sim::TraceRow&) {});
      INFO("status: " << out.result.reason);
      // Completed: ok, or saturated (the mass command sat at the rail during the transient).
      CHECK((out.result.status == RunStatus::ok || out.result.status == RunStatus::saturated));
      saturated += out.result.status == RunStatus::saturated;
      CHECK(out.metrics.theta_sse <= 0.1 * kDeg);
      worst_sse = std::max(worst_sse, out.metrics.theta_sse);
    }
  }
  WARN("worst pitch sse over the 20 mismatched plants: "
       << worst_sse / kDeg << " deg; " << saturated << " of 40 runs flagged saturated");
}

TEST_CASE("sensors and the EKF in the loop: datasheet noise, v1 and v3 not measured",
          "[apps][scenario][estimation]") {
  auto sc = read_scenario_file(kScenarios / "estimator_in_loop.toml");
  REQUIRE(sc.estimator == aug::sim::Estimator::ekf);
  REQUIRE_FALSE(sc.loop.sensors.by_state[aug::state::v1].present);
  for (const auto& name : sc.controller_names()) {
    INFO(name);
    double worst = 0;
    std::vector<double> theta;
    const auto out = aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) {
      if (r.t >= 10)
        worst = std::max(worst, std::hypot(r.x[aug::state::v1] - r.x_seen[aug::state::v1],
                                           r.x[aug::state::v3] - r.x_seen[aug::state::v3]));
      theta.push_back(r.x_seen[aug::state::theta]);
    });
    if (name == "pilot") {
      // The operators' law at its 4 s cycle has not settled in the file's 60 s: flagged.
      CHECK(out.result.status == RunStatus::off_target);
    } else {
      CHECK(out.result.status == RunStatus::ok);
      CHECK(out.metrics.theta_sse <= 0.1 * kDeg);
      CHECK(std::isfinite(out.metrics.mass_travel_rate));
    }
    CHECK(worst <= 0.01);  // EKF speed error after 10 s [m/s]
    // The same seed gives the same run, bit for bit.
    std::size_t k = 0;
    bool same = true;
    aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) {
      same = same && k < theta.size() && r.x_seen[aug::state::theta] == theta[k++];
    });
    CHECK(same);
  }
}

TEST_CASE("no shipped scenario flies above the sea surface", "[apps][scenario][surface]") {
  for (const auto& file : shipped_scenarios()) {
    auto sc = read_scenario_file(file);
    // Under the sanitizers the first minute of each (support/sanitizer.hpp).
    if (aug::test::kSanitized) sc.loop.duration = std::min(sc.loop.duration, 60.0);
    for (const auto& name : sc.controller_names()) {
      INFO(file.filename().string() << " " << name);
      double z_min = 1e9;
      const auto out = aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) {
        z_min = std::min(z_min, r.x[aug::state::z]);
      });
      CHECK(std::string(out.result.reason).find("surfaced") == std::string::npos);
      CHECK(z_min >= 0);
    }
  }
  // Started at the surface, the climb reaches it: the status says so.
  auto sc = read_scenario_file(kScenarios / "nominal.toml");
  sc.initial_depth = 0;
  const auto out = aug::apps::run_scenario(sc, "stw", [](const aug::sim::TraceRow&) {});
  CHECK(out.result.status == RunStatus::envelope);
  CHECK(std::string(out.result.reason).find("surfaced: z = ") ==
        0 + std::string("envelope: ").size());
}

namespace {
// The minimal fixture with `top` as its first top-level lines.
fs::path minimal_with_top(const std::string& top) {
  std::ifstream in(kFixtures / "minimal.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path p = unique_temp("aug_test_outer_sample_time.toml");
  std::ofstream(p) << top << "\n" << text;
  return p;
}
}  // namespace

TEST_CASE("scenario files: outer_sample_time is a whole multiple of sample_time",
          "[apps][scenario][multirate]") {
  const auto absent = read_scenario_file(kFixtures / "minimal.toml");
  CHECK(aug::sim::outer_decimation(absent).value() == 1);
  const auto sc = read_scenario_file(minimal_with_top("outer_sample_time = 0.25"));
  CHECK(aug::sim::outer_decimation(sc).value() == 250);
  for (const char* bad : {"outer_sample_time = 0.0015", "outer_sample_time = 0.0005",
                          "sample_time = 0.003\nouter_sample_time = 0.25"}) {
    const auto p = minimal_with_top(bad);
    const std::string msg = error_reading(p);
    INFO(msg);
    CHECK(starts_with(msg, p.string() + ": key 'outer_sample_time' (line "));
    CHECK(msg.find("whole multiple") != std::string::npos);
  }
  CHECK(starts_with(error_reading(minimal_with_top("outer_sample_time = -1")),
                    minimal_with_top("outer_sample_time = -1").string() +
                        ": key 'outer_sample_time' (line 1): must be > 0"));
}

TEST_CASE("closed loop: the 4 Hz autopilot design flies the three scenarios",
          "[apps][scenario][multirate]") {
  // RK4, 60 s, outer loops at 0.25 s and the mass loop at 1 ms: every cascade of the three
  // *_4hz files completes, pitch sse <= 0.05 deg, but the pilot law: with a Slocum's gains it
  // needs ~117 s on this hull and ends the 60 s off target (never a plain ok).
  for (const char* stem : {"nominal_4hz", "disturbance_4hz", "parameter_variation_4hz"}) {
    const auto file = kScenarios / (std::string(stem) + ".toml");
    const auto sc = read_scenario_file(file);
    CHECK(sc.outer_sample_time == 0.25);
    REQUIRE(aug::sim::outer_decimation(sc).value() == 250);
    for (const auto& spec : sc.cascades) {
      INFO(file.stem().string() << " " << spec.name);
      auto s = sc;
      s.integrator = aug::sim::Integrator::rk4;
      s.structure = aug::sim::Structure::cascade;
      const auto out = aug::apps::run_scenario(s, spec.name, [](const aug::sim::TraceRow&) {});
      INFO("reason: " << out.result.reason);
      if (spec.name == "pilot") {
        CHECK(out.result.status == RunStatus::off_target);
        continue;
      }
      CHECK(out.result.status == RunStatus::ok);
      CHECK(out.metrics.theta_sse <= 0.05 * kDeg);
    }
  }
}

namespace {
// nominal.toml with its [cvode] `key` line (initial_step by default) replaced by `lines`.
fs::path nominal_with_cvode(const std::string& lines, const char* key = "initial_step") {
  std::ifstream in(kScenarios / "nominal.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(std::string(key) + " =", text.find("[cvode]"));
  REQUIRE(at != std::string::npos);
  text.replace(at, text.find('\n', at) - at, lines);
  const fs::path p = unique_temp("aug_test_cvode.toml");
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("scenario files: the [cvode] settings are read and checked, naming the key",
          "[apps][scenario][cvode]") {
  const auto sc = read_scenario_file(kScenarios / "nominal.toml");
  CHECK(sc.cvode.method == aug::sim::CvodeMethod::adams);
  CHECK(sc.cvode.iteration == aug::sim::CvodeIteration::fixed_point);
  CHECK(sc.cvode.initial_step == 1e-4);
  const auto set = read_scenario_file(
      nominal_with_cvode("initial_step = 2e-4\nmax_order = 3\njacobian_reuse = 50"));
  CHECK(set.cvode.initial_step == 2e-4);
  CHECK(set.cvode.max_order == 3);
  CHECK(set.cvode.jacobian_reuse == 50);
  const struct {
    const char* lines;
    const char* key;
  } bad[] = {{"initial_step = -1", "cvode.initial_step"},
             {"max_order = 13", "cvode.max_order"},
             {"jacobian_reuse = -2", "cvode.jacobian_reuse"},
             {"iteration = \"picard\"", "cvode.iteration"}};
  for (const auto& b : bad) {
    std::string msg;
    try {
      const bool it = std::string(b.key) == "cvode.iteration";
      read_scenario_file(nominal_with_cvode(b.lines, it ? "iteration" : "initial_step"));
    } catch (const ScenarioError& e) {
      msg = e.what();
    }
    INFO(b.lines << " -> " << msg);
    CHECK(msg.find(std::string("key '") + b.key + "'") != std::string::npos);
  }
}

TEST_CASE("scenario files: thin is the file's trace thinning, a whole number 1..1e6, else 10 Hz",
          "[apps][scenario]") {
  // Absent: 0, one row per kRecordInterval of simulated time.
  const aug::sim::Scenario minimal = read_scenario_file(kFixtures / "minimal.toml");
  CHECK(minimal.thin == 0);
  CHECK(aug::sim::recording_thin(1e-3, minimal.thin) == 100);
  CHECK(aug::sim::recording_thin(0.25, minimal.thin) == 1);
  CHECK(aug::sim::recording_thin(0.04, minimal.thin) == 3);
  CHECK(aug::sim::recording_thin(1e-9, minimal.thin) == 1000000);
  CHECK(aug::sim::recording_thin(1e-3, 7) == 7);
  CHECK(read_scenario_file(minimal_with_top("thin = 100")).thin == 100);
  CHECK(read_scenario_file(minimal_with_top("thin = 1")).thin == 1);
  for (const char* bad : {"thin = 0", "thin = 2.5", "thin = 2000000", "thin = \"x\""}) {
    const auto p = minimal_with_top(bad);
    const std::string msg = error_reading(p);
    INFO(msg);
    CHECK(starts_with(msg, p.string() + ": key 'thin' (line 1)"));
  }
}
