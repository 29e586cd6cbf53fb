// The scenario reader's world sections: [ocean] (issue 13).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../../apps/scenario_file.hpp"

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
  const fs::path dir = fs::temp_directory_path() / "aug_test_scenario_world";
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
