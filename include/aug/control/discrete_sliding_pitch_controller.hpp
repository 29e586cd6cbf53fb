// SPDX-License-Identifier: MIT
#pragma once
// Discrete-time super-twisting pitch law at the autopilot's sample time T (0.25-8 s;
// docs/autopilot-rate.md). Designed on the same sampled model and weights as the LQI law
// (lqi_pitch_controller.hpp), x[k+1] = Ad x[k] + Bd u[k], u = r_c - r_p1*:
//  - surface: s = C x with C the left eigenvector of the LQI closed loop Acl = Ad - Bd K for one
//    real pole lambda (C Acl = lambda C), scaled to C Bd = 1. Then
//      K = (C Bd)^-1 C (Ad - lambda I),
//    so the linear reaching law s[k+1] = lambda s[k] with the sampled model's equivalent
//    control is the LQI itself;
//  - reaching law: the implicit (Acary-Brogliato) discretisation of super-twisting, with
//    w = lambda s + T z, solves  w in s+ + (T k1 sqrt|s+| + T^2 k2) Sgn(s+),  z+ = z - T k2 Sgn(s+)
//    (Sgn set-valued, [-1, 1] at 0):
//    for |w| <= T^2 k2 it gives s+ = 0 (set-valued sign w / (T^2 k2), so z+ = z - w / T), i.e. a
//    deadbeat step onto the surface instead of the explicit scheme's sign chattering;
//  - command: the equivalent control u = (C Bd)^-1 (s+ - C Ad x) = -K x + (s+ - lambda s) (as
//    C Bd = 1), r_c = r_p1* + u on the rail. With k1 = k2 = 0, s+ = lambda s: exactly the LQI.
// Anti-windup: the pitch-error integral (as in the LQI) and z are frozen while the command is
// past the rail and their increment would push it further; the LQI's optional dead zone applies
// to the integral.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <limits>

#include "aug/control/held_sample.hpp"
#include "aug/control/holding_law.hpp"
#include "aug/control/lqi_pitch_controller.hpp"

namespace aug::control {

/// How the super-twisting reaching law is discretised.
enum class SlidingDiscretisation {
  implicit_euler,  ///< Acary-Brogliato: s+ = 0 near the surface, no chattering
  explicit_euler,  ///< s+ = lambda s + T (z - k1 sqrt|s| sgn s), z+ = z - T k2 sgn s: chatters
};

/// Which real LQI closed-loop pole becomes the reaching law's (among the eligible ones).
enum class SurfacePole {
  slowest,  ///< the slowest real pole whose mode the input reaches (the default)
  fastest,  ///< the fastest real pole (the smallest |lambda|)
};

struct DiscreteSlidingDesign {
  LqiDesign lqi{};  ///< model, trim, T, weights, rail, dead zone: the LQI the surface comes from
  SurfacePole pole = SurfacePole::slowest;
  /// A pole is eligible only if the LQI moved it: its rate ln(lambda) / T differs from every
  /// open-loop rate by more than this fraction. The glide's slow speed mode (~exp(-0.025 T)) is
  /// nearly out of the input's reach (the LQI moves it by ~0.1 %): scaled to C Bd = 1 its
  /// surface has entries up to 1e4 times the others' (4.6e4 on v1 at T = 0.25 s).
  double min_pole_shift = 0.01;
  /// ... and only if |C Bd| >= this ||C|| ||Bd||: a surface nearly orthogonal to the input is
  /// dominated by the speed states (the -0.34 1/s mode at T <= 1 s: |C Bd| 0.002-0.03) and
  /// follows their nonlinear excursions (settling 22-25 s instead of 10 s on the 50 deg
  /// manoeuvre at T = 1 s). 0: no such bound.
  double min_input_reach = 0.1;
  /// Super-twisting gains (s is in metres of command). The implicit law is deadbeat for
  /// |lambda s + T z| <= T^2 k2: 0.6 mm at T = 0.25 s, 10 mm at 1 s, 0.16 m at 4 s with these.
  /// k1 = k2 = 0 is the LQI.
  double k1 = 0.1;   ///< gain on sqrt|s| [m^0.5/s]
  double k2 = 0.01;  ///< integral gain [m/s^2]
  SlidingDiscretisation discretisation = SlidingDiscretisation::implicit_euler;
};

template <class Scalar>
struct DiscreteSlidingParams {
  using Row = Eigen::Matrix<Scalar, 1, kSampledPitchStates>;
  /// The LQI it is built on: T, K, the trim, the rail, the integral's dead zone.
  LqiPitchParams<Scalar> lqi{};
  /// Surface s = C x, scaled to C Bd = 1 (so s is in metres of command); the same units as K.
  Row C = Row::Zero();
  Scalar lambda{};  ///< the linear reaching law's pole, s[k+1] = lambda s[k], |lambda| < 1
  Scalar k1{};      ///< [m^0.5/s], >= 0
  Scalar k2{};      ///< [m/s^2], >= 0
  SlidingDiscretisation discretisation = SlidingDiscretisation::implicit_euler;
  /// The low-gain holding law once the reference has arrived (holding_law.hpp); inactive by
  /// default.
  HoldingParams<Scalar> hold{};

