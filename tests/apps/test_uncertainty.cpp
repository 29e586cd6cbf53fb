// SPDX-License-Identifier: MIT
#include "../../apps/uncertainty.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <unistd.h>

#include "../../apps/mc_runner.hpp"
#include "../support/scratch.hpp"

using namespace aug;
namespace fs = std::filesystem;

namespace {
const fs::path kRobustness = fs::path(AUG_SOURCE_DIR) / "data" / "mc" / "robustness.toml";

apps::UncertainVariable variable(apps::Distribution d, double lo, double hi, double mean = 0,
                                 double sigma = 0) {
  apps::UncertainVariable u;
  u.dist = d;
  u.lo = lo;
  u.hi = hi;
  u.mean = mean;
  u.sigma = sigma;
  return u;
}

/// Sample mean and standard deviation of n draws of u.
void moments(const apps::UncertainVariable& u, int n, double& mean, double& sd, double& lo,
             double& hi) {
  auto g = apps::draw_stream(42, 0, 0);
  double s = 0, s2 = 0;
  lo = INFINITY;
  hi = -INFINITY;
  for (int i = 0; i < n; ++i) {
    const double x = u.draw(g);
    s += x;
    s2 += x * x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  mean = s / n;
  sd = std::sqrt(s2 / n - mean * mean);
}
}  // namespace

TEST_CASE("splitmix64 and the draw streams are fixed numbers (portable across libraries)") {
  // splitmix64's published first output for seed 0 (state += golden gamma, then mixed).
  CHECK(apps::splitmix64(0) == 0xe220a8397b1dcdafULL);
  auto a = apps::draw_stream(1, 5, 0), b = apps::draw_stream(1, 5, 0);
  CHECK(a() == b());
  auto c = apps::draw_stream(1, 6, 0), d = apps::draw_stream(2, 5, 0),
       e = apps::draw_stream(1, 5, 1);
  const auto first = apps::draw_stream(1, 5, 0)();
  CHECK(c() != first);
  CHECK(d() != first);
  CHECK(e() != first);
}

TEST_CASE("the distributions have their ranges and moments") {
  double m, sd, lo, hi;
  moments(variable(apps::Distribution::uniform, 2, 4), 100000, m, sd, lo, hi);
  CHECK(m == Approx(3).epsilon(0.01));
  CHECK(sd == Approx(2 / std::sqrt(12.0)).epsilon(0.02));
  CHECK(lo >= 2);
  CHECK(hi < 4);
  moments(variable(apps::Distribution::normal, 0, 0, 1.5, 0.5), 100000, m, sd, lo, hi);
  CHECK(m == Approx(1.5).epsilon(0.01));
  CHECK(sd == Approx(0.5).epsilon(0.02));
  moments(variable(apps::Distribution::truncated_normal, 1.0, 1.2, 1.0, 0.5), 20000, m, sd, lo, hi);
  CHECK(lo >= 1.0);
  CHECK(hi <= 1.2);
  CHECK(m < 1.1);  // more mass near the mean
  moments(variable(apps::Distribution::log_uniform, 0.3, 5), 100000, m, sd, lo, hi);
  CHECK(lo >= 0.3);
  CHECK(hi <= 5);
  // log-uniform: half the draws below the geometric mean sqrt(0.3 * 5).
  auto g = apps::draw_stream(9, 0, 0);
  const auto u = variable(apps::Distribution::log_uniform, 0.3, 5);
  int below = 0;
  for (int i = 0; i < 20000; ++i)
    below += u.draw(g) < std::sqrt(1.5);
  CHECK(below == Approx(10000).epsilon(0.03));
}

TEST_CASE("the shipped Monte Carlo file reads, and a draw changes the plant, not the model") {
  const sim::Scenario nominal = apps::read_scenario_file(kRobustness);
  const apps::UncertaintySpec spec = apps::read_uncertainty(kRobustness);
  REQUIRE(spec.variables.size() == 8);
  CHECK(spec.variables[0].name == "plant.hydro");
  CHECK(spec.success.theta_sse_max == Approx(0.1 * M_PI / 180));
  const apps::Draw d = apps::draw(spec, 11, 3);
  CHECK(apps::draw(spec, 11, 3).values == d.values);
  CHECK(apps::draw(spec, 11, 4).values != d.values);
  const sim::Scenario sc = apps::drawn_scenario(nominal, spec, d);
  CHECK(sc.plant.hydro.K_D0 == Approx(nominal.plant.hydro.K_D0 * d.values[0]));
  CHECK(sc.model.hydro.K_D0 == nominal.model.hydro.K_D0);
  CHECK(sc.cascades[0].params.nominal.hydro.K_D0 == nominal.model.hydro.K_D0);
  CHECK(sc.loop.disturbance.a1 == Approx(5.0 * d.values[1]));
  CHECK(sc.initial.glide_angle == d.values[4]);  // radians; mc_runs.csv shows degrees
  const double deg = d.values[4] / spec.variables[4].unit;
  CHECK(deg >= -40);
  CHECK(deg <= -15);
}

TEST_CASE("the success criterion and the Wilson interval") {
  apps::SuccessCriterion c;
  sim::Metrics m;
  m.theta_sse = 1e-3;
  CHECK(apps::succeeded(c, int(sim::RunStatus::ok), m));
  CHECK_FALSE(apps::succeeded(c, int(sim::RunStatus::saturated), m));
  c.saturated = true;
  CHECK(apps::succeeded(c, int(sim::RunStatus::saturated), m));
  CHECK_FALSE(apps::succeeded(c, int(sim::RunStatus::off_target), m));
  c.off_target = true;
  CHECK(apps::succeeded(c, int(sim::RunStatus::off_target), m));
  CHECK(std::string(apps::status_name(int(sim::RunStatus::off_target))) == "off_target");
  CHECK(std::string(apps::status_name(apps::kStatusRefused)) == "refused");
  c.theta_sse_max = 1e-4;
  CHECK_FALSE(apps::succeeded(c, int(sim::RunStatus::ok), m));
  double lo, hi;
  apps::wilson_interval(7, 10, lo, hi);  // the textbook example: 0.3968 .. 0.8922
  CHECK(lo == Approx(0.3968).margin(1e-4));
  CHECK(hi == Approx(0.8922).margin(1e-4));
  apps::wilson_interval(0, 10, lo, hi);
  CHECK(lo == 0);
  CHECK(hi == Approx(0.2775).margin(1e-4));
}

TEST_CASE("the summary's quantiles and success rate from mc_runs.csv") {
  std::istringstream runs(
      "draw,controller,status,success,reason,t_end,theta_sse\n"
      "0,a,ok,1,,60,1\n1,a,ok,1,,60,2\n2,a,envelope,0,\"left, early\",3,nan\n3,a,ok,0,,60,4\n"
      "0,b,ok,1,,60,5\n");
  const std::string s = apps::summary_csv(runs);
  CHECK(s.find("a,success_rate,4,0.5,") != std::string::npos);
  // theta_sse of a: 1, 2, 4 (nan left out): mean 7/3, median 2, q25 1.5.
  CHECK(s.find("a,theta_sse,3,2.3333333333333335,,,1,1.1,1.5,2,3,3.8,4\n") != std::string::npos);
  CHECK(s.find("b,success_rate,1,1,") != std::string::npos);
}

TEST_CASE("aug_sim's reader ignores [uncertainty], [success], [tune], but only as tables") {
  std::ifstream in(fs::path(AUG_SOURCE_DIR) / "data" / "scenarios" / "nominal.toml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_NOTHROW(apps::read_scenario_file(kRobustness));
  const fs::path bad = aug::test::scratch_path("aug_uncertainty_bad.toml");
  {
    std::ofstream out(bad);
    out << "tune = 3\n" << text;
  }
  try {
    apps::read_scenario_file(bad);
    FAIL("tune = 3 was accepted");
  } catch (const apps::ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Contains("key 'tune'") && Catch::Contains("expected a table"));
  }
  fs::remove(bad);
}
