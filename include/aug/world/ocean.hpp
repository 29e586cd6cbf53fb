// SPDX-License-Identifier: MIT
#pragma once
// The ocean the plant flies in (part of the simulated world, never of the controller; equations
// in docs/model.md, "Ocean"): the water density as a function of depth and time, the hull's
// compressibility and thermal expansion, and a vertical water velocity. It acts on the plant in
// two ways only:
//  - the displaced-fluid mass the plant sees at (t, z):
//        m_df(t, z) = rho(t, z) V_hull(z),  V_hull(z) = V0 (1 - kappa p(z)) (1 + beta dT(z)),
//    V0 = m_df / rho_ref (the plant's m_df is its displaced mass at the reference density);
//  - the water's velocity (a vertical internal-wave field, a horizontal current u_c(z), surface
//    waves' orbital velocity) and its acceleration, which the hydrodynamic forces see
//    (GliderModel's WaterVelocity; docs/model.md "Currents and waves").
// The default ocean is still water of the reference density: m_df unchanged, no current.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "aug/core/result.hpp"
#include "aug/model/glider.hpp"

namespace aug::sim {

enum class DensityProfile { constant, thermocline, table };

/// One point of a piecewise-linear density table.
struct DensityPoint {
  double depth = 0;  ///< [m], down positive
  double rho = 0;    ///< [kg/m^3]
};

/// Vertical water velocity w(z, t) = amplitude sin(k z - omega t + phase), down positive:
/// an internal-wave-like oscillation in depth and time (k = 2 pi / wavelength,
/// omega = 2 pi / period; period 0: a standing pattern in depth).
struct VerticalVelocity {
  double amplitude = 0;     ///< [m/s]; 0: no vertical velocity
  double wavelength = 100;  ///< vertical wavelength [m]
  double period = 600;      ///< [s]; 0: frozen in time
  double phase = 0;         ///< [rad]

  double at(double t, double z) const noexcept {
    if (amplitude == 0) return 0;
    constexpr double two_pi = 6.28318530717958647692;
    const double omega = period > 0 ? two_pi / period : 0.0;
    return amplitude * std::sin(two_pi / wavelength * z - omega * t + phase);
  }
};

/// One point of a piecewise-linear current profile.
struct CurrentPoint {
  double depth = 0;  ///< [m], down positive
  double u = 0;      ///< [m/s] along +x (the glider's heading)
};

/// A horizontal current u_c(z) along x: uniform, or piecewise linear in depth through `table`
/// (constant beyond its ends). Steady: it does not change in time.
struct HorizontalCurrent {
  double uniform = 0;                 ///< [m/s] (when the table is empty)
  std::vector<CurrentPoint> table{};  ///< depth increasing

  bool active() const noexcept { return uniform != 0 || !table.empty(); }
  /// u_c(z) [m/s] and its shear du_c/dz [1/s].
  double at(double z, double* shear = nullptr) const noexcept {
    if (shear) *shear = 0;
    if (table.empty()) return uniform;
    if (z <= table.front().depth) return table.front().u;
    if (z >= table.back().depth) return table.back().u;
    std::size_t i = 1;
    while (table[i].depth < z)
      ++i;
    const CurrentPoint &a = table[i - 1], &b = table[i];
    const double slope = (b.u - a.u) / (b.depth - a.depth);
    if (shear) *shear = slope;
    return a.u + slope * (z - a.depth);
  }
};

/// Deep-water linear surface waves travelling along +x: orbital velocity
///   u = a omega e^(-k z) cos(k x - omega t + phase),  w = -a omega e^(-k z) sin(...)  (down +)
/// with omega = 2 pi / period and the dispersion relation k = omega^2 / g.
struct SurfaceWave {
  double amplitude = 0;  ///< [m] half the wave height; 0: no waves
  double period = 8;     ///< [s]
  double phase = 0;      ///< [rad]
  double g = 9.81;       ///< [m/s^2] of the dispersion relation