  Status validate() const noexcept {
    using aug::detail::is_finite;
    Status st = lqi.validate();
    if (st) st = hold.validate();
    if (!st) return st;
    for (int i = 0; i < kSampledPitchStates; ++i)
      if (!is_finite(C[i])) return Error{"C", "surface must be finite", static_cast<double>(i)};
    if (!is_finite(lambda) || !(lambda > Scalar(-1) && lambda < Scalar(1)))
      return Error{"lambda", "reaching-law pole must lie inside the unit circle",
                   static_cast<double>(lambda), true, 1.0};
    if (!is_finite(k1) || k1 < Scalar(0))
      return Error{"k1", "must be >= 0 and finite [m^0.5/s]", static_cast<double>(k1)};
    if (!is_finite(k2) || k2 < Scalar(0))
      return Error{"k2", "must be >= 0 and finite [m/s^2]", static_cast<double>(k2)};
    return Ok{};
  }
};

template <class Scalar>
struct DiscreteSlidingDesignResult {
  DiscreteSlidingParams<Scalar> params{};
  LqiDesignResult<Scalar> lqi{};  ///< the LQI design (model, poles) the surface comes from
  double c_bd = 0;                ///< C Bd before scaling, for the unit-norm C [m]
  double input_reach = 0;         ///< |C Bd| / (||C|| ||Bd||) of the chosen pole (<< 1: weak)
  /// max |K - (C Bd)^-1 C (Ad - lambda I)| / max |K|, in double.
  double identity_error = 0;
};

namespace detail {
// The chosen real pole of Ad - Bd K (n states) and its left eigenvector scaled to C Bd = 1.
template <int n, class Scalar>
Status sliding_surface(const DiscreteSlidingDesign& d, DiscreteSlidingDesignResult<Scalar>& out,
                       Eigen::Matrix<double, 1, kSampledPitchStates>& C, double& lambda) noexcept {
  using MatN = Eigen::Matrix<double, n, n>;
  using VecN = Eigen::Matrix<double, n, 1>;
  const SampledPitchModel& m = out.lqi.model;
  const MatN Ad = m.Ad.template topLeftCorner<n, n>();
  const VecN Bd = m.Bd.template head<n>();
  Eigen::Matrix<double, 1, n> K;
  K.template head<n - 1>() = out.lqi.params.K.template head<n - 1>().template cast<double>();
  K[n - 1] = static_cast<double>(out.lqi.params.K[kSampledPitchStates - 1]);
  const MatN Acl = Ad - Bd * K;
  // Left eigenvectors of Acl are the (right) eigenvectors of Acl'.
  const Eigen::EigenSolver<MatN> es(MatN(Acl.transpose()), true);
  const Eigen::EigenSolver<MatN> open(Ad, false);
  if (es.info() != Eigen::Success || open.info() != Eigen::Success)
    return Error{"lqi", "closed-loop eigenvectors not found", 0.0};
  // A real pole in (0, 1) the feedback left where the plant has one (rates within the shift).
  const auto unmoved = [&](double z) {
    if (!(z > 0 && z < 1)) return false;
    for (int j = 0; j < n; ++j) {
      const std::complex<double> mu = open.eigenvalues()[j];
      if (std::abs(mu.imag()) > 0 || !(mu.real() > 0 && mu.real() < 1)) continue;
      const double rate = std::log(mu.real());
      if (std::abs(std::log(z) - rate) <= d.min_pole_shift * std::abs(rate)) return true;
    }
    return false;
  };
  int best = -1;
  double best_reach = 0;
  bool out_of_reach = false;  // a candidate failed only the input-reach bound
  for (int i = 0; i < n; ++i) {
    const std::complex<double> z = es.eigenvalues()[i];
    if (std::abs(z.imag()) > 1e-9 * (1 + std::abs(z.real()))) continue;
    if (unmoved(z.real())) continue;
    const VecN c = es.eigenvectors().col(i).real();
    const double reach = std::abs(c.dot(Bd)) / (c.norm() * Bd.norm());
    if (reach < d.min_input_reach) {
      out_of_reach = true;
      continue;
    }
    const double a = std::abs(z.real());
    const double b = best < 0 ? 0.0 : std::abs(es.eigenvalues()[best].real());
    if (best < 0 || (d.pole == SurfacePole::slowest ? a > b : a < b)) {
      best = i;
      best_reach = reach;
    }
  }
  if (best < 0 && out_of_reach)
    return Error{"min_input_reach", "no real closed-loop pole the input reaches",
                 d.min_input_reach};
  if (best < 0)
    return Error{"min_pole_shift", "no real closed-loop pole the feedback moved", d.min_pole_shift};
  lambda = es.eigenvalues()[best].real();
  VecN c = es.eigenvectors().col(best).real();
  c /= c.norm();
  out.c_bd = c.dot(Bd);
  out.input_reach = best_reach;
  c /= out.c_bd;
  C.setZero();
  C.template head<n - 1>() = c.template head<n - 1>().transpose();
  C[kSampledPitchStates - 1] = c[n - 1];
  const Eigen::Matrix<double, 1, n> Kc = c.transpose() * (Ad - lambda * MatN::Identity());
  out.identity_error = (Kc - K).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff();
  return Ok{};
}
}  // namespace detail

/// Designs the LQI (design_lqi), then its sliding surface for the chosen real pole. Refuses what
/// design_lqi refuses, negative or non-finite k1, k2 or min_pole_shift, a min_input_reach
/// outside [0, 1], and a closed loop with no eligible real pole.
template <class Scalar>
Result<DiscreteSlidingDesignResult<Scalar>> design_discrete_sliding(
    const DiscreteSlidingDesign& d) noexcept {
  using aug::detail::is_finite;
  if (!is_finite(d.k1) || d.k1 < 0) return Error{"k1", "must be >= 0 and finite [m^0.5/s]", d.k1};
  if (!is_finite(d.k2) || d.k2 < 0) return Error{"k2", "must be >= 0 and finite [m/s^2]", d.k2};
  if (!is_finite(d.min_pole_shift) || d.min_pole_shift < 0)
    return Error{"min_pole_shift", "must be >= 0 and finite", d.min_pole_shift};
  if (!(d.min_input_reach >= 0 && d.min_input_reach <= 1))
    return Error{"min_input_reach", "must lie in [0, 1]", d.min_input_reach};
  // The surface is computed in double from the double LQI, then cast.
  const Result<LqiDesignResult<double>> lqi_d = design_lqi<double>(d.lqi);
  if (!lqi_d) return lqi_d.error();
  const Result<LqiDesignResult<Scalar>> lqi = design_lqi<Scalar>(d.lqi);
  if (!lqi) return lqi.error();
  DiscreteSlidingDesignResult<double> tmp;
  tmp.lqi = lqi_d.value();
  Eigen::Matrix<double, 1, kSampledPitchStates> C;
  double lambda = 0;
  const Status st = tmp.lqi.model.n == 7 ? detail::sliding_surface<7>(d, tmp, C, lambda)
                                         : detail::sliding_surface<5>(d, tmp, C, lambda);
  if (!st) return st.error();
  DiscreteSlidingDesignResult<Scalar> out;
  out.lqi = lqi.value();
  out.c_bd = tmp.c_bd;
  out.input_reach = tmp.input_reach;
  out.identity_error = tmp.identity_error;
  DiscreteSlidingParams<Scalar>& p = out.params;
  p.lqi = out.lqi.params;
  p.C = C.cast<Scalar>();
  p.lambda = static_cast<Scalar>(lambda);
  p.k1 = static_cast<Scalar>(d.k1);
  p.k2 = static_cast<Scalar>(d.k2);
  p.discretisation = d.discretisation;
  const Status valid = p.validate();
  if (!valid) return valid.error();
  return out;
}

/// One update() of the sliding law.
template <class Scalar>
struct DiscreteSlidingSample {
  Scalar r_c{};              ///< moving-mass position command, on the rail [m]
  Scalar e{};                ///< pitch error theta - theta_d [rad]
  Scalar q{};                ///< the pitch-error integral after this update [rad s]
  Scalar s{};                ///< the surface C x at this sample [m]
  Scalar s_next{};           ///< s+ the reaching law asks of the next sample [m]
  Scalar z{};                ///< the super-twisting state after this update [m/s]
  bool on_surface = false;   ///< |w| <= T^2 k2: the implicit law steps onto s = 0
  bool holding = false;      ///< the holding law set this command
  bool at_rail = false;      ///< the unclamped command was beyond the rail
  bool integrating = false;  ///< the pitch-error integral advanced
  bool held = false;         ///< refused (non-finite input): r_c is the previous accepted command
  bool fault = false;        ///< a sample was refused since create() or reset() (sticky)
};

template <class Scalar>
class DiscreteSlidingPitchController {
 public:
  using Params = DiscreteSlidingParams<Scalar>;
  using State = GliderState<Scalar>;

