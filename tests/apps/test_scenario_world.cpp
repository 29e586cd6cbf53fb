// The scenario reader's world sections: [ocean] (issue 13).
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../../apps/scenario_file.hpp"
#include "aug/sim/run.hpp"

namespace {
namespace fs = std::filesystem;
using aug::apps::read_scenario_file;
using aug::apps::ScenarioError;

const std::string kMinimal = R"(duration = 0.2
structure = "paper"
[initial]
glide_angle = -25.0
[reference]
glide_angle = 25.0
[controllers.stw]
algorithm = "stw"
c1 = 1.4
[controllers.stw.pitch]
k1 = 9.0
k2 = 0.1
[controllers.stw.buoyancy]
k1 = 1.8
k2 = 0.004
)";

/// Writes the minimal scenario plus `extra` to a scratch file and returns its path.
fs::path scenario_with(const std::string& extra, const std::string& stem = "world") {
  const fs::path dir =
      fs::temp_directory_path() / ("aug_test_scenario_world." + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / (stem + ".toml");
  std::ofstream(file) << kMinimal << extra;
  return file;
}

std::string error_of(const std::string& extra) {
  try {
    read_scenario_file(scenario_with(extra));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("[ocean]: absent, still water of the reference density", "[apps][scenario][ocean]") {
  const auto sc = read_scenario_file(scenario_with(""));
  CHECK_FALSE(sc.loop.ocean.active());
  CHECK(sc.loop.ocean.rho_ref == 1025);
}

TEST_CASE("[ocean]: every key is read", "[apps][scenario][ocean]") {
  const auto sc = read_scenario_file(scenario_with(R"(
[ocean]
rho = 1024.0
profile = "thermocline"
rho_surface = 1023.0
d_rho = 3.0
z_c = 40.0
width = 8.0
change_rho = 1.0
change_start = 100.0
change_duration = 100.0
compressibility = 4.4e-10
thermal_expansion = 7e-5
d_temperature = -8.0
[ocean.vertical_velocity]
amplitude = 0.05
wavelength = 80.0
period = 300.0
phase_deg = 90.0
)"));
  const auto& o = sc.loop.ocean;
  CHECK(o.rho_ref == 1024);
  CHECK(o.profile == aug::sim::DensityProfile::thermocline);
  CHECK(o.rho_surface == 1023);
  CHECK(o.d_rho == 3);
  CHECK(o.z_c == 40);
  CHECK(o.width == 8);
  CHECK(o.change_rho == 1);
  CHECK(o.change_start == 100);
  CHECK(o.change_duration == 100);
  CHECK(o.compressibility == 4.4e-10);
  CHECK(o.thermal_expansion == 7e-5);
  CHECK(o.d_temperature == -8);
  CHECK(o.vertical.amplitude == 0.05);
  CHECK(o.vertical.wavelength == 80);
  CHECK(o.vertical.period == 300);
  CHECK(o.vertical.phase == Approx(3.14159265358979323846 / 2));
}

TEST_CASE("[ocean]: a density table and a seeded phase", "[apps][scenario][ocean]") {
  const auto sc = read_scenario_file(scenario_with(R"(
[ocean]
profile = "table"
[[ocean.density]]
depth = 0.0
rho = 1024.0
[[ocean.density]]
depth = 100.0
rho = 1026.0
[ocean.vertical_velocity]
amplitude = 0.02
seed = 3
)"));
  const auto& o = sc.loop.ocean;
  REQUIRE(o.table.size() == 2);
  CHECK(o.rho(0, 50) == Approx(1025));
  CHECK(o.vertical.phase == aug::sim::seeded_phase(3));
}

TEST_CASE("[ocean]: errors name the key", "[apps][scenario][ocean]") {
  CHECK_THAT(error_of("[ocean]\nrhoo = 1.0\n"),
             Catch::Contains("key 'ocean.rhoo'") && Catch::Contains("unknown key"));
  CHECK_THAT(error_of("[ocean]\nprofile = \"tanh\"\n"),
             Catch::Contains("ocean.profile") && Catch::Contains("thermocline"));
  CHECK_THAT(error_of("[ocean]\nz_c = 3.0\n"),
             Catch::Contains("ocean.z_c") && Catch::Contains("thermocline"));
  CHECK_THAT(error_of("[[ocean.density]]\ndepth = 0.0\nrho = 1025.0\n"),
             Catch::Contains("ocean.density") && Catch::Contains("table"));
  CHECK_THAT(error_of("[ocean]\nprofile = \"table\"\n"),
             Catch::Contains("ocean.density") && Catch::Contains("at least 2"));
  CHECK_THAT(error_of("[ocean]\nprofile = \"table\"\n[[ocean.density]]\ndepth = 0.0\n"),
             Catch::Contains("ocean.density[0].rho") && Catch::Contains("missing"));
  CHECK_THAT(error_of("[ocean]\nchange_duration = -1.0\n"),
             Catch::Contains("ocean.change_duration") && Catch::Contains(">= 0"));
  CHECK_THAT(error_of("[ocean.vertical_velocity]\namplitude = 0.05\nwavelength = 0.0\n"),
             Catch::Contains("ocean.vertical_velocity.wavelength"));
  CHECK_THAT(error_of("[ocean.vertical_velocity]\namplitude = 0.05\nseed = 1\nphase_deg = 3.0\n"),
             Catch::Contains("ocean.vertical_velocity.seed") && Catch::Contains("not both"));
}

namespace {
const fs::path kShipped = fs::path(AUG_SOURCE_DIR) / "data" / "scenarios";

struct Flight {
  aug::sim::RunOutcome out;
  std::vector<aug::sim::TraceRow> rows;  // every 100th row
};
Flight fly(const std::string& scenario, const std::string& controller = "stw") {
  Flight f;
  long k = 0;
  f.out = aug::sim::run(read_scenario_file(kShipped / (scenario + ".toml")), controller,
                        [&](const aug::sim::TraceRow& r) {
                          if (k++ % 100 == 0) f.rows.push_back(r);
                        });
  return f;
}
}  // namespace

TEST_CASE("[guidance] and [stall] are read", "[apps][scenario][guidance]") {
  const auto sc = read_scenario_file(scenario_with(R"(
[guidance]
vertical_speed = 0.1
k_p = 2.0
k_i = 0.1
tau = 3.0
delta_max = 0.2
[stall]
speed_fraction = 0.4
time = 20.0
)"));
  CHECK(sc.guided);
  CHECK(sc.guidance.z_dot_command == -0.1);  // the reference climbs: a negative depth rate
  CHECK(sc.guidance.k_p == 2.0);
  CHECK(sc.guidance.k_i == 0.1);
  CHECK(sc.guidance.tau == 3.0);
  CHECK(sc.guidance.delta_max == 0.2);
  CHECK(sc.stall_speed_fraction == 0.4);
  CHECK(sc.stall_time == 20.0);
  CHECK_FALSE(read_scenario_file(scenario_with("")).guided);
  CHECK_THAT(error_of("[guidance]\nk_p = 1.0\n"),
             Catch::Contains("guidance.vertical_speed") && Catch::Contains("missing"));
  CHECK_THAT(error_of("[guidance]\nvertical_speed = 0.1\nk_p = -1.0\n"),
             Catch::Contains("guidance.k_p"));
  CHECK_THAT(error_of("[stall]\nspeed_fraction = 1.5\n"), Catch::Contains("stall.speed_fraction"));
}

TEST_CASE("density ramp without guidance: the dive stalls and the run says so",
          "[apps][scenario][ocean][stall]") {
  const Flight f = fly("density_ramp_no_guidance");
  INFO(f.out.result.reason);
  CHECK(f.out.result.status == aug::sim::RunStatus::stalled);
  CHECK(std::string(f.out.result.reason).rfind("stalled: ", 0) == 0);
  CHECK(f.out.result.t_end == Approx(600));  // completed
  CHECK(std::isfinite(f.out.metrics.stalled_time));
  CHECK(f.out.metrics.speed_min < 0.05);
  CHECK(f.out.metrics.depth_rate_mean < 0.02);  // 12.7 cm/s before the change
  CHECK(f.out.metrics.theta_sse < 1e-3);        // while the pitch looks perfect
}

TEST_CASE("density ramp with guidance: the depth rate is back within 1 cm/s within 2 minutes",
          "[apps][scenario][ocean][guidance]") {
  const Flight f = fly("density_ramp");
  INFO(f.out.result.reason);
  CHECK(f.out.result.status == aug::sim::RunStatus::ok);
  const double cmd = 0.127, change_start = 100;
  double worst = 0, last_out = 0;
  for (const auto& r : f.rows) {
    const double e = std::abs(r.z_dot - cmd);
    worst = std::max(worst, e);
    if (e > 0.01) last_out = r.t;
  }
  INFO("max |z_dot - command| " << worst << " m/s; last outside 1 cm/s at t = " << last_out);
  CHECK(last_out <= change_start + 120);
  CHECK(f.out.metrics.depth_rate_error < 1e-3);
  CHECK_FALSE(std::isfinite(f.out.metrics.stalled_time));
  CHECK(f.out.metrics.speed_min > 0.2);
}

TEST_CASE("internal wave of 5 cm/s: glide angle through the water within 2 deg, no stall",
          "[apps][scenario][ocean]") {
  const Flight f = fly("internal_wave");
  INFO(f.out.result.reason);
  CHECK(f.out.result.status == aug::sim::RunStatus::ok);
  double worst = 0, w_max = 0;
  for (const auto& r : f.rows) {
    worst = std::max(worst, std::abs(r.xi - (-25 * 3.14159265358979323846 / 180)));
    w_max = std::max(w_max, std::abs(r.w_water));
  }
  CHECK(w_max > 0.049);  // the glider met the whole wave
  CHECK(worst < 2 * 3.14159265358979323846 / 180);
  CHECK_FALSE(std::isfinite(f.out.metrics.stalled_time));
}
