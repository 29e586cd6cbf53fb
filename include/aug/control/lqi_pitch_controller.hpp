// SPDX-License-Identifier: MIT
#pragma once
// Discrete LQ pitch law with integral action, run at the autopilot's own sample time T
// (0.25-8 s; docs/autopilot-rate.md). Designed on the sampled longitudinal model
// (aug/model/sampled_pitch_model.hpp): with the deviation from the trim
//   x = [theta - theta_d, omega2 - theta_d_dot, v1 - v1*, v3 - v3*, r_p1 - r_p1*, r_p1_dot, q],
//   q[k+1] = q[k] + T (theta[k] - theta_d)   (the integral of the pitch error [rad s]),
// the command is r_c = r_p1* - K x, clamped to the rail |r_c| <= r_p1_max, with K from the
// discrete Riccati equation for the cost sum x'Qx + r (r_c - r_p1*)^2, Q = diag(q_theta, q_omega,
// 0, 0, 0, 0, q_integral). The integrator gives zero steady-state pitch error under a constant
// moment error (hydrodynamics, trim, ballast offset) that a pure state feedback would leave.
//
// The output is the moving-mass position command r_c, what the cascade's outer loop hands to
// its command filter and inner loop (cascade_controller.hpp), so this law can take the outer
// loop's place; with servo drives r_c is the drive's setpoint. The held model ignores r_p1 and
// r_p1_dot (its K has zeros there). A servo drive that moves at a constant speed reaches only
// drive_reach = T x speed in a cycle: the command is also kept within that of the measured mass,
// so that the held model's r_p1[k+1] = r_c[k] stays true. Anti-windup: the integral is frozen
// while r_c is at the rail or the reach and integrating would push it further; an optional dead
// zone stops the integral for |theta - theta_d| <= integral_dead_zone (a servo's position deadband
// otherwise makes the integral hunt around it).

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <complex>
#include <limits>

#include "aug/control/discrete_riccati.hpp"
#include "aug/control/held_sample.hpp"
#include "aug/control/references.hpp"
#include "aug/model/sampled_pitch_model.hpp"

namespace aug::control {

/// What the design needs: the plant model and trim, the sample time, the weights, the rail.
struct LqiDesign {
  double T = 1.0;                      ///< sample time [s]
  GliderParameters<double> nominal{};  ///< the controller's model
  Trim<double> trim{};                 ///< operating point (compute_trim)
  MassModel mass = MassModel::command_filter;
  CommandFilterParams<double> filter{};  ///< omega_f, zeta of the command filter model
  double q_theta = 1e3;                  ///< weight on (theta - theta_d)^2 [1/rad^2]
  double q_omega = 0.0;                  ///< weight on omega2^2 [s^2/rad^2]
  double q_integral = 1e3;               ///< weight on q^2 [1/(rad s)^2]
  double r = 1e2;                        ///< weight on (r_c - r_p1*)^2 [1/m^2]
  double r_p1_max = 0.1;                 ///< rail |r_c| <= r_p1_max [m]
  double integral_dead_zone = 0.0;       ///< no integration for |e| <= this [rad]
  /// With a constant-speed servo drive: the farthest the mass moves in one cycle, T times the
  /// drive's speed [m]; the command stays within it of the measured mass. 0: no such limit.
  double drive_reach = 0.0;
};

template <class Scalar>
struct LqiPitchParams {
  using Gain = Eigen::Matrix<Scalar, 1, kSampledPitchStates>;
  Scalar T = Scalar(1);  ///< sample time: the integral advances by T e per update() [s]
  /// Gains on x (header): [m/rad, m s/rad, m s/m, m s/m, m/m, m s/m, m/(rad s)].
  Gain K = Gain::Zero();
  Scalar v1_trim{};               ///< body-x speed of the trim [m/s]
  Scalar v3_trim{};               ///< body-z speed of the trim [m/s]
  Scalar r_p1_trim{};             ///< mass position of the trim [m]
  Scalar r_p1_max = Scalar(0.1);  ///< rail [m]
  Scalar integral_dead_zone{};    ///< [rad], 0: none
  Scalar drive_reach{};           ///< |r_c - r_p1| <= this [m], 0: none (a servo's cycle)