  DiscreteSlidingPitchController() = default;

  static Result<DiscreteSlidingPitchController> create(const Params& p) noexcept {
    return aug::detail::create_by_init<DiscreteSlidingPitchController>(p);
  }
  /// Validates p, then rebuilds this controller from it, reset; unchanged on an error.
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st;
    p_ = p;
    hold_ = p.lqi;
    hold_.K = p.hold.K;
    reset();
    return Ok{};
  }

  /// One autopilot cycle (every T). A non-finite input is refused: the last accepted command is
  /// returned (zero before the first), the integral and z are unchanged and the fault latches.
  /// With an active holding law (params().hold) the command is the holding law's once the
  /// reference has arrived (see holding_law.hpp).
  [[nodiscard]] DiscreteSlidingSample<Scalar> update(const State& x,
                                                     const PitchReference<Scalar>& ref) noexcept {
    using std::sqrt;
    if (!detail::pitch_input_finite(x, ref)) return detail::held_sample(last_, fault_);
    const LqiPitchParams<Scalar>& l = p_.lqi;
    const Scalar e = x[state::theta] - ref.theta_d, abs_e = e < Scalar(0) ? -e : e;
    const Scalar rate = ref.theta_d_dot < Scalar(0) ? -ref.theta_d_dot : ref.theta_d_dot;
    const Scalar change = ref.theta_d > theta_d_ ? ref.theta_d - theta_d_ : theta_d_ - ref.theta_d;
    const bool still =
        started_ && !(rate > p_.hold.still_rate) && !(change > p_.hold.still_rate * l.T);
    theta_d_ = ref.theta_d;
    started_ = true;
    if (holding_) {
      if (still && !(abs_e > p_.hold.release)) return hold_update(x, ref);
      // The manoeuvre gains take over where the holding law's command is.
      holding_ = false;
      const Eigen::Matrix<Scalar, kSampledPitchStates, 1> dh =
          detail::pitch_deviation(x, ref, hold_, q_);
      if (!start_at(x, ref, hold_.r_p1_trim - hold_.K.dot(dh)))
        return detail::held_sample(last_, fault_);
    }
    entry_count_ = still && p_.hold.active() && !(abs_e > p_.hold.band) ? entry_count_ + 1 : 0;
    const Eigen::Matrix<Scalar, kSampledPitchStates, 1> dx = detail::pitch_deviation(x, ref, l, q_);
    DiscreteSlidingSample<Scalar> out;
    out.e = dx[0];
    out.s = p_.C.dot(dx);
    const Scalar T = l.T, ls = p_.lambda * out.s;
    Scalar s_next, z_next;
    if (p_.discretisation == SlidingDiscretisation::implicit_euler) {
      const Scalar w = ls + T * z_, abs_w = w < Scalar(0) ? -w : w;
      const Scalar zone = T * T * p_.k2;
      if (abs_w <= zone) {
        // s+ = 0, sgn(s+) = w / (T^2 k2) in [-1, 1]: z+ = z - w / T.
        out.on_surface = true;
        s_next = Scalar(0);
        z_next = zone > Scalar(0) ? z_ - w / T : z_;
      } else {
        // y = sqrt|s+| > 0 solves y^2 + T k1 y + T^2 k2 = |w| (the root without cancellation);
        // |s+| = |w| - T^2 k2 - T k1 y is that equation again and is exactly |w| at k1 = k2 = 0.
        const Scalar a = abs_w - zone, b = T * p_.k1;
        const Scalar y = Scalar(2) * a / (b + sqrt(b * b + Scalar(4) * a));
        const Scalar sg = w > Scalar(0) ? Scalar(1) : Scalar(-1);
        s_next = sg * (a - b * y);
        z_next = z_ - T * p_.k2 * sg;
      }
    } else {
      const Scalar sg =
          out.s > Scalar(0) ? Scalar(1) : (out.s < Scalar(0) ? Scalar(-1) : Scalar(0));
      const Scalar abs_s = out.s < Scalar(0) ? -out.s : out.s;
      s_next = ls + T * (z_ - p_.k1 * sqrt(abs_s) * sg);
      z_next = z_ - T * p_.k2 * sg;
    }
    // Equivalent control of the sampled model: (C Bd)^-1 (s+ - C Ad x), C Ad = K + lambda C.
    const Scalar u = l.r_p1_trim - l.K.dot(dx) + (s_next - ls);
    out.s_next = s_next;
    const detail::CommandWindow<Scalar> win = command(u, x, l, out);
    // z enters the next command as + T dz: frozen if that pushes further past the window.
    if (!win.pushes_out(u, T * (z_next - z_))) z_ = z_next;
    if (entry_count_ >= p_.hold.samples && p_.hold.active()) {
      // Hand over the steady part of the command, the one the glide holds once the reference
      // has arrived: the integral's term (the moment the trim does not know) and the terms on
      // the speeds and the mass, which sit off the trim in a steady glide. The pitch and rate
      // terms are mostly the noise times the manoeuvre gains and the mass carries the noise of
      // the last commands, so the mass offset is the one that holds the manoeuvre law still,
      //   d_r = -K_v dv - K_r d_r - K_q q   =>   d_r = -(K_v dv + K_q q) / (1 + K_r),
      // from smooth terms only.
      constexpr int iq = kSampledPitchStates - 1, ir = 4;
      const Scalar kv = l.K[2] * dx[2] + l.K[3] * dx[3];
      const Scalar d_r = -(kv + l.K[iq] * q_) / (Scalar(1) + l.K[ir]);
      const Scalar steady = l.K[iq] * q_ + kv - hold_.K[2] * dx[2] - hold_.K[3] * dx[3] +
                            (l.K[ir] - hold_.K[ir]) * d_r;
      q_ = steady / hold_.K[iq];
      holding_ = true;
      entry_count_ = 0;
    }
    out.q = q_;
    out.z = z_;
    out.fault = fault_;
    last_ = out;
    return out;
  }

