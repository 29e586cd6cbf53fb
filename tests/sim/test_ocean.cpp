#include "aug/sim/ocean.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "aug/model/trim.hpp"
#include "aug/sim/glider_plant.hpp"

namespace {
using aug::GliderParameters;
using aug::GliderState;
using aug::sim::DensityProfile;
using aug::sim::GliderPlant;
using aug::sim::GliderWorld;
using aug::sim::Ocean;
namespace state = aug::state;
constexpr double kPi = 3.14159265358979323846;

GliderState<double> dive_trim() {
  return aug::compute_trim(GliderParameters<double>{}, -25 * kPi / 180, 0.3).value().state();
}
}  // namespace

TEST_CASE("ocean: the default is still water of the reference density, the plant unchanged",
          "[sim][ocean]") {
  const Ocean o;
  CHECK_FALSE(o.active());
  CHECK(o.validate().ok());
  CHECK(o.m_df(50, 123, 400, 9.81) == 50);  // exactly
  CHECK(o.w(10, 20) == 0);
  const GliderParameters<double> p;
  GliderWorld world;
  const GliderPlant plant(p, world);
  GliderState<double> x = dive_trim();
  x[state::z] = 300;
  const aug::GliderInput<double> u(0.1, -0.002);
  CHECK(plant.derivative(5, x, u) == aug::GliderModel<double>(p).derivative(5, x, u));
}

TEST_CASE("ocean: thermocline, table and ramp densities", "[sim][ocean]") {
  Ocean o;
  o.profile = DensityProfile::thermocline;
  o.rho_surface = 1024;
  o.d_rho = 2;
  o.z_c = 50;
  o.width = 5;
  REQUIRE(o.validate().ok());
  CHECK(o.active());
  CHECK(o.rho(0, 50) == Approx(1025));
  CHECK(o.rho(0, 0) == Approx(1024).margin(1e-6));
  CHECK(o.rho(0, 200) == Approx(1026).margin(1e-9));
  // m_df = rho V0, V0 = m_df(reference) / rho_ref
  CHECK(o.m_df(50, 0, 200, 9.81) == Approx(50 * 1026.0 / 1025.0));

  Ocean t;
  t.profile = DensityProfile::table;
  t.table = {{0, 1024}, {100, 1026}, {200, 1026.5}};
  REQUIRE(t.validate().ok());
  CHECK(t.rho(0, -5) == 1024);
  CHECK(t.rho(0, 50) == Approx(1025));
  CHECK(t.rho(0, 150) == Approx(1026.25));
  CHECK(t.rho(0, 500) == 1026.5);
  t.table = {{0, 1024}, {0, 1026}};
  CHECK_FALSE(t.validate().ok());

  Ocean r;
  r.change_rho = 1;
  r.change_start = 100;
  r.change_duration = 100;
  CHECK(r.active());
  CHECK(r.rho(100, 10) == 1025);
  CHECK(r.rho(150, 10) == Approx(1025.5));
  CHECK(r.rho(250, 10) == Approx(1026));
  r.change_duration = 0;  // a step
  CHECK(r.rho(100.001, 10) == Approx(1026));
}

TEST_CASE("ocean: hull compressibility and thermal expansion change the volume", "[sim][ocean]") {
  Ocean o;
  o.compressibility = 4.4e-10;  // 4.4e-6 per dbar
  CHECK(o.active());
  // 100 m: p = 1025 * 9.81 * 100 Pa ~ 100.6 dbar -> 4.43e-4 smaller
  CHECK(o.volume_factor(100, 9.81) == Approx(1 - 4.4e-10 * 1025 * 9.81 * 100));
  CHECK(o.volume_factor(-1, 9.81) == 1);  // above the surface: no pressure
  Ocean t;
  t.thermal_expansion = 7e-5;
  t.d_temperature = -10;  // 10 K colder below the thermocline
  t.z_c = 50;
  t.width = 5;
  CHECK(t.active());
  CHECK(t.volume_factor(500, 9.81) == Approx(1 - 7e-4));
  CHECK(t.m_df(50, 0, 500, 9.81) == Approx(50 * (1 - 7e-4)));
}

TEST_CASE("ocean: flying the trim through a uniform vertical current is steady", "[sim][ocean]") {
  // amplitude sin(k z + pi / 2) with a huge wavelength: w = 5 cm/s (down) everywhere
  GliderWorld world;
  world.ocean.vertical.amplitude = 0.05;
  world.ocean.vertical.wavelength = 1e9;
  world.ocean.vertical.period = 0;
  world.ocean.vertical.phase = kPi / 2;
  REQUIRE(world.ocean.validate().ok());
  const GliderParameters<double> p;
  const GliderPlant plant(p, world);
  const GliderState<double> trim = dive_trim();
  GliderState<double> x = trim;
  const auto wb = Ocean::in_body(0.05, x[state::theta]);
  x[state::v1] += wb.u1;
  x[state::v3] += wb.u3;
  const auto dx = plant.derivative(0, x, aug::GliderInput<double>::Zero());
  CHECK(dx[state::omega2] == Approx(0).margin(1e-12));
  CHECK(dx[state::v1] == Approx(0).margin(1e-12));
  CHECK(dx[state::v3] == Approx(0).margin(1e-12));
  const auto dx_trim =
      aug::GliderModel<double>(p).derivative(0, trim, aug::GliderInput<double>::Zero());
  CHECK(dx[state::z] == Approx(dx_trim[state::z] + 0.05));
  CHECK(dx[state::x] == Approx(dx_trim[state::x]).margin(1e-12));
  // The same ground velocity in still water is not steady: the current acts on the hull.
  const GliderWorld still;
  const GliderPlant plant_still(p, still);
  CHECK(std::abs(plant_still.derivative(0, x, aug::GliderInput<double>::Zero())[state::v3]) > 1e-4);
}

TEST_CASE("ocean: the internal wave's phase is seeded, the wave as written", "[sim][ocean]") {
  CHECK(aug::sim::seeded_phase(7) == aug::sim::seeded_phase(7));
  CHECK(aug::sim::seeded_phase(7) != aug::sim::seeded_phase(8));
  for (std::uint64_t s = 0; s < 100; ++s) {
    const double ph = aug::sim::seeded_phase(s);
    CHECK(ph >= 0);
    CHECK(ph < 2 * kPi);
  }
  aug::sim::VerticalVelocity v;
  v.amplitude = 0.05;
  v.wavelength = 100;
  v.period = 200;
  v.phase = 0.3;
  CHECK(v.at(10, 20) == Approx(0.05 * std::sin(2 * kPi * 20 / 100 - 2 * kPi * 10 / 200 + 0.3)));
}

TEST_CASE("ocean: a denser sea makes the plant lighter", "[sim][ocean]") {
  GliderWorld world;
  world.ocean.change_rho = 1;  // a step at t = 0
  const GliderParameters<double> p;
  const GliderPlant plant(p, world);
  const GliderState<double> x = dive_trim();
  CHECK(plant.model_at(1, x).parameters().m_df == Approx(50 * 1026.0 / 1025.0));
  CHECK(plant.model_at(1, x).m_em(x) == Approx(aug::GliderModel<double>(p).m_em(x) - 50 / 1025.0));
}