  Status validate() const noexcept {
    using aug::detail::is_finite;
    if (!is_finite(T) || !(T > Scalar(0)))
      return Error{"T", "sample time must be positive and finite [s]", static_cast<double>(T)};
    for (int i = 0; i < kSampledPitchStates; ++i)
      if (!is_finite(K[i])) return Error{"K", "gain must be finite", static_cast<double>(i)};
    if (!is_finite(v1_trim)) return Error{"v1_trim", "must be finite", double(v1_trim)};
    if (!is_finite(v3_trim)) return Error{"v3_trim", "must be finite", double(v3_trim)};
    if (!is_finite(r_p1_max) || !(r_p1_max > Scalar(0)))
      return Error{"r_p1_max", "rail must be positive and finite", static_cast<double>(r_p1_max)};
    if (!is_finite(r_p1_trim) || !(r_p1_trim <= r_p1_max && r_p1_trim >= -r_p1_max))
      return Error{"r_p1_trim", "trim mass position must lie on the rail",
                   static_cast<double>(r_p1_trim), true, static_cast<double>(r_p1_max)};
    if (!is_finite(integral_dead_zone) || integral_dead_zone < Scalar(0))
      return Error{"integral_dead_zone", "must be >= 0 and finite",
                   static_cast<double>(integral_dead_zone)};
    if (!is_finite(drive_reach) || drive_reach < Scalar(0))
      return Error{"drive_reach", "must be >= 0 and finite [m]", static_cast<double>(drive_reach)};
    return Ok{};
  }
};

/// The design's result: the parameters, the model they were designed on and its closed loop.
template <class Scalar>
struct LqiDesignResult {
  LqiPitchParams<Scalar> params{};
  SampledPitchModel model{};
  /// Poles of Ad - Bd K (first model.n used; |z| < 1).
  Eigen::Matrix<std::complex<double>, kSampledPitchStates, 1> poles =
      Eigen::Matrix<std::complex<double>, kSampledPitchStates, 1>::Zero();
  double spectral_radius = 0;
  int riccati_iterations = 0;
};

namespace detail {
// The Riccati solution of the n-state model (7: command filter, 5: held), its gain written into
// the 7-state layout (the held model has no r_p1, r_p1_dot entries) and its closed-loop poles.
template <int n, class Scalar>
Status lqi_riccati(const LqiDesign& d, LqiDesignResult<Scalar>& out,
                   Eigen::Matrix<double, 1, kSampledPitchStates>& K) noexcept {
  const SampledPitchModel& m = out.model;
  const Eigen::Matrix<double, n, n> Ad = m.Ad.template topLeftCorner<n, n>();
  const Eigen::Matrix<double, n, 1> Bd = m.Bd.template head<n>();
  Eigen::Matrix<double, n, n> Q = Eigen::Matrix<double, n, n>::Zero();
  Q(0, 0) = d.q_theta;
  Q(1, 1) = d.q_omega;
  Q(n - 1, n - 1) = d.q_integral;
  const Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Constant(d.r);
  const auto s = solve_discrete_riccati<double, n, 1>(Ad, Bd, Q, R);
  if (!s) return s.error();
  const Eigen::Matrix<double, 1, n> Kn = s.value().K;
  K.setZero();
  K.template head<n - 1>() = Kn.template head<n - 1>();
  K[kSampledPitchStates - 1] = Kn[n - 1];
  const Eigen::EigenSolver<Eigen::Matrix<double, n, n>> es(
      Eigen::Matrix<double, n, n>(Ad - Bd * Kn), false);
  out.poles.template head<n>() = es.eigenvalues();
  out.spectral_radius = s.value().spectral_radius;
  out.riccati_iterations = s.value().iterations;
  return Ok{};
}
}  // namespace detail

/// Samples the model at d.T, solves the Riccati equation and returns the gains. Refuses
/// non-finite or negative weights, r <= 0 or q_integral <= 0 (the integral must be penalised to be
/// detectable), a trim off the rail, and whatever the model or the Riccati solver refuse.
template <class Scalar>
Result<LqiDesignResult<Scalar>> design_lqi(const LqiDesign& d) noexcept {
  using aug::detail::is_finite;
  if (!is_finite(d.q_theta) || d.q_theta < 0)
    return Error{"q_theta", "must be >= 0 and finite [1/rad^2]", d.q_theta};
  if (!is_finite(d.q_omega) || d.q_omega < 0)
    return Error{"q_omega", "must be >= 0 and finite [s^2/rad^2]", d.q_omega};
  if (!is_finite(d.q_integral) || !(d.q_integral > 0))
    return Error{"q_integral", "must be > 0 and finite [1/(rad s)^2]", d.q_integral};
  if (!is_finite(d.r) || !(d.r > 0)) return Error{"r", "must be > 0 and finite [1/m^2]", d.r};
  const Result<SampledPitchModel> m = sample_pitch_model(d.nominal, d.trim, d.T, d.mass, d.filter);
  if (!m) return m.error();
  LqiDesignResult<Scalar> out;
  out.model = m.value();
  Eigen::Matrix<double, 1, kSampledPitchStates> K;
  const Status solved =
      out.model.n == 7 ? detail::lqi_riccati<7>(d, out, K) : detail::lqi_riccati<5>(d, out, K);
  if (!solved) return solved.error();
  LqiPitchParams<Scalar>& p = out.params;
  p.T = static_cast<Scalar>(d.T);
  p.K = K.cast<Scalar>();
  p.v1_trim = static_cast<Scalar>(d.trim.v1);
  p.v3_trim = static_cast<Scalar>(d.trim.v3);
  p.r_p1_trim = static_cast<Scalar>(d.trim.r_p1);
  p.r_p1_max = static_cast<Scalar>(d.r_p1_max);
  p.integral_dead_zone = static_cast<Scalar>(d.integral_dead_zone);
  p.drive_reach = static_cast<Scalar>(d.drive_reach);
  const Status st = p.validate();
  if (!st) return st.error();
  return out;
}

namespace detail {
// The measured plant states the laws use and the reference are finite.
template <class Scalar>
bool pitch_input_finite(const GliderState<Scalar>& x, const PitchReference<Scalar>& ref) noexcept {
  using aug::detail::is_finite;
  bool finite = is_finite(ref.theta_d) && is_finite(ref.theta_d_dot);
  for (int i = 0; i < 6; ++i)
    finite = finite && is_finite(x[i]);
  return finite;
}

// The deviation x of the header from the measured state, the reference and the integral q.
template <class Scalar>
Eigen::Matrix<Scalar, kSampledPitchStates, 1> pitch_deviation(const GliderState<Scalar>& x,
                                                              const PitchReference<Scalar>& ref,
                                                              const LqiPitchParams<Scalar>& p,
                                                              Scalar q) noexcept {
  Eigen::Matrix<Scalar, kSampledPitchStates, 1> dx;
  dx << x[state::theta] - ref.theta_d, x[state::omega2] - ref.theta_d_dot, x[state::v1] - p.v1_trim,
      x[state::v3] - p.v3_trim, x[state::r_p1] - p.r_p1_trim, x[state::r_p1_dot], q;
  return dx;
}

// Where the command may go this cycle: the rail, and within a servo drive's reach of the mass.
template <class Scalar>
struct CommandWindow {
  Scalar lo{}, hi{};

