// SPDX-License-Identifier: MIT
#pragma once
// GliderEkf: an extended Kalman filter on the glider model (docs/estimation.md). It estimates
// the hull velocities v1, v3, which a glider without a Doppler log does not measure, from pitch,
// pitch rate, depth and the internal actuators (moving mass, ballast) through the model.
//
//   filter state  xf = [theta, omega2, v1, v3, r_p1, r_p1_dot, m_b, z]   (8; no horizontal x)
//   predict(u, dt): xf by RK4 on GliderModel::derivative with u held, in `substeps` equal steps
//                   of h = dt / substeps; per substep P <- F P F^T + diag(q^2) h with
//                   F = I + A h + (A h)^2 / 2, A the central-difference Jacobian of the model at
//                   the substep's start.
//   correct(y):     sequential scalar updates, one per measured quantity (H = a unit row), in
//                   the Joseph form P <- (I - K H) P (I - K H)^T + K r K^T, symmetric by
//                   construction.
// The horizontal position x is unobservable without a position fix: it is not a filter state
// (no covariance, so nothing to blow up); state() reports it dead-reckoned from the estimated
// velocities (x_dot = v1 cos theta + v3 sin theta, integrated by the same RK4), and variance()
// reports +infinity for it.
//
// Fixed-size Eigen only, no heap, no exceptions; float and double. Refused inputs (non-finite
// u, dt or a measured value, dt <= 0) leave the estimate untouched and latch fault().

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "aug/core/result.hpp"
#include "aug/model/glider.hpp"
#include "aug/model/parameters.hpp"
#include "aug/model/state.hpp"

namespace aug::estimation {

/// Positions in the filter's state vector (GliderState without the unobservable x).
namespace ekf_state {
enum Index : int {
  theta = 0,
  omega2 = 1,
  v1 = 2,
  v3 = 3,
  r_p1 = 4,
  r_p1_dot = 5,
  m_b = 6,
  z = 7,
};
constexpr int size = 8;
/// The GliderState position of each filter state.
inline constexpr int to_glider[size] = {state::theta, state::omega2,   state::v1,  state::v3,
                                        state::r_p1,  state::r_p1_dot, state::m_b, state::z};
}  // namespace ekf_state

/// Positions in a measurement vector.
namespace measurement {
enum Index : int {
  theta = 0,     ///< pitch (attitude sensor) [rad]
  omega2 = 1,    ///< pitch rate (gyro) [rad/s]
  z = 2,         ///< depth (pressure sensor) [m]
  r_p1 = 3,      ///< moving-mass position (encoder) [m]
  r_p1_dot = 4,  ///< moving-mass speed [m/s]
  m_b = 5,       ///< ballast mass (pump volume) [kg]
  v1 = 6,        ///< body-x velocity (Doppler log, when fitted) [m/s]
  v3 = 7,        ///< body-z velocity (Doppler log, when fitted) [m/s]
};
constexpr int size = 8;
/// The filter state each measured quantity observes directly (H is a unit row).
inline constexpr int to_filter[size] = {ekf_state::theta, ekf_state::omega2,   ekf_state::z,
                                        ekf_state::r_p1,  ekf_state::r_p1_dot, ekf_state::m_b,
                                        ekf_state::v1,    ekf_state::v3};
inline constexpr const char* names[size] = {"theta",    "omega2", "z",  "r_p1",
                                            "r_p1_dot", "m_b",    "v1", "v3"};
}  // namespace measurement

template <class Scalar>
using EkfVector = Eigen::Matrix<Scalar, ekf_state::size, 1>;
template <class Scalar>
using EkfCovariance = Eigen::Matrix<Scalar, ekf_state::size, ekf_state::size>;
template <class Scalar>
using MeasurementVector = Eigen::Matrix<Scalar, measurement::size, 1>;

/// One sample of the sensors: a value and a flag per quantity (unflagged values are ignored).
template <class Scalar>
struct GliderMeasurement {
  MeasurementVector<Scalar> value = MeasurementVector<Scalar>::Zero();
  bool measured[measurement::size] = {false, false, false, false, false, false, false, false};

