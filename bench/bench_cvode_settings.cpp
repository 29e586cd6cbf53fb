// SPDX-License-Identifier: MIT
// The CVODE settings sweep of docs/benchmarks.md: the 60 s nominal scenario (cascade STW,
// sampled, Ts = 1 ms) with each CVODE setting against the RK4 run of the same scenario: time
// (median of interleaved repetitions), the ratio to RK4, and the agreement with RK4 (largest
// |theta| and |r_p1| difference over the trace, the pitch settling time).
// Usage: aug_bench_cvode_settings [repetitions (default 3)]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "aug/scenario/run.hpp"
#include "scenario_file.hpp"

namespace {

using aug::sim::CvodeMethod;
using aug::sim::Integrator;

struct Setting {
  const char* name;
  CvodeMethod method;
  double rtol, atol;
  int max_order, jacobian_reuse;
  bool fixed_point = false;
  double initial_step = 0;
  bool no_reinit = false;
};

struct Flown {
  double seconds = 0;
  std::vector<double> theta, r_p1;
  double settling = 0;
  bool ok = false;
};

Flown fly(const aug::sim::Scenario& sc) {
  Flown f;
  f.theta.reserve(60002);
  f.r_p1.reserve(60002);
  const auto t0 = std::chrono::steady_clock::now();
  const auto out =
      aug::value_or_throw(aug::sim::run(sc, sc.cascades[0].name, [&](const aug::sim::TraceRow& r) {
        f.theta.push_back(r.x[aug::state::theta]);
        f.r_p1.push_back(r.x[aug::state::r_p1]);
      }));
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f.settling = out.metrics.theta_settling_time;
  f.ok = out.result.status == aug::sim::RunStatus::ok;
  return f;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const auto base =
      aug::apps::read_scenario_file(std::string(AUG_SOURCE_SCENARIO_DIR) + "/nominal.toml");
  const Setting settings[] = {
      {"bdf, newton, rtol 1e-8 (before)", CvodeMethod::bdf, 1e-8, 1e-10, 0, 0},
      {"bdf, newton, rtol 1e-8, jacobian_reuse 1000", CvodeMethod::bdf, 1e-8, 1e-10, 0, 1000},
      {"bdf, newton, rtol 1e-6, jacobian_reuse 1000", CvodeMethod::bdf, 1e-6, 1e-8, 0, 1000},
      {"bdf, newton, rtol 1e-8, max_order 2", CvodeMethod::bdf, 1e-8, 1e-10, 2, 0},
      {"bdf, fixed_point, rtol 1e-8", CvodeMethod::bdf, 1e-8, 1e-10, 0, 0, true},
      {"adams, newton, rtol 1e-8", CvodeMethod::adams, 1e-8, 1e-10, 0, 0},
      {"adams, newton, rtol 1e-8, jacobian_reuse 1000", CvodeMethod::adams, 1e-8, 1e-10, 0, 1000},
      {"adams, fixed_point, rtol 1e-8", CvodeMethod::adams, 1e-8, 1e-10, 0, 0, true},
      {"adams, fixed_point, rtol 1e-6", CvodeMethod::adams, 1e-6, 1e-8, 0, 0, true},
      {"adams, fixed_point, rtol 1e-7", CvodeMethod::adams, 1e-7, 1e-9, 0, 0, true},
      {"adams, fixed_point, rtol 1e-8, initial_step 1e-4 (shipped)", CvodeMethod::adams, 1e-8,
       1e-10, 0, 0, true, 1e-4},
      {"adams, fixed_point, rtol 1e-7, initial_step 1e-4", CvodeMethod::adams, 1e-7, 1e-9, 0, 0,
       true, 1e-4},
      {"adams, fixed_point, rtol 1e-8, initial_step 5e-5", CvodeMethod::adams, 1e-8, 1e-10, 0, 0,
       true, 5e-5},
      {"adams, fixed_point, rtol 1e-8, initial_step 2e-4", CvodeMethod::adams, 1e-8, 1e-10, 0, 0,
       true, 2e-4},
      {"adams, fixed_point, rtol 1e-8, initial_step 3e-4", CvodeMethod::adams, 1e-8, 1e-10, 0, 0,
       true, 3e-4},
      {"adams, fixed_point, rtol 1e-8, initial_step 1e-3 (the sample)", CvodeMethod::adams, 1e-8,
       1e-10, 0, 0, true, 1e-3},
      {"adams, fixed_point, rtol 1e-10", CvodeMethod::adams, 1e-10, 1e-12, 0, 0, true},
      {"adams, fixed_point, rtol 1e-8, not re-initialised", CvodeMethod::adams, 1e-8, 1e-10, 0, 0,
       true, 0, true},
  };
  aug::sim::Scenario rk4 = base;
  rk4.integrator = Integrator::rk4;
  std::vector<double> t_rk4;
  std::vector<std::vector<double>> t_set(std::size(settings));
  Flown ref, last[std::size(settings)];
  for (int k = 0; k < reps; ++k) {  // interleaved: RK4, then every setting, per repetition
    ref = fly(rk4);
    t_rk4.push_back(ref.seconds);
    for (std::size_t i = 0; i < std::size(settings); ++i) {
      aug::sim::Scenario sc = base;
      sc.integrator = Integrator::cvode;
      const Setting& s = settings[i];
      sc.cvode.method = s.method;
      sc.cvode.rtol = s.rtol;
      sc.cvode.atol = s.atol;
      sc.cvode.max_order = s.max_order;
      sc.cvode.jacobian_reuse = s.jacobian_reuse;
      if (s.fixed_point) sc.cvode.iteration = aug::sim::CvodeIteration::fixed_point;
      sc.cvode.initial_step = s.initial_step;
      sc.cvode.reinit_each_call = !s.no_reinit;
      last[i] = fly(sc);
      t_set[i].push_back(last[i].seconds);
    }
  }
  const double rk4_s = median(t_rk4);
  std::printf(
      "| setting | time [ms] | / RK4 | max abs theta diff [rad] | max abs r_p1 diff [m] | "
      "theta settling [s] |\n|---|---|---|---|---|---|\n");
  std::printf("| RK4 (shipped) | %.1f | 1 | - | - | %.3f |\n", 1e3 * rk4_s, ref.settling);
  for (std::size_t i = 0; i < std::size(settings); ++i) {
    const Flown& f = last[i];
    double dth = 0, dr = 0;
    for (std::size_t j = 0; j < std::min(f.theta.size(), ref.theta.size()); ++j) {
      dth = std::max(dth, std::abs(f.theta[j] - ref.theta[j]));
      dr = std::max(dr, std::abs(f.r_p1[j] - ref.r_p1[j]));
    }
    const double s = median(t_set[i]);
    std::printf("| %s%s | %.1f | %.1f | %.2g | %.2g | %.3f |\n", settings[i].name,
                f.ok ? "" : " (not ok)", 1e3 * s, s / rk4_s, dth, dr, f.settling);
  }
  return 0;
}