  Scalar clamp(Scalar u) const noexcept { return u > hi ? hi : (u < lo ? lo : u); }
  // True when the unclamped command u is past the window and a change du would push it further.
  bool pushes_out(Scalar u, Scalar du) const noexcept {
    return (u > hi && du > Scalar(0)) || (u < lo && du < Scalar(0));
  }
};

template <class Scalar>
CommandWindow<Scalar> command_window(const LqiPitchParams<Scalar>& p, Scalar r_p1) noexcept {
  CommandWindow<Scalar> w{-p.r_p1_max, p.r_p1_max};
  if (p.drive_reach > Scalar(0)) {
    const Scalar lo = r_p1 - p.drive_reach, hi = r_p1 + p.drive_reach;
    if (lo > w.lo) w.lo = lo < w.hi ? lo : w.hi;
    if (hi < w.hi) w.hi = hi > w.lo ? hi : w.lo;
  }
  return w;
}

// The integral's increment for the error e: none in the dead zone, none while the unclamped
// command u is past the window and the increment would push it further (r_c changes by -K_q dq).
template <class Scalar>
Scalar integral_increment(Scalar e, Scalar u, const LqiPitchParams<Scalar>& p,
                          const CommandWindow<Scalar>& w) noexcept {
  const Scalar abs_e = e < Scalar(0) ? -e : e;
  const Scalar dq = abs_e <= p.integral_dead_zone ? Scalar(0) : p.T * e;
  const Scalar du = -p.K[kSampledPitchStates - 1] * dq;
  return w.pushes_out(u, du) ? Scalar(0) : dq;
}
}  // namespace detail

/// One update() of the LQI law.
template <class Scalar>
struct LqiSample {
  Scalar r_c{};              ///< moving-mass position command, on the rail [m]
  Scalar e{};                ///< pitch error theta - theta_d [rad]
  Scalar q{};                ///< the integral after this update [rad s]
  bool at_rail = false;      ///< the unclamped command was beyond the rail or the drive's reach
  bool integrating = false;  ///< the integral advanced (not frozen, not in the dead zone)
  bool held = false;         ///< refused (non-finite input): r_c is the previous accepted command
  bool fault = false;        ///< a sample was refused since create() or reset() (sticky)
};

template <class Scalar>
class LqiPitchController {
 public:
  using Params = LqiPitchParams<Scalar>;
  using State = GliderState<Scalar>;