  /// (u, w, du/dt, dw/dt) at (t, x, z) [m/s, m/s^2].
  void at(double t, double x, double z, double out[4]) const noexcept {
    constexpr double two_pi = 6.28318530717958647692;
    const double omega = two_pi / period, k = omega * omega / g;
    const double amp = amplitude * omega * std::exp(-k * std::max(z, 0.0));
    const double ph = k * x - omega * t + phase, c = std::cos(ph), s = std::sin(ph);
    out[0] = amp * c;
    out[1] = -amp * s;
    out[2] = amp * omega * s;  // d/dt cos(k x - omega t) = omega sin
    out[3] = amp * omega * c;
  }
};

/// The water's velocity and material acceleration in the inertial frame (x forward, z down).
struct WaterMotion {
  double u = 0, w = 0;      ///< [m/s]
  double a_u = 0, a_w = 0;  ///< Du/Dt, Dw/Dt [m/s^2]
};

struct Ocean {
  static constexpr double kPi = 3.14159265358979323846;
  /// The reference density [kg/m^3]: the plant's m_df is its displaced mass in water of this
  /// density at the surface; the constant profile's density.
  double rho_ref = 1025;
  DensityProfile profile = DensityProfile::constant;
  // thermocline: rho(z) = rho_surface + d_rho / 2 (1 + tanh((z - z_c) / width))
  double rho_surface = 1025;          ///< [kg/m^3]
  double d_rho = 0;                   ///< density increase across the thermocline [kg/m^3]
  double z_c = 50;                    ///< thermocline depth [m]
  double width = 10;                  ///< thermocline half-thickness [m]
  std::vector<DensityPoint> table{};  ///< table: piecewise linear, constant beyond the ends
  // A change in time: + change_rho, ramped linearly from change_start over change_duration
  // (0: a step), added at every depth.
  double change_rho = 0;       ///< [kg/m^3]
  double change_start = 0;     ///< [s]
  double change_duration = 0;  ///< [s]
  /// Hull compressibility kappa [1/Pa]: V shrinks by kappa p, p = rho_ref g z (z > 0).
  double compressibility = 0;
  /// Hull thermal expansion beta [1/K] of a temperature change dT(z) = d_temperature / 2
  /// (1 + tanh((z - z_c) / width)) (the thermocline's shape; d_temperature < 0: colder below).
  double thermal_expansion = 0;
  double d_temperature = 0;  ///< [K] temperature change across the thermocline
  VerticalVelocity vertical{};
  HorizontalCurrent current{};
  SurfaceWave waves{};

  /// Whether the water moves (else the plant sees still water exactly).
  bool moving() const noexcept {
    return vertical.amplitude != 0 || current.active() || waves.amplitude != 0;
  }
  /// Whether the ocean differs from still water of the reference density (else the plant runs
  /// exactly as without one).
  bool active() const noexcept {
    return profile != DensityProfile::constant || change_rho != 0 || compressibility != 0 ||
           (thermal_expansion != 0 && d_temperature != 0) || moving();
  }

  /// The density at depth z [m] and time t [s].
  double rho(double t, double z) const noexcept {
    double r = rho_ref;
    if (profile == DensityProfile::thermocline) {
      r = rho_surface + 0.5 * d_rho * (1 + std::tanh((z - z_c) / width));
    } else if (profile == DensityProfile::table && !table.empty()) {
      if (z <= table.front().depth) {
        r = table.front().rho;
      } else if (z >= table.back().depth) {
        r = table.back().rho;
      } else {
        std::size_t i = 1;
        while (table[i].depth < z)
          ++i;
        const DensityPoint &a = table[i - 1], &b = table[i];
        r = a.rho + (b.rho - a.rho) * (z - a.depth) / (b.depth - a.depth);
      }
    }
    if (change_rho != 0 && t > change_start) {
      const double f =
          change_duration > 0 ? std::min(1.0, (t - change_start) / change_duration) : 1.0;
      r += change_rho * f;
    }
    return r;
  }

