// SPDX-License-Identifier: MIT
// GliderEkf against the true glider (the model stepped by RK4 at 10 ms): a steady dive, a pitch
// oscillation driven by a sinusoidal mass acceleration, and the dive-to-climb inflection flown
// by the designed cascade on the TRUE state. The filter runs at 10 Hz on noisy pitch, pitch
// rate, depth, mass position and speed and ballast, starting with v1, v3 20 % off.

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "../control/glider_rk4.hpp"
#include "aug/control/cascade_controller.hpp"
#include "aug/control/cascade_presets.hpp"
#include "aug/estimation/glider_ekf.hpp"
#include "aug/model/linearize.hpp"
#include "aug/model/trim.hpp"

using namespace aug;
using namespace aug::estimation;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180;

enum class Manoeuvre { steady, sinusoid, cascade };

const char* name(Manoeuvre m) {
  return m == Manoeuvre::steady ? "steady dive" : m == Manoeuvre::sinusoid ? "sinusoid" : "cascade";
}

/// The sensors of docs/estimation.md: standard deviations per measured quantity.
struct Noise {
  double theta = 0.1 * deg, omega2 = 0.2 * deg, z = 0.01, r_p1 = 1e-4, r_p1_dot = 5e-4, m_b = 1e-3;
};

struct RunResult {
  double max_error = 0;  ///< max speed error after the settling time [m/s]
  double rms_error = 0;  ///< RMS speed error after the settling time [m/s]
  double initial_error = 0;
  bool accepted = true;   ///< every predict/correct was accepted
  bool symmetric = true;  ///< P == P^T exactly after every step
  bool positive = true;   ///< P positive definite (LLT) after every step
  double min_eigenvalue = 1e300;
  double max_theta_rate = 0;  ///< largest |omega2| of the truth (the manoeuvre happened)
  std::vector<double> trace;  ///< every estimate, for bit-for-bit comparison
};

template <class S>
RunResult run(Manoeuvre manoeuvre, unsigned seed, double duration = 80.0, double settle = 10.0) {
  const GliderParameters<double> p{};
  const GliderModel<double> plant(p);
  const Trim<double> dive = compute_trim(p, -25 * deg, 0.3).value();
  const Trim<double> climb = compute_trim(p, 25 * deg, 0.3).value();
  GliderState<double> x = dive.state(0.0, 20.0);
  const double a = 0.005, w = 2 * pi / 20;  // sinusoid: r_p1 = r_trim + a sin(w t)
  if (manoeuvre == Manoeuvre::sinusoid) x[state::r_p1_dot] = a * w;

  auto cascade = control::CascadeController<double>::create(
                     control::designed_cascade<double>(control::Algorithm::generalized))
                     .value();
  control::GliderReference<double> ref;
  ref.pitch.theta_d = climb.theta;
  ref.buoyancy.m_b_d = climb.m_b;

  typename GliderEkf<S>::Params ep;
  GliderState<S> x0 = x.cast<S>();
  x0[state::v1] *= S(1.2);
  x0[state::v3] *= S(1.2);
  ep.initial_state = x0;
  GliderEkf<S> ekf = GliderEkf<S>::create(ep).value();

  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Noise noise;

  const double dt = 0.1;
  const int substeps = 10;
  const int steps = int(std::lround(duration / dt));
  RunResult r;
  r.initial_error =
      std::hypot(double(x0[state::v1]) - x[state::v1], double(x0[state::v3]) - x[state::v3]);
  double sum_sq = 0;
  int n = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    GliderInput<double> u = GliderInput<double>::Zero();
    if (manoeuvre == Manoeuvre::sinusoid) u[input::w1] = -a * w * w * std::sin(w * (t + dt / 2));
    if (manoeuvre == Manoeuvre::cascade) u = cascade.update(x, ref, dt).u;
    for (int i = 0; i < substeps; ++i)
      x = test::rk4_step(plant, x, u, dt / substeps);

    r.accepted = ekf.predict(u.cast<S>(), S(dt)) && r.accepted;
    GliderMeasurement<S> y;
    y.set(measurement::theta, S(x[state::theta] + noise.theta * n01(rng)));
    y.set(measurement::omega2, S(x[state::omega2] + noise.omega2 * n01(rng)));
    y.set(measurement::z, S(x[state::z] + noise.z * n01(rng)));
    y.set(measurement::r_p1, S(x[state::r_p1] + noise.r_p1 * n01(rng)));
    y.set(measurement::r_p1_dot, S(x[state::r_p1_dot] + noise.r_p1_dot * n01(rng)));
    y.set(measurement::m_b, S(x[state::m_b] + noise.m_b * n01(rng)));
    r.accepted = ekf.correct(y) && r.accepted;

    const GliderState<S>& e = ekf.state();
    const auto& P = ekf.covariance();
    r.symmetric = r.symmetric && P == P.transpose();
    const Eigen::Matrix<double, ekf_state::size, ekf_state::size> Pd = P.template cast<double>();
    r.positive = r.positive && Pd.llt().info() == Eigen::Success;
    const double lmin =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>>(Pd, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .minCoeff();
    r.min_eigenvalue = std::min(r.min_eigenvalue, lmin);
    r.positive = r.positive && lmin > 0;
    for (int i = 0; i < state::size; ++i)
      r.trace.push_back(double(e[i]));
    r.max_theta_rate = std::max(r.max_theta_rate, std::abs(x[state::omega2]));

    if (t + dt > settle + 1e-9) {
      const double err =
          std::hypot(x[state::v1] - double(e[state::v1]), x[state::v3] - double(e[state::v3]));
      r.max_error = std::max(r.max_error, err);
      sum_sq += err * err;
      ++n;
    }
  }
  r.rms_error = std::sqrt(sum_sq / n);
  std::printf(
      "GliderEkf<%s> %-11s seed %u: speed error after %.0f s over %.0f s: max %.3f mm/s, "
      "RMS %.3f mm/s (initial %.1f mm/s); min eig(P) %.3g; max |omega2| %.2f deg/s\n",
      sizeof(S) == 4 ? "float" : "double", name(manoeuvre), seed, settle, duration,
      1e3 * r.max_error, 1e3 * r.rms_error, 1e3 * r.initial_error, r.min_eigenvalue,
      r.max_theta_rate / deg);
  return r;
}

}  // namespace