  /// Bumpless start: sets the integral as the LQI does (its command at (x, ref) is the mass
  /// position r_p1) and z so that the reaching law asks s+ = lambda s, i.e. the first command is
  /// r_c = r_p1. Refuses a non-finite input or a law without integral gain; nothing changes then.
  [[nodiscard]] Status bumpless_start(const State& x, const PitchReference<Scalar>& ref) noexcept {
    return start_at(x, ref, x[state::r_p1]);
  }

  /// The pitch-error integral [rad s].
  Scalar integral() const noexcept { return q_; }
  void set_integral(Scalar q) noexcept { q_ = q; }
  /// The super-twisting state [m/s].
  Scalar z() const noexcept { return z_; }
  /// Whether the holding law flies (the reference has arrived).
  bool holding() const noexcept { return holding_; }
  const DiscreteSlidingSample<Scalar>& last() const noexcept { return last_; }
  const Params& params() const noexcept { return p_; }
  bool fault() const noexcept { return fault_; }
  void clear_fault() noexcept { fault_ = false; }
  void reset() noexcept {
    q_ = Scalar(0);
    z_ = Scalar(0);
    last_ = {};
    fault_ = false;
    holding_ = started_ = false;
    entry_count_ = 0;
    theta_d_ = Scalar(0);
  }

