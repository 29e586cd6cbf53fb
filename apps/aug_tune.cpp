// SPDX-License-Identifier: MIT
// aug_tune: automatic gain tuning of one cascade controller with NLopt (BOBYQA or Sbplx,
// derivative-free, bounded), over a training set of Monte Carlo draws of the file's
// [uncertainty] and/or scenario files; evaluated on held-out draws. docs/monte_carlo.md "aug_tune".
#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "aug/version.hpp"
#include "cli_parse.hpp"
#include "csv_writer.hpp"
#include "mc_runner.hpp"
#include "parallel_for.hpp"
#include "scenario_file.hpp"
#include "signal_cleanup.hpp"

namespace fs = std::filesystem;
using namespace aug;

namespace {

constexpr int kExitCouldNotRun = 1;

/// One tuned gain: its key in [cascade.<name>] ("c1", "outer.k1", ...), bounds and scale.
struct Gain {
  std::string key;
  double lo = 0, hi = 0, start = 0;
  bool log = false;
  double to_x(double g) const { return log ? std::log(g) : g; }
  double from_x(double x) const { return log ? std::exp(x) : x; }
};

/// The cost's weights ([tune.weights]); each term is a mean over the training runs.
struct Weights {
  double iae_theta = 1.0;    ///< per rad s of pitch IAE
  double settling = 0.1;     ///< per s of pitch settling (a run that never settles: duration)
  double mass_travel = 1.0;  ///< per m/min of moving-mass travel (steady window)
  double ballast = 1.0;      ///< per kg/min of ballast pumped (steady window)
  double chattering = 1e-3;  ///< per m/s^2 of w1 total variation
  double failure = 10.0;     ///< per run that is not a success ([success])
};

constexpr int kTerms = 6;
const char* const kTermNames[kTerms] = {"iae_theta", "settling",   "mass_travel",
                                        "ballast",   "chattering", "failure"};

struct TuneSpec {
  std::string controller;
  nlopt::algorithm algorithm = nlopt::LN_BOBYQA;
  std::string algorithm_name = "bobyqa";
  int max_evaluations = 60;
  long training_draws = 8, holdout_draws = 50;
  std::uint64_t training_seed = 1, holdout_seed = 2;
  bool include_nominal = false;
  std::vector<fs::path> scenarios;  ///< further training scenarios (the same controller name)
  std::vector<Gain> gains;
  Weights weights{};
};

/// Where gain `key` lives in the cascade's parameters (nullptr: no such gain): the reader's rows
/// of [cascade.<name>] and its loops (apps/scenario/keys.hpp) that are gains.
double* gain_of(control::CascadeParams<double>& p, const std::string& key) {
  namespace keys = apps::scenario;
  for (const auto& k : keys::kCascadeKeys)
    if (k.gain && key == k.key) return &k.of(p);
  const auto dot = key.find('.');
  if (dot == std::string::npos) return nullptr;
  const std::string loop = key.substr(0, dot), k = key.substr(dot + 1);
  for (const auto& l : keys::kCascadeLoops) {
    if (loop != l.key) continue;
    return keys::algorithm_gain(l.of(p), k, true);
  }
  return nullptr;
}

control::CascadeParams<double>& cascade_of(sim::Scenario& sc, const std::string& name) {
  for (auto& c : sc.cascades)
    if (c.name == name) return c.params;
  throw std::invalid_argument("no [cascade." + name + "] in scenario " + sc.name);
}

TuneSpec read_tune(const fs::path& path, sim::Scenario& sc, const std::string& controller) {
  const std::string file = path.string();
  const toml::table root = toml::parse(apps::read_scenario_text(file), file);
  apps::Section top(root, "", file);
  if (!top.has("tune")) top.fail("tune", "missing: aug_tune needs a [tune] section");
  auto t = top.section("tune");
  TuneSpec s;
  if (!t.has("controller") && controller.empty())
    t.fail("controller", "missing (the [cascade.<name>] to tune)");
  s.controller = t.text("controller", "");
  if (!controller.empty()) s.controller = controller;  // --controller
  if (sc.structure != sim::Structure::cascade) top.fail("structure", "aug_tune tunes the cascade");
  bool found = false;
  for (const auto& c : sc.cascades)
    found |= c.name == s.controller;
  if (!found) t.fail("controller", "no [cascade." + s.controller + "] in the file");
  s.algorithm_name = t.text("algorithm", "bobyqa");
  if (s.algorithm_name == "sbplx")
    s.algorithm = nlopt::LN_SBPLX;
  else if (s.algorithm_name != "bobyqa")
    t.fail("algorithm", "'" + s.algorithm_name + "' is not one of: bobyqa, sbplx");
  s.max_evaluations = int(t.whole("max_evaluations", s.max_evaluations, 1, 100000));
  s.training_draws = t.whole("training_draws", s.training_draws, 0, 1000000);
  s.training_seed = std::uint64_t(t.whole("training_seed", 1, 0, 1L << 52));
  s.holdout_draws = t.whole("holdout_draws", s.holdout_draws, 0, 1000000);
  s.holdout_seed = std::uint64_t(t.whole("holdout_seed", 2, 0, 1L << 52));
  if (t.has("holdout_seed") || t.has("training_seed"))
    if (s.holdout_draws > 0 && s.training_draws > 0 && s.holdout_seed == s.training_seed)
      t.fail("holdout_seed", "must differ from training_seed (held-out draws)");
  s.include_nominal = t.flag("include_nominal", s.include_nominal);
  if (const toml::array* a = t.array_of_tables("scenarios")) {  // [[tune.scenarios]] file = ..
    int i = 0;
    for (const auto& node : *a) {
      apps::Section e(*node.as_table(), "tune.scenarios[" + std::to_string(i++) + "]", file);
      fs::path p = e.text("file", "");
      if (p.empty()) e.fail("file", "missing (a scenario file, relative to this one)");
      if (p.is_relative()) p = path.parent_path() / p;
      if (!fs::exists(p)) e.fail("file", "no file " + p.string());
      e.done();
      s.scenarios.push_back(p);
    }
  }
  {
    auto w = t.section("weights");
    s.weights.iae_theta = w.number("iae_theta", s.weights.iae_theta);
    s.weights.settling = w.number("settling", s.weights.settling);
    s.weights.mass_travel = w.number("mass_travel", s.weights.mass_travel);
    s.weights.ballast = w.number("ballast", s.weights.ballast);
    s.weights.chattering = w.number("chattering", s.weights.chattering);
    s.weights.failure = w.number("failure", s.weights.failure);
    for (const char* k : kTermNames)
      if (w.has(k) && w.number(k, 0) < 0) w.fail(k, "must be >= 0");
    w.done();
  }
  control::CascadeParams<double>& params = cascade_of(sc, s.controller);
  auto g = t.section("gains");
  std::vector<std::string> keys;
  if (const toml::table* gt = root["tune"]["gains"].as_table())
    for (auto&& [k, v] : *gt)
      keys.emplace_back(k.str());
  if (keys.empty()) t.fail("gains", "missing: name at least one gain, e.g. outer.k1 = {...}");
  const auto read_gain = [&](apps::Section& parent, const std::string& key,
                             const std::string& full) {
    double* p = gain_of(params, full);
    if (!p)
      parent.fail(key, "not a gain of [cascade." + s.controller +
                           "] (c1, c_r, k_xi, filter_omega, outer./inner./buoyancy. + k1, k2, k3 "
                           "or beta, epsilon, delta by the algorithm)");
    auto b = parent.section(key.c_str());
    Gain gn;
    gn.key = full;
    gn.start = *p;
    gn.lo = b.positive("lo", 0, true);
    gn.hi = b.positive("hi", 0, true);
    gn.log = b.flag("log", false);
    if (!(gn.lo < gn.hi)) b.fail("hi", "must be > lo (" + b.shortest(gn.lo) + ")");
    if (gn.start < gn.lo)
      b.fail("lo", "excludes the start value " + b.shortest(gn.start) + " (the file's gain)");
    if (gn.start > gn.hi)
      b.fail("hi", "excludes the start value " + b.shortest(gn.start) + " (the file's gain)");
    b.done();
    s.gains.push_back(gn);
  };
  for (const auto& key : keys) {
    const toml::table* sub = root["tune"]["gains"][key].as_table();
    if (sub && !sub->contains("lo") && !sub->contains("hi") &&
        (key == "outer" || key == "inner" || key == "buoyancy")) {
      auto loop = g.section(key.c_str());  // outer.k1 = {...}: the loop's table of gains
      for (auto&& [k, v] : *sub)
        read_gain(loop, std::string(k.str()), key + "." + std::string(k.str()));
      loop.done();
    } else {
      read_gain(g, key, key);
    }
  }
  g.done();
  t.done();
  return s;
}

/// One training or held-out run: a scenario and (optionally) a draw of its [uncertainty].
struct Case {
  const sim::Scenario* scenario;
  const apps::UncertaintySpec* spec;
  apps::Draw draw;
};

struct Evaluation {
  double cost = 0, terms[kTerms] = {};
  long runs = 0, successes = 0;
};

/// The cost of gains `g` (in TuneSpec::gains order) over `cases`, on `jobs` threads; the runs'
/// order of summation is fixed, so the cost does not depend on the number of threads.
Evaluation evaluate(const TuneSpec& t, const std::vector<double>& g, const std::vector<Case>& cases,
                    unsigned jobs) {
  std::vector<apps::DrawResult> results(cases.size());
  apps::parallel_for(0, cases.size(), jobs, [&](std::size_t i) {
    sim::Scenario sc = *cases[i].scenario;
    control::CascadeParams<double>& p = cascade_of(sc, t.controller);
    for (std::size_t k = 0; k < t.gains.size(); ++k)
      *gain_of(p, t.gains[k].key) = g[k];
    results[i] = apps::run_draw(sc, *cases[i].spec, cases[i].draw, t.controller,
                                [](const sim::TraceRow&) {});
  });
  Evaluation e;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const apps::DrawResult& r = results[i];
    const sim::Metrics& m = r.metrics;
    const auto finite = [](double v, double fallback) { return std::isfinite(v) ? v : fallback; };
    const double duration = cases[i].scenario->loop.duration;
    const double v[kTerms] = {
        finite(m.iae_theta, 0),          finite(m.theta_settling_time, duration),
        finite(m.mass_travel_rate, 0),   finite(m.ballast_pumped_rate, 0),
        finite(m.w1_total_variation, 0), r.success ? 0.0 : 1.0};
    for (int k = 0; k < kTerms; ++k)
      e.terms[k] += v[k] / double(cases.size());
    e.successes += r.success;
  }
  e.runs = long(cases.size());
  const double w[kTerms] = {t.weights.iae_theta, t.weights.settling,   t.weights.mass_travel,
                            t.weights.ballast,   t.weights.chattering, t.weights.failure};
  for (int k = 0; k < kTerms; ++k)
    e.cost += w[k] * e.terms[k];
  return e;
}