TEMPLATE_TEST_CASE("GliderEkf recovers v1, v3 to 1 cm/s within 10 s from 20 % off",
                   "[estimation][ekf]", float, double) {
  using S = TestType;
  for (const Manoeuvre m : {Manoeuvre::steady, Manoeuvre::sinusoid, Manoeuvre::cascade}) {
    for (const unsigned seed : {1u, 2u, 3u}) {
      const RunResult r = run<S>(m, seed);
      INFO(name(m) << ", seed " << seed << ": max " << r.max_error << " m/s, RMS " << r.rms_error);
      CHECK(r.accepted);
      CHECK(r.initial_error > 0.05);
      CHECK(r.max_error <= 0.01);
      CHECK(r.rms_error <= 0.005);
      CHECK(r.symmetric);
      CHECK(r.positive);
      if (m != Manoeuvre::steady) CHECK(r.max_theta_rate > 0.2 * deg);
    }
  }
}

TEMPLATE_TEST_CASE("GliderEkf is reproducible bit for bit with the same seed", "[estimation][ekf]",
                   float, double) {
  using S = TestType;
  const RunResult a = run<S>(Manoeuvre::cascade, 7, 20.0);
  const RunResult b = run<S>(Manoeuvre::cascade, 7, 20.0);
  const RunResult c = run<S>(Manoeuvre::cascade, 8, 20.0);
  REQUIRE(a.trace.size() == b.trace.size());
  CHECK(a.trace == b.trace);  // exact equality
  CHECK(a.trace != c.trace);
}

