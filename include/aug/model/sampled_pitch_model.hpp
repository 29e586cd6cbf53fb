// SPDX-License-Identifier: MIT
#pragma once
// The longitudinal glider linearised around a trim and sampled at the autopilot's period T
// (docs/autopilot-rate.md): what a pitch law running every 0.25-8 s is designed on.
//
// Two models of how the moving mass answers the position command r_c:
//  - MassModel::command_filter (ideal drives): the cascade's command filter and inner loop make
//    the mass follow r_c as r_p1_ddot = omega_f^2 (r_c - r_p1) - 2 zeta omega_f r_p1_dot
//    (aug/control/command_filter.hpp; the inner loop tracks the filter's state, taken as exact).
//    States [theta, omega2, v1, v3, r_p1, r_p1_dot].
//  - MassModel::held (servo drives): a position servo (aug/world/actuators.hpp) takes the mass to
//    r_c far faster than the pitch answers at these rates, so r_p1 = r_c is the input itself.
//    States [theta, omega2, v1, v3].
// Both get the integral of the pitch error, q[k+1] = q[k] + T (theta[k] - theta_d), as the last
// state. The linearisation is numerical (central differences of GliderModel<double>), the
// discretisation a zero-order hold. Design-time code, in double.

#include <Eigen/Core>

#include "aug/control/command_filter.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/linearize.hpp"
#include "aug/model/trim.hpp"
#include "aug/model/zero_order_hold.hpp"

namespace aug {

enum class MassModel {
  command_filter,  ///< ideal drives: the mass follows r_c through the command filter
  held,            ///< servo drives: the mass is at r_c (r_p1 is the input)
};

/// The largest model: 6 plant states and the integral. The held model uses the first 4 plant
/// states and the integral; its unused rows and columns are zero.
inline constexpr int kSampledPitchStates = 7;

/// Plant states the model keeps (4 or 6).
constexpr int plant_states(MassModel m) noexcept {
  return m == MassModel::held ? 4 : 6;
}

struct SampledPitchModel {
  using Mat = Eigen::Matrix<double, kSampledPitchStates, kSampledPitchStates>;
  using Vec = Eigen::Matrix<double, kSampledPitchStates, 1>;
  MassModel mass = MassModel::command_filter;
  int n = 7;     ///< states used: plant_states(mass) + 1 (the integral is state n - 1)
  double T = 0;  ///< sample time [s]
  Trim<double> trim{};
  /// Continuous plant around the trim: x_dot = A x + B r_c (command filter, 6 states) or the 4
  /// locked-mass states with B the effect of r_p1 (held).
  Mat A = Mat::Zero();
  Vec B = Vec::Zero();
  /// Sampled, with the integral: x[k+1] = Ad x[k] + Bd (r_c[k] - r_p1_trim), first n states.
  Mat Ad = Mat::Zero();
  Vec Bd = Vec::Zero();
};

/// Linearises `nominal` around `trim` and samples it at T (finite, > 0 [s]). For the command
/// filter model, `filter` gives omega_f and zeta (its rate limit is not part of a linear model).
inline Result<SampledPitchModel> sample_pitch_model(
    const GliderParameters<double>& nominal, const Trim<double>& trim, double T, MassModel mass,
    const control::CommandFilterParams<double>& filter = {}) noexcept {
  const Status valid = nominal.validate();
  if (!valid) return valid.error();
  if (!detail::is_finite(T) || !(T > 0))
    return Error{"T", "sample time must be positive and finite [s]", T};
  if (mass == MassModel::command_filter) {
    const Status fv = filter.validate();
    if (!fv) return fv.error();
  }
  const GliderModel<double> m(nominal);
  const GliderState<double> x0 = trim.state();
  const double w2 = filter.omega_f * filter.omega_f, c = 2 * filter.zeta * filter.omega_f;
  constexpr int idx[6] = {state::theta, state::omega2, state::v1,
                          state::v3,    state::r_p1,   state::r_p1_dot};
  SampledPitchModel s;
  s.mass = mass;
  s.T = T;
  s.trim = trim;
  const double h = 1e-6;
  if (mass == MassModel::command_filter) {
    // y = the 6 states, r_c the input; w1 from the filter law.
    auto f = [&](const Eigen::Matrix<double, 6, 1>& y, double r_c) {
      GliderState<double> x = x0;
      for (int i = 0; i < 6; ++i)
        x[idx[i]] = y[i];
      const double w1 = w2 * (r_c - y[4]) - c * y[5];
      const GliderState<double> dx = m.derivative(0, x, GliderInput<double>(w1, 0.0));
      Eigen::Matrix<double, 6, 1> d;
      for (int i = 0; i < 6; ++i)
        d[i] = dx[idx[i]];
      return d;
    };
    Eigen::Matrix<double, 6, 1> y0;
    for (int i = 0; i < 6; ++i)
      y0[i] = x0[idx[i]];
    const double r0 = trim.r_p1;
    s.A.topLeftCorner<6, 6>() = numerical_jacobian<6>(
        [&](const Eigen::Matrix<double, 6, 1>& y) { return f(y, r0); }, y0, h);
    s.B.head<6>() = (f(y0, r0 + h) - f(y0, r0 - h)) / (2 * h);
    const auto d = zero_order_hold<double, 6, 1>(s.A.topLeftCorner<6, 6>(), s.B.head<6>(), T);
    if (!d) return d.error();
    s.Ad.topLeftCorner<6, 6>() = d.value().Ad;
    s.Bd.head<6>() = d.value().Bd;
  } else {
    // [theta, omega2, v1, v3] with the mass locked, r_p1 its input.
    s.A.topLeftCorner<4, 4>() = locked_mass_jacobian(m, x0);
    auto f = [&](double r) {
      GliderState<double> x = x0;
      x[state::r_p1] = r;
      const GliderState<double> dx = m.derivative(0, x, GliderInput<double>::Zero());
      Eigen::Vector4d y;
      for (int i = 0; i < 4; ++i)
        y[i] = dx[idx[i]];
      return y;
    };
    const double r0 = trim.r_p1;
    s.B.head<4>() = (f(r0 + h) - f(r0 - h)) / (2 * h);
    const auto d = zero_order_hold<double, 4, 1>(Eigen::Matrix4d(s.A.topLeftCorner<4, 4>()),
                                                 Eigen::Vector4d(s.B.head<4>()), T);
    if (!d) return d.error();
    s.Ad.topLeftCorner<4, 4>() = d.value().Ad;
    s.Bd.head<4>() = d.value().Bd;
  }
  const int np = plant_states(mass);
  s.n = np + 1;
  s.Ad(np, 0) = T;  // q[k+1] = q[k] + T (theta[k] - theta_d)
  s.Ad(np, np) = 1;
  if (!s.Ad.allFinite() || !s.Bd.allFinite())
    return Error{"trim", "sampled model not finite (check the trim)", trim.theta};
  return s;
}

}  // namespace aug