/// The file with the tuned gains in [cascade.<controller>] (and without [tune]), as TOML that
/// aug_sim reads unchanged.
std::string tuned_file(const fs::path& path, const TuneSpec& t, const std::vector<double>& g,
                       const std::string& note) {
  toml::table root = toml::parse(apps::read_scenario_text(path.string()), path.string());
  toml::table& c = *root["cascade"][t.controller].as_table();
  for (std::size_t k = 0; k < t.gains.size(); ++k) {
    const std::string& key = t.gains[k].key;
    const auto dot = key.find('.');
    if (dot == std::string::npos)
      c.insert_or_assign(key, g[k]);
    else
      c[key.substr(0, dot)].as_table()->insert_or_assign(key.substr(dot + 1), g[k]);
  }
  root.erase("tune");
  const std::string d = root["description"].value_or(std::string());
  root.insert_or_assign("description", d + " [" + note + "]");
  std::ostringstream os;
  os << "# Written by aug_tune from " << path.filename().string() << " (" << note
     << "); docs/monte_carlo.md.\n"
     << root << "\n";
  return os.str();
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Tunes one cascade controller's gains ([tune], docs/monte_carlo.md) with NLopt.\n"
      "Writes DIR/<scenario>_tuned.toml (aug_sim runs it), DIR/tune_report.md, "
      "DIR/tune_convergence.csv.\nExit 0 when it ran, 1 when it could not run, 2 on usage "
      "errors."};
  std::string scenario, out_dir = "out/tune", algorithm, controller;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::optional<int> max_evaluations;
  std::optional<double> duration;
  app.add_option("--scenario", scenario, "PATH to a .toml file with [tune]")->required();
  app.add_option("--out", out_dir, "output folder DIR")->capture_default_str();
  app.add_option("--jobs", jobs, "threads over the training runs")->check(CLI::Range(1, 256));
  app.add_option("--controller", controller,
                 "the [cascade.<name>] to tune (default: [tune] controller)");
  app.add_option("--algorithm", algorithm, "bobyqa or sbplx (default: the file's)")
      ->check(CLI::IsMember({"bobyqa", "sbplx"}));
  app.add_option("--max-evaluations", max_evaluations, "cost evaluations (default: the file's)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--duration", duration, "simulated time of every run [s] (default: the file's)");
  app.set_version_flag("--version", AUG_VERSION_STRING);
  if (const auto rc = apps::parse_command_line(app, argc, argv)) return *rc;
  apps::remove_temporaries_on_signal();

  const fs::path path = scenario;
  sim::Scenario nominal;
  apps::UncertaintySpec spec;
  TuneSpec t;
  std::vector<sim::Scenario> extra;
  try {
    if (!fs::exists(path)) throw std::invalid_argument("--scenario: no file '" + scenario + "'");
    nominal = apps::read_scenario_file(path);
    spec = apps::read_uncertainty(path);
    t = read_tune(path, nominal, controller);
    if (duration) nominal.loop.duration = *duration;
    if (const Status st = nominal.loop.validate(); !st)
      throw std::invalid_argument("--duration: " + to_message(st.error()));
    if (!algorithm.empty()) {
      t.algorithm_name = algorithm;
      t.algorithm = algorithm == "sbplx" ? nlopt::LN_SBPLX : nlopt::LN_BOBYQA;
    }
    if (max_evaluations) t.max_evaluations = *max_evaluations;
    if (t.algorithm == nlopt::LN_BOBYQA && t.gains.size() < 2)
      throw std::invalid_argument(path.string() +
                                  ": key 'tune.algorithm': bobyqa needs at least 2 gains in "
                                  "[tune.gains] (use sbplx for one)");
    for (const auto& p : t.scenarios) {
      extra.push_back(apps::read_scenario_file(p));
      if (duration) extra.back().loop.duration = *duration;
      (void)cascade_of(extra.back(), t.controller);
    }
    apps::check_output_dir(out_dir);
  } catch (const toml::parse_error& e) {
    std::cerr << "aug_tune: " << path.string() << ": malformed TOML: " << e.description() << "\n";
    return apps::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "aug_tune: " << e.what() << "\n";
    return apps::kExitUsage;
  }
  try {
    apps::UncertaintySpec none{};  // the extra scenarios fly as they are, judged as the file says
    none.success = spec.success;
    std::vector<Case> training, holdout;
    for (long k = 0; k < t.training_draws; ++k)
      training.push_back({&nominal, &spec, apps::draw(spec, t.training_seed, std::uint64_t(k))});
    if (t.include_nominal || (t.training_draws == 0 && extra.empty()))
      training.push_back({&nominal, &none, apps::draw(none, 0, 0)});
    for (const auto& sc : extra)
      training.push_back({&sc, &none, apps::draw(none, 0, 0)});
    for (long k = 0; k < t.holdout_draws; ++k)
      holdout.push_back({&nominal, &spec, apps::draw(spec, t.holdout_seed, std::uint64_t(k))});

    const std::size_t n = t.gains.size();
    std::vector<double> start(n), x(n), lo(n), hi(n), step(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Gain& g = t.gains[k];
      start[k] = g.start;
      x[k] = g.to_x(g.start);
      lo[k] = g.to_x(g.lo);
      hi[k] = g.to_x(g.hi);
      step[k] = std::min((hi[k] - lo[k]) / 4, std::max(x[k] - lo[k], hi[k] - x[k]) / 2);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const Evaluation before = evaluate(t, start, training, unsigned(jobs));
    std::string convergence = "evaluation,cost,best";
    for (const auto& g : t.gains)
      convergence += "," + g.key;
    convergence += "\n";
    double best = INFINITY;
    int evaluations = 0;
    struct Ctx {
      const TuneSpec* t;
      const std::vector<Case>* cases;
      unsigned jobs;
      double* best;
      int* evaluations;
      std::string* convergence;
    } ctx{&t, &training, unsigned(jobs), &best, &evaluations, &convergence};
    nlopt::opt opt(t.algorithm, unsigned(n));
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_initial_step(step);
    opt.set_maxeval(t.max_evaluations);
    opt.set_xtol_rel(1e-4);
    opt.set_min_objective(
        [](const std::vector<double>& xs, std::vector<double>&, void* data) {
          Ctx& c = *static_cast<Ctx*>(data);
          std::vector<double> g(xs.size());
          for (std::size_t k = 0; k < xs.size(); ++k)
            g[k] = c.t->gains[k].from_x(xs[k]);
          const double cost = evaluate(*c.t, g, *c.cases, c.jobs).cost;
          *c.best = std::min(*c.best, cost);
          *c.convergence += std::to_string(++*c.evaluations) + ",";
          apps::append_number(*c.convergence, cost);
          *c.convergence += ",";
          apps::append_number(*c.convergence, *c.best);
          for (double v : g) {
            *c.convergence += ",";
            apps::append_number(*c.convergence, v);
          }
          *c.convergence += "\n";
          return cost;
        },
        &ctx);
    double f = 0;
    std::string stop;
    try {
      const nlopt::result r = opt.optimize(x, f);
      stop = r == nlopt::MAXEVAL_REACHED ? "max_evaluations reached" : "converged (xtol)";
    } catch (const std::exception& e) {
      stop = std::string("stopped: ") + e.what();  // x holds the best point NLopt saw
    }
    std::vector<double> tuned(n);
    for (std::size_t k = 0; k < n; ++k)
      tuned[k] = t.gains[k].from_x(x[k]);
    Evaluation after = evaluate(t, tuned, training, unsigned(jobs));
    if (after.cost > before.cost) {  // never hand back worse gains than the file's
      tuned = start;
      after = before;
      stop += "; no better point: the file's gains kept";
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Evaluation hold_before, hold_after;
    if (!holdout.empty()) {
      hold_before = evaluate(t, start, holdout, unsigned(jobs));
      hold_after = evaluate(t, tuned, holdout, unsigned(jobs));
    }
    const std::string stem = nominal.name + "_tuned";
    const std::string note = "controller " + t.controller + " tuned by aug_tune, " +
                             t.algorithm_name + ", " + std::to_string(evaluations) + " evaluations";
    apps::write_text_atomically(fs::path(out_dir) / (stem + ".toml"),
                                tuned_file(path, t, tuned, note));
    apps::write_text_atomically(fs::path(out_dir) / "tune_convergence.csv", convergence);
    std::string md = "# aug_tune: " + nominal.name + ", controller " + t.controller + "\n\n";
    md += "Algorithm " + t.algorithm_name + ", " + std::to_string(evaluations) +
          " cost evaluations (" + stop + "), " + fmt(wall) + " s wall on " + std::to_string(jobs) +
          " threads. Training: " + std::to_string(training.size()) + " runs (" +
          std::to_string(t.training_draws) + " draws, seed " + std::to_string(t.training_seed) +
          "); held out: " + std::to_string(holdout.size()) + " draws, seed " +
          std::to_string(t.holdout_seed) + ".\n\n";
    md += "| gain | lo | hi | log | file | tuned |\n|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < n; ++k)
      md += "| " + t.gains[k].key + " | " + fmt(t.gains[k].lo) + " | " + fmt(t.gains[k].hi) +
            " | " + (t.gains[k].log ? "yes" : "no") + " | " + fmt(start[k]) + " | " +
            fmt(tuned[k]) + " |\n";
    const double w[kTerms] = {t.weights.iae_theta, t.weights.settling,   t.weights.mass_travel,
                              t.weights.ballast,   t.weights.chattering, t.weights.failure};
    md +=
        "\n| cost term (mean per run) | weight | training, file | training, tuned | held out, "
        "file | held out, tuned |\n|---|---|---|---|---|---|\n";
    for (int k = 0; k < kTerms; ++k)
      md += std::string("| ") + kTermNames[k] + " | " + fmt(w[k]) + " | " + fmt(before.terms[k]) +
            " | " + fmt(after.terms[k]) + " | " + fmt(hold_before.terms[k]) + " | " +
            fmt(hold_after.terms[k]) + " |\n";
    const auto change = [](double a, double b) { return fmt(100 * (b - a) / a) + " %"; };
    md += "| **cost** | | " + fmt(before.cost) + " | " + fmt(after.cost) + " (" +
          change(before.cost, after.cost) + ") | " + fmt(hold_before.cost) + " | " +
          fmt(hold_after.cost) + " (" + change(hold_before.cost, hold_after.cost) + ") |\n";
    md += "| **success rate** | | " + std::to_string(before.successes) + "/" +
          std::to_string(before.runs) + " | " + std::to_string(after.successes) + "/" +
          std::to_string(after.runs) + " | " + std::to_string(hold_before.successes) + "/" +
          std::to_string(hold_before.runs) + " | " + std::to_string(hold_after.successes) + "/" +
          std::to_string(hold_after.runs) + " |\n";
    apps::write_text_atomically(fs::path(out_dir) / "tune_report.md", md);
    std::printf("%s\naug_tune: %s/%s.toml, tune_report.md, tune_convergence.csv\n", md.c_str(),
                out_dir.c_str(), stem.c_str());
  } catch (const std::exception& e) {
    std::cerr << "aug_tune: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  return 0;
}