  LqiPitchController() = default;

  static Result<LqiPitchController> create(const Params& p) noexcept {
    return aug::detail::create_by_init<LqiPitchController>(p);
  }
  /// Validates p, then rebuilds this controller from it, reset; unchanged on an error.
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st;
    p_ = p;
    reset();
    return Ok{};
  }

  /// One autopilot cycle (every T): the command from the measured state x and the reference.
  /// A non-finite input is refused: the last accepted command is returned (zero before the
  /// first), the integral is unchanged and the fault latches.
  [[nodiscard]] LqiSample<Scalar> update(const State& x,
                                         const PitchReference<Scalar>& ref) noexcept {
    if (!detail::pitch_input_finite(x, ref)) return detail::held_sample(last_, fault_);
    const Eigen::Matrix<Scalar, kSampledPitchStates, 1> dx =
        detail::pitch_deviation(x, ref, p_, q_);
    const Scalar e = dx[0];
    const Scalar u = p_.r_p1_trim - p_.K.dot(dx);
    LqiSample<Scalar> out;
    out.e = e;
    const detail::CommandWindow<Scalar> w = detail::command_window(p_, x[state::r_p1]);
    out.r_c = w.clamp(u);
    out.at_rail = out.r_c != u;
    // Dead zone, then conditional integration (anti-windup).
    const Scalar dq = detail::integral_increment(e, u, p_, w);
    out.integrating = dq != Scalar(0);
    if (out.integrating) q_ += dq;
    out.q = q_;
    out.fault = fault_;
    last_ = out;
    return out;
  }

  /// Bumpless start (taking over from another law in flight): sets the integral so that an
  /// update() at (x, ref) commands the mass where it is, r_c = r_p1. Refuses a non-finite input
  /// or a law without integral gain; nothing changes then.
  [[nodiscard]] Status bumpless_start(const State& x, const PitchReference<Scalar>& ref) noexcept {
    using aug::detail::is_finite;
    const Scalar k_q = p_.K[kSampledPitchStates - 1];
    if (!(k_q != Scalar(0))) return Error{"K", "no integral gain to start from", 0.0};
    const Eigen::Matrix<Scalar, kSampledPitchStates, 1> dx =
        detail::pitch_deviation(x, ref, p_, Scalar(0));
    const Scalar q = (p_.r_p1_trim - p_.K.dot(dx) - x[state::r_p1]) / k_q;
    // (The value is not converted: no double arithmetic on an MCU's per-sample path.)
    if (!is_finite(q))
      return Error{"x", "state or reference not finite", std::numeric_limits<double>::quiet_NaN()};
    q_ = q;
    return Ok{};
  }

  /// The integral of the pitch error [rad s].
  Scalar integral() const noexcept { return q_; }
  /// Sets the integral, e.g. so the first command equals the mass position (bumpless start).
  void set_integral(Scalar q) noexcept { q_ = q; }
  const LqiSample<Scalar>& last() const noexcept { return last_; }
  const Params& params() const noexcept { return p_; }
  bool fault() const noexcept { return fault_; }
  void clear_fault() noexcept { fault_ = false; }
  void reset() noexcept {
    q_ = Scalar(0);
    last_ = {};
    fault_ = false;
  }

 private:
  Params p_{};
  Scalar q_{};
  LqiSample<Scalar> last_{};
  bool fault_ = false;
};

}  // namespace aug::control