  /// Sets a quantity and flags it measured.
  void set(measurement::Index i, Scalar v) noexcept {
    value[i] = v;
    measured[i] = true;
  }
};

template <class Scalar>
struct GliderEkfParams {
  /// The filter's model (the nominal parameters, never the plant's).
  GliderParameters<Scalar> nominal{};
  /// Process noise per filter state as the standard deviation of a white rate, in
  /// [state unit / sqrt(s)]: Q = diag(q^2) h per substep of length h. >= 0.
  EkfVector<Scalar> process_noise = default_process_noise();
  /// Measurement noise standard deviation per measured quantity [its unit]: R = diag(r^2). > 0.
  MeasurementVector<Scalar> measurement_noise = default_measurement_noise();
  /// Initial standard deviation per filter state: P0 = diag(sigma0^2). > 0.
  EkfVector<Scalar> initial_std = default_initial_std();
  /// The estimate at create() and reset() (all nine states; x is dead-reckoned from here).
  GliderState<Scalar> initial_state = GliderState<Scalar>::Zero();
  /// RK4 substeps per predict(dt) (1 ... 100).
  int substeps = 1;

  /// Tuned for Graver's glider with the sensors of docs/estimation.md (10 Hz).
  static EkfVector<Scalar> default_process_noise() noexcept {
    EkfVector<Scalar> q;
    q << Scalar(1e-4), Scalar(2e-3), Scalar(1e-3), Scalar(1e-3), Scalar(1e-5), Scalar(1e-3),
        Scalar(1e-5), Scalar(1e-4);
    return q;
  }
  /// pitch 0.1 deg, pitch rate 0.2 deg/s, depth 1 cm, mass position 0.1 mm, mass speed
  /// 0.5 mm/s, ballast 1 g, Doppler log 5 mm/s.
  static MeasurementVector<Scalar> default_measurement_noise() noexcept {
    MeasurementVector<Scalar> r;
    r << Scalar(1.7453292519943295e-3), Scalar(3.490658503988659e-3), Scalar(0.01), Scalar(1e-4),
        Scalar(5e-4), Scalar(1e-3), Scalar(5e-3), Scalar(5e-3);
    return r;
  }
  /// 2 deg, 1 deg/s, 0.1 m/s per velocity, 1 cm, 1 cm/s, 10 g, 1 m.
  static EkfVector<Scalar> default_initial_std() noexcept {
    EkfVector<Scalar> s;
    s << Scalar(0.035), Scalar(0.0175), Scalar(0.1), Scalar(0.1), Scalar(0.01), Scalar(0.01),
        Scalar(0.01), Scalar(1);
    return s;
  }

  Status validate() const noexcept {
    using aug::detail::is_finite;
    static constexpr const char* q_names[ekf_state::size] = {
        "process_noise[theta]", "process_noise[omega2]", "process_noise[v1]",
        "process_noise[v3]",    "process_noise[r_p1]",   "process_noise[r_p1_dot]",
        "process_noise[m_b]",   "process_noise[z]"};
    static constexpr const char* p_names[ekf_state::size] = {
        "initial_std[theta]", "initial_std[omega2]",   "initial_std[v1]",  "initial_std[v3]",
        "initial_std[r_p1]",  "initial_std[r_p1_dot]", "initial_std[m_b]", "initial_std[z]"};
    static constexpr const char* r_names[measurement::size] = {
        "measurement_noise[theta]", "measurement_noise[omega2]",   "measurement_noise[z]",
        "measurement_noise[r_p1]",  "measurement_noise[r_p1_dot]", "measurement_noise[m_b]",
        "measurement_noise[v1]",    "measurement_noise[v3]"};
    const Status model = nominal.validate();
    if (!model) return model;
    for (int i = 0; i < ekf_state::size; ++i) {
      if (!is_finite(process_noise[i]) || process_noise[i] < Scalar(0))
        return Error{q_names[i], "must be finite and >= 0", double(process_noise[i])};
      if (!is_finite(initial_std[i]) || !(initial_std[i] > Scalar(0)))
        return Error{p_names[i], "must be finite and > 0", double(initial_std[i])};
    }
    for (int i = 0; i < measurement::size; ++i) {
      if (!is_finite(measurement_noise[i]) || !(measurement_noise[i] > Scalar(0)))
        return Error{r_names[i], "must be finite and > 0", double(measurement_noise[i])};
    }
    for (int i = 0; i < state::size; ++i) {
      if (!is_finite(initial_state[i]))
        return Error{"initial_state", "must be finite", double(initial_state[i])};
    }
    if (substeps < 1 || substeps > 100)
      return Error{"substeps", "must lie in 1 ... 100", double(substeps)};
    return Ok{};
  }
};

template <class Scalar>
class GliderEkf {
 public:
  using Params = GliderEkfParams<Scalar>;
  using State = GliderState<Scalar>;
  using Input = GliderInput<Scalar>;
  using Vector = EkfVector<Scalar>;
  using Covariance = EkfCovariance<Scalar>;
  using Measurement = GliderMeasurement<Scalar>;

