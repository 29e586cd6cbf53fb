// SPDX-License-Identifier: MIT
// The speed of light of a 60 s sampled cascade run (docs/benchmarks.md): a hand-written loop
// with the same model in closed form (GliderModel::derivative), RK4 with the input held over each
// 1 ms sample, and a pitch/mass/buoyancy law that needs the minimum of model work per sample, one
// pitch_sensitivity() (omega2_dot, D and g1 from one body_forces(), what the cascade's outer loop
// needs). Its evaluations share one FlowAnchor (libm now and then, as the simulation's plant and
// cascade do). No world, no sensors, no metrics, no trace: what no simulation of this loop can
// beat.
//
//   aug_bench_speed_of_light [REPS]        in-process: the 60 s nominal cascade STW run through
//                                          sim::run (counting recorder, online metrics) against
//                                          the loop, interleaved, medians and their ratio
//   aug_bench_speed_of_light --process F   one loop run writing every 1000th row to F (CSV): the
//                                          process bench.sh times against aug_sim --thin 1000
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "aug/model/flow_anchor.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/pitch_sensitivity.hpp"
#include "aug/scenario/run.hpp"
#include "scenario_file.hpp"

namespace {

double clamp(double v, double lo, double hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

struct LoopResult {
  double theta_end = 0;
  long samples = 0;
};

// 60 s at Ts = 1 ms from the scenario's start trim to its reference trim.
LoopResult speed_of_light(const aug::sim::Scenario& sc, std::FILE* out, int thin) {
  using namespace aug;
  const GliderModel<double> model(sc.plant);
  const sim::Manoeuvre m = sim::manoeuvre(sc, value_or_throw(sim::RunTrims::of(sc)));
  GliderState<double> x = m.x0;
  const double theta_d = m.ref.pitch.theta_d, m_b_d = m.ref.buoyancy.m_b_d;
  const double Ts = sc.loop.sample_time, c1 = 0.8, k1 = 2.0, c_r = 10.0;
  const long n = std::lround(sc.loop.duration / Ts);
  GliderInput<double> u = GliderInput<double>::Zero();
  FlowAnchor<double> anchor;
  const auto f = [&](const GliderState<double>& s) {
    return model.derivative(0.0, s, u, anchor.flow(s));
  };
  if (out) std::fprintf(out, "t,theta,r_p1,m_b,w1,u_b\n");
  for (long k = 0; k < n; ++k) {
    // Control: outer loop through omega2_dot(r) ~ f0 + D (r - r_p1), inner mass servo, ballast.
    const PitchSensitivity<double> ps = pitch_sensitivity(model, x, anchor.flow(x));
    const double s1 = c1 * (x[state::theta] - theta_d) + x[state::omega2];
    const double q = ps.omega2_dot + c1 * x[state::omega2];
    const double r_c = clamp(x[state::r_p1] + (-k1 * s1 - q) / ps.D, -0.09, 0.09);
    u[input::w1] = clamp(c_r * c_r * (r_c - x[state::r_p1]) - 2 * c_r * x[state::r_p1_dot], -4, 4);
    u[input::u_b] = clamp(0.5 * (m_b_d - x[state::m_b]), -0.025, 0.025);
    if (out && k % thin == 0)
      std::fprintf(out, "%.6f,%.17g,%.17g,%.17g,%.17g,%.17g\n", k * Ts, x[state::theta],
                   x[state::r_p1], x[state::m_b], u[0], u[1]);
    // RK4 over the sample with the input held: four derivative evaluations.
    const GliderState<double> k1v = f(x);
    const GliderState<double> k2v = f(x + 0.5 * Ts * k1v);
    const GliderState<double> k3v = f(x + 0.5 * Ts * k2v);
    const GliderState<double> k4v = f(x + Ts * k3v);
    x += (Ts / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  return {x[state::theta], n};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const auto sc =
      aug::apps::read_scenario_file(std::string(AUG_SOURCE_SCENARIO_DIR) + "/nominal.toml");
  if (argc == 3 && std::strcmp(argv[1], "--process") == 0) {
    std::FILE* out = std::fopen(argv[2], "w");
    if (!out) {
      std::perror(argv[2]);
      return 1;
    }
    const LoopResult r = speed_of_light(sc, out, 1000);
    const bool ok = std::fclose(out) == 0 && std::isfinite(r.theta_end);
    return ok ? 0 : 1;
  }
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 11;
  std::vector<double> t_sim, t_sol;
  long rows = 0;
  double theta_sol = 0;
  bool ok = true;
  for (int i = 0; i < reps; ++i) {  // interleaved
    t_sim.push_back(seconds([&] {
      rows = 0;
      const auto o =
          aug::value_or_throw(aug::sim::run(sc, "stw", [&](const aug::sim::TraceRow&) { ++rows; }));
      ok = ok && o.result.status == aug::sim::RunStatus::ok;
    }));
    t_sol.push_back(seconds([&] { theta_sol = speed_of_light(sc, nullptr, 1).theta_end; }));
  }
  const double a = median(t_sim), b = median(t_sol);
  // The minima: on a loaded machine the least-disturbed runs (preemption only ever adds time).
  const double a_min = *std::min_element(t_sim.begin(), t_sim.end());
  const double b_min = *std::min_element(t_sol.begin(), t_sol.end());
  std::printf(
      "in-process 60 s nominal cascade stw (sim::run, RK4, Ts = 1 ms, %ld rows%s): "
      "%.2f ms (min %.2f)\n",
      rows, ok ? "" : ", NOT ok", 1e3 * a, 1e3 * a_min);
  std::printf(
      "speed-of-light loop (RK4 + one pitch_sensitivity per sample, theta(60 s) = "
      "%.4f rad): %.2f ms (min %.2f)\n",
      theta_sol, 1e3 * b, 1e3 * b_min);
  std::printf(
      "ratio (target <= 1.3): %.2f  (medians of %d interleaved runs; of the minima: %.2f)\n", a / b,
      reps, a_min / b_min);
  return ok && std::isfinite(theta_sol) ? 0 : 1;
}