TEMPLATE_TEST_CASE("GliderEkf refuses non-finite inputs: state kept, fault latched",
                   "[estimation][ekf]", float, double) {
  using S = TestType;
  const Trim<S> dive = compute_trim(GliderParameters<S>{}, S(-25 * deg), S(0.3)).value();
  typename GliderEkf<S>::Params p;
  p.initial_state = dive.state(S(0), S(10));
  GliderEkf<S> ekf = GliderEkf<S>::create(p).value();
  REQUIRE(ekf.predict(GliderInput<S>::Zero(), S(0.1)));
  const GliderState<S> x = ekf.state();
  const EkfCovariance<S> P = ekf.covariance();
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  CHECK_FALSE(ekf.fault());

  CHECK_FALSE(ekf.predict(GliderInput<S>(nan, S(0)), S(0.1)));
  CHECK_FALSE(ekf.predict(GliderInput<S>(S(0), inf), S(0.1)));
  CHECK_FALSE(ekf.predict(GliderInput<S>::Zero(), nan));
  CHECK_FALSE(ekf.predict(GliderInput<S>::Zero(), S(0)));
  CHECK_FALSE(ekf.predict(GliderInput<S>::Zero(), S(-0.1)));
  GliderMeasurement<S> y;
  y.set(measurement::theta, dive.theta);
  y.set(measurement::z, inf);
  CHECK_FALSE(ekf.correct(y));
  CHECK(ekf.fault());
  CHECK(ekf.state() == x);
  CHECK(ekf.covariance() == P);

  // An unflagged non-finite value is not a measurement: ignored.
  GliderMeasurement<S> partial;
  partial.set(measurement::theta, dive.theta);
  partial.value[measurement::v1] = nan;
  CHECK(ekf.correct(partial));
  CHECK(ekf.fault());  // sticky
  ekf.clear_fault();
  CHECK_FALSE(ekf.fault());
  CHECK(ekf.variance(state::x) == inf);
  CHECK(ekf.variance(state::v1) == ekf.covariance()(ekf_state::v1, ekf_state::v1));

  ekf.reset();
  CHECK(ekf.state() == p.initial_state);
  CHECK(ekf.covariance()(ekf_state::v1, ekf_state::v1) ==
        p.initial_std[ekf_state::v1] * p.initial_std[ekf_state::v1]);
}

TEMPLATE_TEST_CASE("GliderEkf: a velocity log, when flagged, is used", "[estimation][ekf]", float,
                   double) {
  using S = TestType;
  const Trim<S> dive = compute_trim(GliderParameters<S>{}, S(-25 * deg), S(0.3)).value();
  typename GliderEkf<S>::Params p;
  p.initial_state = dive.state();
  p.initial_state[state::v1] *= S(1.2);
  GliderEkf<S> ekf = GliderEkf<S>::create(p).value();
  GliderMeasurement<S> y;
  y.set(measurement::v1, dive.v1);
  y.set(measurement::v3, dive.v3);
  REQUIRE(ekf.correct(y));
  // sigma0 = 0.1 m/s against a 5 mm/s log: the log wins (error shrinks by ~400).
  CHECK(std::abs(ekf.state()[state::v1] - dive.v1) < S(2e-4));
  CHECK(ekf.covariance()(ekf_state::v1, ekf_state::v1) < S(3e-5));
}

TEMPLATE_TEST_CASE("GliderEkf::init in place: as create() bit for bit; refused, unchanged",
                   "[estimation][ekf][init]", float, double) {
  using S = TestType;
  const Trim<S> dive = compute_trim(GliderParameters<S>{}, S(-25 * deg), S(0.3)).value();
  typename GliderEkf<S>::Params p;
  p.initial_state = dive.state(S(0), S(10));
  GliderMeasurement<S> y;
  y.set(measurement::theta, dive.theta + S(0.01));
  y.set(measurement::z, S(10.5));
  const GliderInput<S> u(S(0.01), S(0));
  // A used filter (moved estimate, a latched fault) re-initialised in place ...
  GliderEkf<S> used = GliderEkf<S>::create(p).value();
  for (int k = 0; k < 20; ++k) {
    REQUIRE(used.predict(u, S(0.1)));
    REQUIRE(used.correct(y));
  }
  CHECK_FALSE(used.predict(u, S(-1)));
  REQUIRE(used.fault());
  REQUIRE(used.init(p).ok());
  CHECK_FALSE(used.fault());
  // ... flies exactly as a created one.
  GliderEkf<S> fresh = GliderEkf<S>::create(p).value();
  for (int k = 0; k < 20; ++k) {
    REQUIRE(used.predict(u, S(0.1)) == fresh.predict(u, S(0.1)));
    REQUIRE(used.correct(y) == fresh.correct(y));
  }
  CHECK(used.state() == fresh.state());
  CHECK(used.covariance() == fresh.covariance());
  // Refused: the error names the field and the filter carries on as it was.
  typename GliderEkf<S>::Params bad = p;
  bad.substeps = 0;
  const GliderEkf<S> before = used;
  const Status st = used.init(bad);
  REQUIRE_FALSE(st.ok());
  CHECK(std::string(st.error().field) == "substeps");
  CHECK(used.params().substeps == p.substeps);
  CHECK(used.state() == before.state());
  CHECK(used.covariance() == before.covariance());
}

