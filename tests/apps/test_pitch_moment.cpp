// SPDX-License-Identifier: MIT
// The pitch-moment disturbance ([disturbance] moment_*, world/disturbance.hpp): it enters the pitch
// equation where the outer loop sees it, so a law with integral action holds the pitch by moving
// the mass M_d / (m_p g cos theta) forward; the trace records M_d(t); bad keys are named.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "../../apps/scenario_file.hpp"
#include "edited_scenario.hpp"
#include "run_scenario.hpp"

namespace {
namespace fs = std::filesystem;
const fs::path kDir = fs::path(AUG_SOURCE_DIR) / "data" / "scenarios";
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Window {
  double r_p1 = 0, theta_error = 0;
  int n = 0;
  void add(const aug::sim::TraceRow& r) {
    r_p1 += r.x[aug::state::r_p1];
    theta_error += std::abs(r.x[aug::state::theta] - r.theta_target);
    ++n;
  }
  double mean_r_p1() const { return r_p1 / n; }
  double mean_error() const { return theta_error / n; }
};

}  // namespace

TEST_CASE("pitch moment: integral action holds the pitch by moving the mass forward",
          "[apps][disturbance]") {
  aug::sim::Scenario sc = aug::apps::read_scenario_file(kDir / "pitch_moment_step.toml");
  sc.loop.sensors = {};  // exact measurements: the shift is the model's, not the noise's
  const double M = sc.loop.disturbance.moment_step, m_p = sc.plant.m_p, g = sc.plant.g;
  REQUIRE(M > 0);
  REQUIRE(sc.loop.disturbance.moment_step_time == 60.0);
  // The LQI at the autopilot's cycle and the STW at 1 ms: both have integral action.
  const struct {
    const char* name;
    double T;
  } cases[] = {{"lqi", 1.0}, {"stw", 0.001}};
  for (const auto& c : cases) {
    INFO(c.name << " at T = " << c.T << " s");
    sc.outer_sample_time = c.T;
    Window before, after;
    double theta_target = 0, M_before = -1, M_after = -1;
    const auto out = aug::apps::run_scenario(sc, c.name, [&](const aug::sim::TraceRow& r) {
      if (r.t >= 50 && r.t < 60) before.add(r);
      if (r.t >= 110) after.add(r);
      if (std::abs(r.t - 59.5) < 1e-9) M_before = r.M_d;
      if (std::abs(r.t - 60.5) < 1e-9) M_after = r.M_d;
      theta_target = r.theta_target;
    });
    CHECK(out.result.status == aug::sim::RunStatus::ok);
    CHECK(M_before == 0.0);
    CHECK(M_after == M);
    // Steady glide at the same pitch and speed: the moment balance gains M_d, which the mass's
    // weight cancels at r_p1 + M_d / (m_p g cos theta) (5.0 mm here).
    const double expected = M / (m_p * g * std::cos(theta_target));
    CHECK(after.mean_r_p1() - before.mean_r_p1() == Approx(expected).epsilon(0.01));
    CHECK(after.mean_error() <= 1e-3 * kDeg);
  }
}

TEST_CASE("pitch moment: the sinusoid is M_d = A sin(2 pi t / period) in the trace",
          "[apps][disturbance]") {
  aug::sim::Scenario sc = aug::apps::read_scenario_file(kDir / "pitch_moment_slow.toml");
  sc.loop.duration = 20;
  const double A = sc.loop.disturbance.moment_amplitude, P = sc.loop.disturbance.moment_period;
  REQUIRE(A > 0);
  double worst = 0;
  (void)aug::apps::run_scenario(sc, "lqi", [&](const aug::sim::TraceRow& r) {
    worst = std::max(worst, std::abs(r.M_d - A * std::sin(2 * 3.14159265358979323846 * r.t / P)));
  });
  CHECK(worst <= 1e-12);
}

TEST_CASE("pitch moment: a bad key is named", "[apps][disturbance]") {
  const fs::path f = kDir / "pitch_moment_slow.toml";
  CHECK(aug::test::error_with(f, "moment_period = 60.0", "moment_period = 90.0").empty());
  CHECK_THAT(aug::test::error_with(f, "moment_period = 60.0", "moment_period = 0.0"),
             Catch::Contains("moment_period"));
  CHECK_THAT(aug::test::error_with(f, "moment_period = 60.0", "moment_period = -60.0"),
             Catch::Contains("moment_period"));
  CHECK_THAT(aug::test::error_with(f, "moment_amplitude = 0.4", "moment_amplitude = nan"),
             Catch::Contains("moment_amplitude"));
  CHECK_THAT(aug::test::error_with(f, "moment_amplitude = 0.4", "moment_amplitud = 0.4"),
             Catch::Contains("moment_amplitud"));
}

TEST_CASE("a cascade's own outer_sample_time: laws of different cycles in one file",
          "[apps][disturbance]") {
  const fs::path f = kDir / "pitch_moment_step.toml";
  aug::sim::Scenario sc = aug::apps::read_scenario_file(f);
  sc.loop.duration = 30;
  const auto spec = [&](const char* name) -> aug::sim::CascadeSpec& {
    for (auto& c : sc.cascades)
      if (c.name == name) return c;
    FAIL("no cascade " << name);
    return sc.cascades.front();
  };
  CHECK(aug::sim::outer_sample_time(sc, &spec("lqi")) == 1.0);
  CHECK(aug::sim::outer_sample_time(sc, &spec("stw")) == sc.loop.sample_time);
  // The own key flies exactly as the file-wide one would.
  const auto own = aug::apps::run_scenario(sc, "lqi", [](const aug::sim::TraceRow&) {});
  aug::sim::Scenario wide = sc;
  for (auto& c : wide.cascades)
    c.outer_sample_time = 0;
  wide.outer_sample_time = 1.0;
  const auto same = aug::apps::run_scenario(wide, "lqi", [](const aug::sim::TraceRow&) {});
  CHECK(own.metrics.theta_settling_time == same.metrics.theta_settling_time);
  CHECK(own.metrics.theta_sse == same.metrics.theta_sse);
  CHECK(own.metrics.iae_theta == same.metrics.iae_theta);
  // A value that is not a whole multiple of sample_time is refused, naming the cascade's key.
  const std::string bad = aug::test::error_with(f, "outer_law = \"lqi\"\nouter_sample_time = 1.0",
                                                "outer_law = \"lqi\"\nouter_sample_time = 0.0015");
  CHECK_THAT(bad, Catch::Contains("cascade.lqi") && Catch::Contains("outer_sample_time"));
}