  GliderEkf() = default;

  static Result<GliderEkf> create(const Params& p) noexcept {
    return aug::detail::create_by_init<GliderEkf>(p);
  }

  /// In-place form of create() (MCU start-up: no Result<GliderEkf> on the stack, as the
  /// controllers' init()): validates p, then rebuilds this filter from it, reset to
  /// p.initial_state. On an error the filter is left unchanged.
  [[nodiscard]] Status init(const Params& p) noexcept {
    const Status st = p.validate();
    if (!st) return st;
    params_ = p;
    model_ = GliderModel<Scalar>(p.nominal);
    reset();  // clears the fault
    return st;
  }

  const Params& params() const noexcept { return params_; }

  /// Propagates the estimate over dt with the input u = [w1, u_b] held. Returns false (estimate
  /// unchanged, fault latched) on a non-finite u or dt, dt <= 0, or a non-finite result.
  [[nodiscard]] bool predict(const Input& u, Scalar dt) noexcept {
    using aug::detail::is_finite;
    if (!is_finite(u[0]) || !is_finite(u[1]) || !is_finite(dt) || !(dt > Scalar(0)))
      return refuse();
    const Scalar h = dt / Scalar(params_.substeps);
    State x = x_;
    Covariance P = P_;
    for (int k = 0; k < params_.substeps; ++k) {
      const Covariance A = jacobian(x, u);
      const Covariance Ah = A * h;
      const Covariance F = Covariance::Identity() + Ah + Scalar(0.5) * Ah.lazyProduct(Ah);
      rk4(x, u, h);
      // Coefficient-based (lazy) products: the blocked GEMM kernel Eigen picks for 8 x 8 keeps a
      // reference to the heap in the image even though fixed sizes never reach it.
      const Covariance FP = F.lazyProduct(P);
      P.noalias() = FP.lazyProduct(F.transpose());
      for (int i = 0; i < ekf_state::size; ++i)
        P(i, i) += params_.process_noise[i] * params_.process_noise[i] * h;
      symmetrise(P);
    }
    if (!finite(x, P)) return refuse();
    x_ = x;
    P_ = P;
    return true;
  }

  /// Folds in every flagged quantity of y, one scalar update each. Returns false (estimate
  /// unchanged, fault latched) when a flagged value is non-finite or the result is not finite.
  [[nodiscard]] bool correct(const Measurement& y) noexcept {
    using aug::detail::is_finite;
    for (int m = 0; m < measurement::size; ++m)
      if (y.measured[m] && !is_finite(y.value[m])) return refuse();
    Vector xf = filter_vector(x_);
    Covariance P = P_;
    for (int m = 0; m < measurement::size; ++m) {
      if (!y.measured[m]) continue;
      const int i = measurement::to_filter[m];
      const Scalar r = params_.measurement_noise[m];
      const Scalar R = r * r;
      const Scalar S = P(i, i) + R;
      if (!(S > Scalar(0))) return refuse();
      const Vector p = P.col(i);
      const Vector K = p / S;
      xf += K * (y.value[m] - xf[i]);
      // Joseph form with H = e_i^T: (I - K H) P (I - K H)^T + K R K^T
      //   = P - K p^T - p K^T + (P_ii + R) K K^T.
      P.noalias() -= K * p.transpose();
      P.noalias() -= p * K.transpose();
      P.noalias() += S * (K * K.transpose());
      symmetrise(P);
    }
    State x = x_;
    for (int i = 0; i < ekf_state::size; ++i)
      x[ekf_state::to_glider[i]] = xf[i];
    if (!finite(x, P)) return refuse();
    x_ = x;
    P_ = P;
    return true;
  }

