#pragma once
// The ocean the plant flies in (part of the simulated world, never of the controller; equations
// in docs/model.md, "Ocean"): the water density as a function of depth and time, the hull's
// compressibility and thermal expansion, and a vertical water velocity. It acts on the plant in
// two ways only:
//  - the displaced-fluid mass the plant sees at (t, z):
//        m_df(t, z) = rho(t, z) V_hull(z),  V_hull(z) = V0 (1 - kappa p(z)) (1 + beta dT(z)),
//    V0 = m_df / rho_ref (the plant's m_df is its displaced mass at the reference density);
//  - the water's velocity, which the hydrodynamic forces see (GliderModel's WaterVelocity).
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

  /// Whether the ocean differs from still water of the reference density (else the plant runs
  /// exactly as without one).
  bool active() const noexcept {
    return profile != DensityProfile::constant || change_rho != 0 || compressibility != 0 ||
           (thermal_expansion != 0 && d_temperature != 0) || vertical.amplitude != 0;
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

  /// The vertical water velocity at (t, z) [m/s], down positive.
  double w(double t, double z) const noexcept { return vertical.at(t, z); }

  /// The water's velocity (0, w) of the inertial frame in the body axes of a hull at pitch theta.
  static WaterVelocity<double> in_body(double w, double theta) noexcept {
    return {-w * std::sin(theta), w * std::cos(theta)};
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
    if (!positive(v.wavelength))
      return Error{"ocean.vertical_velocity.wavelength", "must be > 0", v.wavelength};
    if (!std::isfinite(v.period) || v.period < 0)
      return Error{"ocean.vertical_velocity.period", "must be >= 0 (0: frozen)", v.period};
    if (!std::isfinite(v.phase)) return Error{"ocean.vertical_velocity.phase", "must be finite"};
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