  /// Hull volume relative to V0 = m_df / rho_ref at depth z.
  double volume_factor(double z, double g) const noexcept {
    double f = 1;
    if (compressibility != 0) f *= 1 - compressibility * rho_ref * g * std::max(z, 0.0);
    if (thermal_expansion != 0 && d_temperature != 0)
      f *= 1 + thermal_expansion * 0.5 * d_temperature * (1 + std::tanh((z - z_c) / width));
    return f;
  }

  /// The displaced-fluid mass at (t, z) of a hull displacing m_df_ref at the reference density.
  double m_df(double m_df_ref, double t, double z, double g) const noexcept {
    return m_df_ref * (rho(t, z) / rho_ref) * volume_factor(z, g);
  }

  /// The internal-wave vertical water velocity at (t, z) [m/s], down positive.
  double w(double t, double z) const noexcept { return vertical.at(t, z); }

  /// The water's velocity and material acceleration at (t, x, z): the internal wave, the current
  /// and the surface waves added. Du/Dt keeps d/dt of the waves and the advection of the current's
  /// shear by the vertical water velocity; the waves' own advection (second order in their
  /// amplitude) is left out.
  WaterMotion motion(double t, double x, double z) const noexcept {
    WaterMotion m;
    if (vertical.amplitude != 0) {
      constexpr double two_pi = 6.28318530717958647692;
      const VerticalVelocity& v = vertical;
      const double omega = v.period > 0 ? two_pi / v.period : 0.0, k = two_pi / v.wavelength;
      const double ph = k * z - omega * t + v.phase;
      m.w = v.amplitude * std::sin(ph);
      m.a_w = v.amplitude * std::cos(ph) * (-omega + k * m.w);  // dw/dt + w dw/dz
    }
    if (waves.amplitude != 0) {
      double o[4];
      waves.at(t, x, z, o);
      m.u += o[0];
      m.w += o[1];
      m.a_u += o[2];
      m.a_w += o[3];
    }
    if (current.active()) {
      double shear = 0;
      m.u += current.at(z, &shear);
      m.a_u += m.w * shear;  // a steady current advected by the vertical water velocity
    }
    return m;
  }

  /// The water's velocity (0, w) of the inertial frame in the body axes of a hull at pitch theta.
  static WaterVelocity<double> in_body(double w, double theta) noexcept {
    return {-w * std::sin(theta), w * std::cos(theta)};
  }
  /// The water's velocity (u, w) and acceleration in body axes (x1 = (cos, -sin) theta in (x, z)).
  static WaterVelocity<double> in_body(const WaterMotion& m, double theta) noexcept {
    const double c = std::cos(theta), s = std::sin(theta);
    WaterVelocity<double> b;
    b.u1 = m.u * c - m.w * s;
    b.u3 = m.u * s + m.w * c;
    b.a1 = m.a_u * c - m.a_w * s;
    b.a3 = m.a_u * s + m.a_w * c;
    return b;
  }