 private:
  // The holding law's cycle: the LQI with K_hold (same window, dead zone and anti-windup).
  DiscreteSlidingSample<Scalar> hold_update(const State& x,
                                            const PitchReference<Scalar>& ref) noexcept {
    const Eigen::Matrix<Scalar, kSampledPitchStates, 1> dx =
        detail::pitch_deviation(x, ref, hold_, q_);
    DiscreteSlidingSample<Scalar> out;
    out.e = dx[0];
    out.holding = true;
    (void)command(hold_.r_p1_trim - hold_.K.dot(dx), x, hold_, out);
    out.q = q_;
    out.z = z_;
    out.fault = fault_;
    last_ = out;
    return out;
  }

  // The unclamped command u into the window of the law l at x (out.r_c, out.at_rail) and the
  // integral's anti-windup step (out.integrating); returns the window.
  detail::CommandWindow<Scalar> command(Scalar u, const State& x, const LqiPitchParams<Scalar>& l,
                                        DiscreteSlidingSample<Scalar>& out) noexcept {
    const detail::CommandWindow<Scalar> win = detail::command_window(l, x[state::r_p1]);
    out.r_c = win.clamp(u);
    out.at_rail = out.r_c != u;
    const Scalar dq = detail::integral_increment(out.e, u, l, win);
    out.integrating = dq != Scalar(0);
    if (out.integrating) q_ += dq;
    return win;
  }