  /// The full estimate [theta, omega2, v1, v3, r_p1, r_p1_dot, m_b, x, z]; x is dead-reckoned.
  const State& state() const noexcept { return x_; }
  /// Covariance of the filter state (ekf_state order: the GliderState without x).
  const Covariance& covariance() const noexcept { return P_; }
  /// Variance of one GliderState entry; +infinity for the unobservable x.
  Scalar variance(state::Index i) const noexcept {
    for (int k = 0; k < ekf_state::size; ++k)
      if (ekf_state::to_glider[k] == i) return P_(k, k);
    return std::numeric_limits<Scalar>::infinity();
  }

  /// Latched by a refused predict() or correct(); sticky until clear_fault() or reset().
  bool fault() const noexcept { return fault_; }
  void clear_fault() noexcept { fault_ = false; }
  /// Back to Params::initial_state and diag(initial_std^2); clears the fault.
  void reset() noexcept { reset(params_.initial_state); }
  /// Restart from x0 with the initial covariance (a non-finite x0 is refused: fault latched).
  void reset(const State& x0) noexcept {
    for (int i = 0; i < state::size; ++i)
      if (!aug::detail::is_finite(x0[i])) {
        fault_ = true;
        return;
      }
    x_ = x0;
    P_.setZero();
    for (int i = 0; i < ekf_state::size; ++i)
      P_(i, i) = params_.initial_std[i] * params_.initial_std[i];
    fault_ = false;
  }

 private:
  bool refuse() noexcept {
    fault_ = true;
    return false;
  }

  static Vector filter_vector(const State& x) noexcept {
    Vector v;
    for (int i = 0; i < ekf_state::size; ++i)
      v[i] = x[ekf_state::to_glider[i]];
    return v;
  }

  static void symmetrise(Covariance& P) noexcept {
    for (int i = 0; i < ekf_state::size; ++i)
      for (int j = i + 1; j < ekf_state::size; ++j) {
        const Scalar s = Scalar(0.5) * (P(i, j) + P(j, i));
        P(i, j) = s;
        P(j, i) = s;
      }
  }

  static bool finite(const State& x, const Covariance& P) noexcept {
    using aug::detail::is_finite;
    for (int i = 0; i < state::size; ++i)
      if (!is_finite(x[i])) return false;
    for (int i = 0; i < ekf_state::size; ++i)
      for (int j = 0; j < ekf_state::size; ++j)
        if (!is_finite(P(i, j))) return false;
    return true;
  }

  void rk4(State& x, const Input& u, Scalar h) const noexcept {
    const State k1 = model_.derivative(Scalar(0), x, u);
    const State k2 = model_.derivative(Scalar(0), x + (h / Scalar(2)) * k1, u);
    const State k3 = model_.derivative(Scalar(0), x + (h / Scalar(2)) * k2, u);
    const State k4 = model_.derivative(Scalar(0), x + h * k3, u);
    x += (h / Scalar(6)) * (k1 + Scalar(2) * (k2 + k3) + k4);
  }

  /// Central difference with a step of cbrt(eps) times the entry's magnitude (at least its
  /// typical size): ~1e-5 relative truncation and rounding error in double, ~2e-5 in float.
  /// z does not enter the dynamics: its column is zero.
  Covariance jacobian(const State& x, const Input& u) const noexcept {
    static constexpr Scalar rel =
        std::numeric_limits<Scalar>::digits > 30 ? Scalar(6e-6) : Scalar(5e-3);
    // theta, omega2, v1, v3, r_p1, r_p1_dot, m_b [their units]
    static constexpr Scalar typical[state::dynamic_size] = {
        Scalar(0.1),  Scalar(0.01),  Scalar(0.1), Scalar(0.01),
        Scalar(0.01), Scalar(0.001), Scalar(0.1)};
    Covariance A = Covariance::Zero();
    for (int j = 0; j < state::dynamic_size; ++j) {  // filter and glider indices agree below 7
      const Scalar mag = std::abs(x[j]) > typical[j] ? std::abs(x[j]) : typical[j];
      const Scalar step = rel * mag;
      State xp = x, xm = x;
      xp[j] += step;
      xm[j] -= step;
      const Scalar width = xp[j] - xm[j];  // the step as represented
      const State d =
          (model_.derivative(Scalar(0), xp, u) - model_.derivative(Scalar(0), xm, u)) / width;
      for (int i = 0; i < ekf_state::size; ++i)
        A(i, j) = d[ekf_state::to_glider[i]];
    }
    return A;
  }

  Params params_{};
  GliderModel<Scalar> model_{};
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
  bool fault_ = false;
};

}  // namespace aug::estimation