TEMPLATE_TEST_CASE("GliderEkf::create refuses bad parameters naming the field", "[estimation][ekf]",
                   float, double) {
  using S = TestType;
  using Params = typename GliderEkf<S>::Params;
  CHECK(GliderEkf<S>::create(Params{}).ok());
  {
    Params p;
    p.measurement_noise[measurement::z] = S(0);
    const auto r = GliderEkf<S>::create(p);
    REQUIRE_FALSE(r.ok());
    CHECK(std::string(r.error().field) == "measurement_noise[z]");
  }
  {
    Params p;
    p.process_noise[ekf_state::v3] = S(-1);
    CHECK(std::string(GliderEkf<S>::create(p).error().field) == "process_noise[v3]");
  }
  {
    Params p;
    p.initial_std[ekf_state::theta] = std::numeric_limits<S>::quiet_NaN();
    CHECK(std::string(GliderEkf<S>::create(p).error().field) == "initial_std[theta]");
  }
  {
    Params p;
    p.substeps = 0;
    CHECK(std::string(GliderEkf<S>::create(p).error().field) == "substeps");
  }
  {
    Params p;
    p.nominal.m_h = S(-1);
    CHECK(std::string(GliderEkf<S>::create(p).error().field) == "m_h");
  }
  {
    Params p;
    p.initial_state[state::x] = std::numeric_limits<S>::infinity();
    CHECK(std::string(GliderEkf<S>::create(p).error().field) == "initial_state");
  }
}

TEST_CASE("v1, v3 are observable from pitch, pitch rate and depth through the model",
          "[estimation][ekf][observability]") {
  // Linearised filter model at the dive and climb trims: A = d f / d xf (x dropped), H = unit
  // rows of the six measured quantities; O = [H; H A; ...; H A^7] must have rank 8.
  const GliderParameters<double> p{};
  const GliderModel<double> model(p);
  for (const double xi : {-25 * deg, 25 * deg}) {
    const GliderState<double> trim = compute_trim(p, xi, 0.3).value().state();
    using Vec = Eigen::Matrix<double, ekf_state::size, 1>;
    const auto f = [&](const Vec& xf) {
      GliderState<double> x = trim;
      for (int i = 0; i < ekf_state::size; ++i)
        x[ekf_state::to_glider[i]] = xf[i];
      const GliderState<double> dx = model.derivative(0, x, GliderInput<double>::Zero());
      Vec d;
      for (int i = 0; i < ekf_state::size; ++i)
        d[i] = dx[ekf_state::to_glider[i]];
      return d;
    };
    Vec x0;
    for (int i = 0; i < ekf_state::size; ++i)
      x0[i] = trim[ekf_state::to_glider[i]];
    const Eigen::Matrix<double, 8, 8> A = numerical_jacobian<8>(f, x0);
    // n = 7: without depth, z (which feeds nothing back) is dropped from the state.
    const auto singular = [&](std::initializer_list<int> measured, int n) {
      const Eigen::MatrixXd An = A.topLeftCorner(n, n);
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(int(measured.size()), n);
      int row = 0;
      for (const int m : measured)
        H(row++, measurement::to_filter[m]) = 1;
      Eigen::MatrixXd O(n * H.rows(), n);
      Eigen::MatrixXd HAk = H;
      for (int k = 0; k < n; ++k) {
        O.middleRows(k * H.rows(), H.rows()) = HAk;
        HAk = HAk * An;
      }
      // Scale each column by a typical size of its state so the singular values compare.
      const double typical[8] = {0.1, 0.01, 0.1, 0.1, 0.01, 0.001, 0.1, 1};
      for (int j = 0; j < n; ++j)
        O.col(j) *= typical[j];
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(O);
      return svd.singularValues();
    };
    const auto all = singular({measurement::theta, measurement::omega2, measurement::z,
                               measurement::r_p1, measurement::r_p1_dot, measurement::m_b},
                              8);
    const auto no_depth = singular({measurement::theta, measurement::omega2, measurement::r_p1,
                                    measurement::r_p1_dot, measurement::m_b},
                                   7);
    std::printf(
        "observability at xi = %+.0f deg: sigma_min/sigma_max = %.3g (8 states, with depth), "
        "%.3g (7 states, without depth)\n",
        xi / deg, all[7] / all[0], no_depth[6] / no_depth[0]);
    CHECK(all[7] / all[0] > 1e-8);
    CHECK(no_depth[6] / no_depth[0] > 1e-8);
  }
}