  // Sets the integral and z so that the manoeuvre law's command at (x, ref) is r_target, with
  // the reaching law asking s+ = lambda s.
  [[nodiscard]] Status start_at(const State& x, const PitchReference<Scalar>& ref,
                                Scalar r_target) noexcept {
    using aug::detail::is_finite;
    using std::sqrt;
    const LqiPitchParams<Scalar>& l = p_.lqi;
    const Scalar k_q = l.K[kSampledPitchStates - 1];
    if (!(k_q != Scalar(0))) return Error{"K", "no integral gain to start from", 0.0};
    const Eigen::Matrix<Scalar, kSampledPitchStates, 1> dx0 =
        detail::pitch_deviation(x, ref, l, Scalar(0));
    const Scalar q = (l.r_p1_trim - l.K.dot(dx0) - r_target) / k_q;
    if (!is_finite(q))  // (not converted: no double on an MCU's per-sample path)
      return Error{"x", "state or reference not finite", std::numeric_limits<double>::quiet_NaN()};
    const Scalar s = p_.C.dot(detail::pitch_deviation(x, ref, l, q));
    const Scalar sigma = p_.lambda * s, T = l.T;
    const Scalar sg = sigma > Scalar(0) ? Scalar(1) : (sigma < Scalar(0) ? Scalar(-1) : Scalar(0));
    Scalar z{};
    if (p_.discretisation == SlidingDiscretisation::implicit_euler) {
      // w = lambda s + T z = sigma + (T k1 sqrt|sigma| + T^2 k2) sgn(sigma) gives s+ = sigma.
      const Scalar abs_sigma = sigma < Scalar(0) ? -sigma : sigma;
      z = (p_.k1 * sqrt(abs_sigma) + T * p_.k2) * sg;
    } else {
      const Scalar abs_s = s < Scalar(0) ? -s : s;
      const Scalar ss = s > Scalar(0) ? Scalar(1) : (s < Scalar(0) ? Scalar(-1) : Scalar(0));
      z = p_.k1 * sqrt(abs_s) * ss;
    }
    if (!is_finite(z))  // (not converted: no double on an MCU's per-sample path)
      return Error{"x", "state or reference not finite", std::numeric_limits<double>::quiet_NaN()};
    q_ = q;
    z_ = z;
    return Ok{};
  }

  Params p_{};
  LqiPitchParams<Scalar> hold_{};  ///< p_.lqi with the holding gain
  Scalar q_{};
  Scalar z_{};
  Scalar theta_d_{};  ///< the previous sample's reference [rad]
  int entry_count_ = 0;
  bool holding_ = false, started_ = false;
  DiscreteSlidingSample<Scalar> last_{};
  bool fault_ = false;
};

}  // namespace aug::control
