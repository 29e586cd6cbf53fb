// SPDX-License-Identifier: MIT
#include "aug/world/ocean.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "aug/model/trim.hpp"
#include "aug/sim/rk4.hpp"
#include "aug/world/glider_plant.hpp"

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

TEST_CASE("ocean: an internal wave too short or too fast to compute is refused", "[sim][ocean]") {
  // 2 pi / 1e-308 overflows to inf: unchecked, the run fails at t = 0 with a non-finite state.
  aug::sim::Ocean o;
  o.vertical.amplitude = 0.01;
  REQUIRE(o.validate().ok());
  for (double bad : {1e-308, 5e-324, 0.5}) {
    o.vertical.wavelength = bad;
    CHECK(std::string(o.validate().error().field) == "ocean.vertical_velocity.wavelength");
    o.vertical.wavelength = 100;
    o.vertical.period = bad;
    CHECK(std::string(o.validate().error().field) == "ocean.vertical_velocity.period");
    o.vertical.period = 600;
  }
  o.vertical.period = 0;  // frozen
  o.vertical.wavelength = 1;
  CHECK(o.validate().ok());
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

namespace {
/// The plant flown open loop (a pitching, pumping input) for `T` s by RK4; calls f(t, x) per step.
template <class F>
void fly_open_loop(const GliderPlant& plant, GliderState<double> x, double T, F&& f) {
  const double dt = 0.01;
  const aug::sim::Rk4<GliderState<double>> rk4;
  for (int k = 0; k * dt < T; ++k) {
    const double t = k * dt;
    f(t, x);
    const aug::GliderInput<double> u(0.02 * std::sin(0.5 * t), 0.001 * std::cos(0.3 * t));
    auto sys = [&](const GliderState<double>& xs, GliderState<double>& dx, double ts) {
      dx = plant.derivative(ts, xs, u);
    };
    REQUIRE(rk4.integrate_n(sys, x, t, t + dt, 1).ok());
  }
}
}  // namespace

TEST_CASE("ocean: a uniform current only shifts the ground track", "[sim][ocean][current]") {
  // The same input sequence pitches the hull by several degrees and pumps ballast; in a 0.25 m/s
  // current the motion through the water is that of still water to round-off, x drifts by U t.
  const double U = 0.25;
  GliderWorld still, moving;
  moving.ocean.current.uniform = U;
  REQUIRE(moving.ocean.validate().ok());
  REQUIRE(moving.ocean.moving());
  const GliderParameters<double> p;
  const GliderPlant plant_still(p, still), plant_moving(p, moving);
  GliderState<double> x0 = dive_trim();
  x0[state::z] = 100;
  std::vector<GliderState<double>> ref;
  fly_open_loop(plant_still, x0, 200,
                [&](double, const GliderState<double>& x) { ref.push_back(x); });
  GliderState<double> x0m = x0;
  const auto c0 = Ocean::in_body(moving.ocean.motion(0, 0, 100), x0[state::theta]);
  x0m[state::v1] += c0.u1;
  x0m[state::v3] += c0.u3;
  std::size_t k = 0;
  double theta_span = 0, worst = 0, worst_x = 0;
  fly_open_loop(plant_moving, x0m, 200, [&](double t, const GliderState<double>& x) {
    const GliderState<double>& r = ref[k++];
    const GliderState<double> xw = plant_moving.through_water(t, x);
    for (int i : {state::theta, state::omega2, state::v1, state::v3, state::r_p1, state::r_p1_dot,
                  state::m_b, state::z})
      worst = std::max(worst, std::abs(xw[i] - r[i]));
    worst_x = std::max(worst_x, std::abs(x[state::x] - r[state::x] - U * t));
    theta_span = std::max(theta_span, std::abs(x[state::theta] - x0[state::theta]));
  });
  CHECK(theta_span > 3 * kPi / 180);  // the hull did pitch: the current turned in body axes
  CHECK(worst < 1e-9);
  CHECK(worst_x < 1e-9);
  // Pointwise: at a pitch rate, the over-ground acceleration is the still-water one of the
  // relative state plus the turning of the current in body axes, dc/dt = (-omega2 c3, omega2 c1).
  GliderState<double> xr = x0;
  xr[state::omega2] = 0.02;
  GliderState<double> xm = xr;
  const auto c = Ocean::in_body(moving.ocean.motion(0, 0, 100), xr[state::theta]);
  xm[state::v1] += c.u1;
  xm[state::v3] += c.u3;
  const aug::GliderInput<double> u0(0.01, 0.0);
  const auto dr = plant_still.derivative(0, xr, u0), dm = plant_moving.derivative(0, xm, u0);
  CHECK(dm[state::v1] == Approx(dr[state::v1] - 0.02 * c.u3).margin(1e-14));
  CHECK(dm[state::v3] == Approx(dr[state::v3] + 0.02 * c.u1).margin(1e-14));
  CHECK(dm[state::omega2] == Approx(dr[state::omega2]).margin(1e-14));
  CHECK(dm[state::x] == Approx(dr[state::x] + U).margin(1e-14));
}

TEST_CASE("ocean: a sheared current is read at the hull's depth", "[sim][ocean][current]") {
  GliderWorld shear;
  shear.ocean.current.table = {{0, 0.0}, {100, 0.3}};
  REQUIRE(shear.ocean.validate().ok());
  double s = 0;
  CHECK(shear.ocean.current.at(50, &s) == Approx(0.15));
  CHECK(s == Approx(0.003));
  CHECK(shear.ocean.current.at(-5, &s) == 0);
  CHECK(s == 0);
  CHECK(shear.ocean.current.at(500) == Approx(0.3));
  // A steady shear without vertical water motion: no fluid acceleration, so the hull at depth z
  // feels exactly a uniform current of u_c(z).
  GliderWorld uniform;
  uniform.ocean.current.uniform = 0.15;
  const GliderParameters<double> p;
  const GliderPlant ps(p, shear), pu(p, uniform);
  GliderState<double> x = dive_trim();
  x[state::z] = 50;
  x[state::omega2] = 0.01;
  const aug::GliderInput<double> u(0.1, -0.002);
  CHECK((ps.derivative(3, x, u) - pu.derivative(3, x, u)).norm() == Approx(0).margin(1e-15));
  // Flying down through the shear the glider is carried along: its drift over ground follows
  // the current at its depth, within the through-water transient.
  GliderState<double> x0 = dive_trim();
  x0[state::z] = 1;
  double x_end = 0, z_end = 0, drift = 0, t_prev = 0;
  GliderWorld still;
  const GliderPlant plant_still(p, still);
  std::vector<double> x_still;
  fly_open_loop(plant_still, x0, 300,
                [&](double, const GliderState<double>& xs) { x_still.push_back(xs[state::x]); });
  std::size_t k = 0;
  double x_diff = 0;
  fly_open_loop(ps, x0, 300, [&](double t, const GliderState<double>& xs) {
    drift += shear.ocean.current.at(xs[state::z]) * (t - t_prev);
    t_prev = t;
    x_end = xs[state::x];
    z_end = xs[state::z];
    x_diff = x_end - x_still[k++];
  });
  CHECK(z_end > 20);
  CHECK(drift > 5);
  CHECK(x_diff == Approx(drift).epsilon(0.1));
}

TEST_CASE("ocean: surface-wave orbital velocity decays as exp(-k z), seeded phase",
          "[sim][ocean][waves]") {
  aug::sim::SurfaceWave w;
  w.amplitude = 0.5;
  w.period = 8;
  w.phase = aug::sim::seeded_phase(3);
  const double omega = 2 * kPi / 8, k = omega * omega / 9.81;
  double o0[4], o1[4], o2[4];
  w.at(10, 0, 0, o0);
  w.at(10, 0, 1 / k, o1);
  CHECK(std::hypot(o0[0], o0[1]) == Approx(0.5 * omega));  // circular orbits at the surface
  CHECK(std::hypot(o1[0], o1[1]) == Approx(0.5 * omega / std::exp(1.0)));
  // The accelerations are the time derivatives of the velocities.
  w.at(10 + 1e-5, 0, 1 / k, o2);
  CHECK((o2[0] - o1[0]) / 1e-5 == Approx(o1[2]).epsilon(1e-4));
  CHECK((o2[1] - o1[1]) / 1e-5 == Approx(o1[3]).epsilon(1e-4));
  Ocean o;
  o.waves = w;
  REQUIRE(o.validate().ok());
  CHECK(o.moving());
  o.waves.period = 0.5;
  CHECK(std::string(o.validate().error().field) == "ocean.waves.period");
}
