// SPDX-License-Identifier: MIT
#pragma once
// The flight-model mode of the plant (docs/model.md "Prescribed pitch"; docs/field-validation.md):
// the glider's translational dynamics (v1, v3, x, z) driven by a measured pitch history and a
// measured buoyancy, integrated with the project's RK4, and beside it the steady-state glide
// relations at the same inputs. One FlightInput per record sample; vectors are sized up front
// (sim layer), the per-sample path allocates nothing.

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "aug/model/glider.hpp"
#include "aug/model/prescribed_pitch.hpp"
#include "aug/model/slocum_polar.hpp"
#include "aug/model/steady_glide.hpp"
#include "aug/sim/rk4.hpp"

namespace aug::sim {

/// What the record gives at one sample (filtered pitch and its derivatives).
struct FlightInput {
  double t = 0;           ///< [s]
  double p = 0;           ///< gauge pressure [Pa]
  double theta = 0;       ///< pitch [rad]
  double omega2 = 0;      ///< pitch rate [rad/s]
  double omega2_dot = 0;  ///< pitch acceleration [rad/s^2]
  double V_bp = 0;        ///< buoyancy-engine volume [m^3], + buoyant
  double rho = 1025;      ///< in-situ density [kg/m^3]
};

/// A glider flown with the pitch imposed: the model's masses (m_h + m_p + m_b is the vehicle's
/// mass, the moving mass held at r_p1 = 0), the Slocum polar at the local density, and the hull
/// volume V_g shrinking with pressure: m_df = rho (V_g (1 - kappa p) + V_bp).
struct FlightVehicle {
  GliderParameters<double> glider{};
  double m_b = 1;  ///< ballast mass (constant: the buoyancy engine changes volume) [kg]
  SlocumPolar<double> polar{};
  double lift_factor = 1;  ///< multiplies the lift slope a_w + a_h [-]
  double V_g = 0.0697;     ///< hull volume at zero gauge pressure [m^3]
  double kappa = 5e-10;    ///< hull compressibility [1/Pa]

  double mass() const noexcept { return glider.m_h + glider.m_p + m_b; }
  /// The model's parameters at this sample's water: m_df and the polar at rho.
  GliderParameters<double> at(const FlightInput& in) const noexcept {
    GliderParameters<double> p = glider;
    p.m_df = in.rho * (V_g * (1 - kappa * in.p) + in.V_bp);
    p.hydro = polar.to_hydrodynamics(in.rho, glider.hydro);
    p.hydro.K_L *= lift_factor;
    return p;
  }
  double m_em(const FlightInput& in) const noexcept { return mass() - at(in).m_df; }
};

/// Modelled flight at each sample.
struct FlightTrace {
  std::vector<double> V, alpha, z_dot, z;
  void resize(std::size_t n) {
    V.assign(n, 0.0);
    alpha.assign(n, 0.0);
    z_dot.assign(n, 0.0);
    z.assign(n, 0.0);
  }
};

/// The steady-state glide relations at every sample.
inline FlightTrace steady_flight(const std::vector<FlightInput>& in, const FlightVehicle& v) {
  FlightTrace out;
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const GliderParameters<double> p = v.at(in[i]);
    const SteadyGlide<double> s = steady_glide(p.hydro, v.mass() - p.m_df, p.g, in[i].theta);
    out.V[i] = s.V;
    out.alpha[i] = s.alpha;
    out.z_dot[i] = s.z_dot();
    out.z[i] = in[i].p / (in[i].rho * p.g);
  }
  return out;
}

/// Options of the dynamic run.
struct DynamicFlightOptions {
  double max_step = 0.5;            ///< RK4 step bound [s]
  double surface_pressure = 0.5e4;  ///< at or above the surface below this gauge pressure [Pa]
};

/// The dynamic flight model: (v1, v3, x, z) integrated sample to sample by `advance(sys, y, t0,
/// t1)` (a plant integrator: the system shape of sim::Rk4 and sim::CvodeStepper; false stops the
/// run, the rest of the trace stays 0), the inputs linear in time between samples; at the
/// surface (p < surface_pressure) the glider is at rest.
template <class Advance>
FlightTrace dynamic_flight(const std::vector<FlightInput>& in, const FlightVehicle& v,
                           const DynamicFlightOptions& o, Advance&& advance) {
  using Y = Eigen::Vector4d;  // v1, v3, x, z
  FlightTrace out;
  out.resize(in.size());
  if (in.empty()) return out;
  Y y(0, 0, 0, in[0].p / (in[0].rho * v.glider.g));
  const auto record = [&](std::size_t i) {
    const double V = std::hypot(y[0], y[1]);
    out.V[i] = V;
    out.alpha[i] = V > 0 ? std::atan2(y[1], y[0]) : 0.0;
    out.z_dot[i] = -y[0] * std::sin(in[i].theta) + y[1] * std::cos(in[i].theta);
    out.z[i] = y[3];
  };
  for (std::size_t i = 0;; ++i) {
    if (in[i].p < o.surface_pressure) {
      y[0] = y[1] = 0;
      y[3] = in[i].p / (in[i].rho * v.glider.g);
    }
    record(i);
    if (i + 1 == in.size()) break;
    const FlightInput& a = in[i];
    const FlightInput& b = in[i + 1];
    const double span = b.t - a.t;
    const auto sys = [&](const Y& s, Y& ds, double t) {
      const double f = span > 0 ? (t - a.t) / span : 0.0;
      FlightInput m;
      m.p = a.p + f * (b.p - a.p);
      m.theta = a.theta + f * (b.theta - a.theta);
      m.omega2 = a.omega2 + f * (b.omega2 - a.omega2);
      m.omega2_dot = a.omega2_dot + f * (b.omega2_dot - a.omega2_dot);
      m.V_bp = a.V_bp + f * (b.V_bp - a.V_bp);
      m.rho = a.rho + f * (b.rho - a.rho);
      const GliderModel<double> model(v.at(m));
      GliderState<double> x = GliderState<double>::Zero();
      x[state::theta] = m.theta;
      x[state::omega2] = m.omega2;
      x[state::v1] = s[0];
      x[state::v3] = s[1];
      x[state::m_b] = v.m_b;
      x[state::x] = s[2];
      x[state::z] = s[3];
      const TranslationalRates<double> r = prescribed_pitch_rates(model, x, m.omega2_dot);
      ds = Y(r.v1_dot, r.v3_dot, r.x_dot, r.z_dot);
    };
    if (span > 0 && !advance(sys, y, a.t, b.t)) break;
  }
  return out;
}

/// The dynamic flight model with the project's RK4 (steps of at most o.max_step).
inline FlightTrace dynamic_flight(const std::vector<FlightInput>& in, const FlightVehicle& v,
                                  const DynamicFlightOptions& o = {}) {
  const Rk4<Eigen::Vector4d> rk4;
  return dynamic_flight(in, v, o, [&](const auto& sys, Eigen::Vector4d& y, double t0, double t1) {
    return rk4.integrate(sys, y, t0, t1, o.max_step).ok();
  });
}

}  // namespace aug::sim