  [[nodiscard]] Status validate() const noexcept {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (!positive(rho_ref)) return Error{"ocean.rho", "must be > 0", rho_ref};
    if (profile == DensityProfile::thermocline) {
      if (!positive(rho_surface)) return Error{"ocean.rho_surface", "must be > 0", rho_surface};
      if (!std::isfinite(d_rho) || !(rho_surface + std::min(d_rho, 0.0) > 0))
        return Error{"ocean.d_rho", "must leave the density > 0", d_rho};
      if (!std::isfinite(z_c)) return Error{"ocean.z_c", "must be finite", z_c};
      if (!positive(width)) return Error{"ocean.width", "must be > 0", width};
    }
    if (profile == DensityProfile::table) {
      if (table.size() < 2)
        return Error{"ocean.density", "the table needs at least 2 points", double(table.size())};
      for (std::size_t i = 0; i < table.size(); ++i) {
        if (!std::isfinite(table[i].depth))
          return Error{"ocean.density.depth", "must be finite", table[i].depth};
        if (!positive(table[i].rho)) return Error{"ocean.density.rho", "must be > 0", table[i].rho};
        if (i > 0 && !(table[i].depth > table[i - 1].depth))
          return Error{"ocean.density.depth", "must increase down the table", table[i].depth};
      }
    }
    if (!std::isfinite(change_rho)) return Error{"ocean.change_rho", "must be finite", change_rho};
    if (!std::isfinite(change_start) || change_start < 0)
      return Error{"ocean.change_start", "must be >= 0", change_start};
    if (!std::isfinite(change_duration) || change_duration < 0)
      return Error{"ocean.change_duration", "must be >= 0", change_duration};
    if (!std::isfinite(compressibility) || compressibility < 0 || compressibility > 1e-7)
      return Error{"ocean.compressibility", "must be in [0, 1e-7] 1/Pa", compressibility};
    if (!std::isfinite(thermal_expansion) || std::abs(thermal_expansion) > 1e-2)
      return Error{"ocean.thermal_expansion", "must be in [-1e-2, 1e-2] 1/K", thermal_expansion};
    if (!std::isfinite(d_temperature) || std::abs(d_temperature) > 50)
      return Error{"ocean.d_temperature", "must be within +-50 K", d_temperature};
    if (thermal_expansion != 0 && d_temperature != 0 && !positive(width))
      return Error{"ocean.width", "must be > 0", width};
    const VerticalVelocity& v = vertical;
    if (!std::isfinite(v.amplitude) || std::abs(v.amplitude) > 1)
      return Error{"ocean.vertical_velocity.amplitude", "must be within +-1 m/s", v.amplitude};
    // Internal waves are metres long and minutes slow; 2 pi / 1e-308 would overflow to inf.
    if (!(std::isfinite(v.wavelength) && v.wavelength >= 1))
      return Error{"ocean.vertical_velocity.wavelength", "must be >= 1 m", v.wavelength};
    if (!std::isfinite(v.period) || !(v.period == 0 || v.period >= 1))
      return Error{"ocean.vertical_velocity.period", "must be 0 (frozen) or >= 1 s", v.period};
    if (!std::isfinite(v.phase)) return Error{"ocean.vertical_velocity.phase", "must be finite"};
    const HorizontalCurrent& c = current;
    if (!std::isfinite(c.uniform) || std::abs(c.uniform) > 3)
      return Error{"ocean.current.u", "must be within +-3 m/s", c.uniform};
    if (c.table.size() == 1)
      return Error{"ocean.current.profile", "a profile needs at least 2 points", 1.0};
    for (std::size_t i = 0; i < c.table.size(); ++i) {
      if (!std::isfinite(c.table[i].depth))
        return Error{"ocean.current.profile.depth", "must be finite", c.table[i].depth};
      if (!std::isfinite(c.table[i].u) || std::abs(c.table[i].u) > 3)
        return Error{"ocean.current.profile.u", "must be within +-3 m/s", c.table[i].u};
      if (i > 0 && !(c.table[i].depth > c.table[i - 1].depth))
        return Error{"ocean.current.profile.depth", "must increase down the profile",
                     c.table[i].depth};
    }
    const SurfaceWave& sw = waves;
    if (!std::isfinite(sw.amplitude) || sw.amplitude < 0 || sw.amplitude > 10)
      return Error{"ocean.waves.amplitude", "must be in [0, 10] m", sw.amplitude};
    if (!std::isfinite(sw.period) || !(sw.period >= 1) || sw.period > 30)
      return Error{"ocean.waves.period", "must be in [1, 30] s", sw.period};
    if (!std::isfinite(sw.phase)) return Error{"ocean.waves.phase", "must be finite"};
    return Ok{};
  }
};

/// The phase drawn from a seed, uniform in [0, 2 pi) (splitmix64: the same on every platform).
inline double seeded_phase(std::uint64_t seed) noexcept {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * (1.0 / 9007199254740992.0) * 2 * Ocean::kPi;
}

}  // namespace aug::sim
