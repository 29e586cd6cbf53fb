// SPDX-License-Identifier: MIT
#include "aug/world/glider_plant.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "aug/control/paper_gains.hpp"
#include "aug/model/trim.hpp"
#include "aug/sim/cvode_plant_integrator.hpp"

namespace {

using aug::GliderModel;
using aug::GliderParameters;
using aug::GliderState;
using aug::sim::ClosedLoopOptions;
using aug::sim::Mode;
using aug::sim::RunResult;
using aug::sim::RunStatus;
using aug::sim::TraceRow;
using Controller = aug::control::SingleLoopController<double>;
namespace state = aug::state;
namespace input = aug::input;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The paper's nominal scenario (data/scenarios/nominal.toml) built in code: from the -25 deg dive
// trim at 0.3 m/s to the +25 deg climb references, Table 3 nominal gains, |alpha| <= 20 deg.
struct Nominal {
  GliderParameters<double> plant{};
  GliderState<double> x0 = GliderState<double>::Zero();
  aug::control::GliderReference<double> ref{};
  ClosedLoopOptions opts{};

  Nominal() {
    x0 = aug::compute_trim(plant, -25.0 * kDeg, 0.3).value().state();
    const auto xr = aug::compute_trim(plant, 25.0 * kDeg, 0.3).value();
    ref.pitch.theta_d = xr.theta;
    ref.buoyancy.m_b_d = xr.m_b;
    opts.sample_time = 1e-3;
    opts.envelope.alpha_max = 20.0 * kDeg;
  }

  // The paper's VGSTW (generalised super-twisting), Table 3 nominal column.
  Controller vgstw() const {
    const auto g = aug::control::table3<double>(aug::control::PaperScenario::nominal);
    aug::control::SingleLoopParams<double> p;
    p.pitch.c1 = g.c1;
    p.pitch.nominal = plant;
    p.pitch.algorithm = aug::control::vgstw_gains(g.gamma11, g.gamma12, g.gamma13);
    p.buoyancy.algorithm = aug::control::vgstw_gains(g.gamma21, g.gamma22, g.gamma23);
    return Controller::create(p).value();
  }
  // Classic super-twisting with the same gains: z_dot = -k2 sign(s).
  Controller stw(double k2_pitch, double k2_buoyancy) const {
    const auto g = aug::control::table3<double>(aug::control::PaperScenario::nominal);
    aug::control::SingleLoopParams<double> p;
    p.pitch.c1 = g.c1;
    p.pitch.nominal = plant;
    p.pitch.algorithm.kind = aug::control::Algorithm::stw;
    p.pitch.algorithm.stw.k1 = g.gamma11;
    p.pitch.algorithm.stw.k2 = k2_pitch;
    p.buoyancy.algorithm.kind = aug::control::Algorithm::stw;
    p.buoyancy.algorithm.stw.k1 = g.gamma21;
    p.buoyancy.algorithm.stw.k2 = k2_buoyancy;
    return Controller::create(p).value();
  }

  RunResult run_rk4(std::vector<TraceRow>& rows, int substeps = 1) const {
    Controller c = vgstw();
    return run_rk4(c, rows, substeps);
  }
  RunResult run_rk4(Controller& c, std::vector<TraceRow>& rows, int substeps = 1) const {
    rows.clear();
    ClosedLoopOptions o = opts;
    o.rk4_substeps = substeps;
    REQUIRE(o.validate().ok());
    return aug::sim::simulate(plant, c, x0, ref, o, aug::sim::Rk4PlantIntegrator{substeps},
                              [&](const TraceRow& r) { rows.push_back(r); });
  }
};

bool contains(const char* text, const char* part) {
  return std::strstr(text, part) != nullptr;
}

// Re-integrates the plant over one sample from row `r` with the row's held input plus the
// world's disturbance, exactly as a ZOH loop must have done.
GliderState<double> advance_one(const GliderModel<double>& plant, const ClosedLoopOptions& o,
                                const TraceRow& r, double Ts, int substeps) {
  GliderState<double> x = r.x;
  const aug::GliderInput<double> u(r.w1, r.u_b);
  auto sys = [&](const GliderState<double>& xs, GliderState<double>& dx, double ts) {
    dx = plant.derivative(ts, xs, u + o.disturbance.input(ts, xs));
  };
  REQUIRE(aug::sim::Rk4<GliderState<double>>{}.integrate_n(sys, x, r.t, r.t + Ts, substeps).ok());
  return x;
}

double max_abs_diff(const GliderState<double>& a, const GliderState<double>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("closed loop: RK4 and CVODE plant integrators give the same sampled trajectory",
          "[sim][closed_loop][cvode]") {
  // Nominal scenario, VGSTW, Ts = 1 ms, 1.5 s (before the envelope exit near 2 s), every sample
  // compared. Both integrators see the same held input on every sample; the generalised
  // super-twisting law is continuous in s except for the sign() inside z_dot, so the two
  // trajectories drift apart only through integrator error. RK4 with 8 substeps (h = 125 us) is
  // accurate to far below 1e-9 here (1 and 32 substeps give the same difference to 3 digits),
  // so the difference is CVODE's: restarted at each of the 1500 samples, its global error is a
  // few hundred rtol. Measured max differences at rtol 1e-10: theta 6.7e-9 rad, v1 5.7e-8 m/s,
  // r_p1 3.7e-8 m. Tolerance 1e-6 (rad, m/s, m): 17x above the largest, while rtol 1e-8 already
  // gives 7.8e-6 in v1 and a single sample with the wrong held w1 moves the state by ~1e-4.
  Nominal nom;
  nom.opts.duration = 1.5;
  std::vector<TraceRow> rk4_rows, cv_rows;
  const RunResult a = nom.run_rk4(rk4_rows, 8);

  aug::sim::CvodeOptions co;
  co.rtol = 1e-10;
  co.atol = 1e-12;
  aug::sim::CvodePlantIntegrator cvode(co);
  REQUIRE(cvode.status().ok());
  Controller c = nom.vgstw();
  const RunResult b = aug::sim::simulate(nom.plant, c, nom.x0, nom.ref, nom.opts, cvode,
                                         [&](const TraceRow& r) { cv_rows.push_back(r); });

  REQUIRE(a.status == RunStatus::ok);
  REQUIRE(b.status == RunStatus::ok);
  REQUIRE(rk4_rows.size() == 1501);
  REQUIRE(cv_rows.size() == rk4_rows.size());
  double worst_theta = 0, worst_v1 = 0, worst_rp1 = 0;
  for (std::size_t k = 0; k < rk4_rows.size(); ++k) {
    REQUIRE(cv_rows[k].t == rk4_rows[k].t);
    worst_theta =
        std::max(worst_theta, std::abs(cv_rows[k].x[state::theta] - rk4_rows[k].x[state::theta]));
    worst_v1 = std::max(worst_v1, std::abs(cv_rows[k].x[state::v1] - rk4_rows[k].x[state::v1]));
    worst_rp1 =
        std::max(worst_rp1, std::abs(cv_rows[k].x[state::r_p1] - rk4_rows[k].x[state::r_p1]));
  }
  INFO("max |dtheta| = " << worst_theta << ", |dv1| = " << worst_v1 << ", |dr_p1| = " << worst_rp1);
  CHECK(worst_theta < 1e-6);
  CHECK(worst_v1 < 1e-6);
  CHECK(worst_rp1 < 1e-6);
  // The comparison is not vacuous: the manoeuvre moved the glider a lot in 1.5 s.
  CHECK(std::abs(rk4_rows.back().x[state::theta] - rk4_rows.front().x[state::theta]) > 0.1);
  CHECK(cvode.stats().steps > 1500);
}

TEST_CASE("closed loop: sampled mode holds each row's input until the next row",
          "[sim][closed_loop]") {
  Nominal nom;
  nom.opts.duration = 1.0;
  nom.opts.disturbance = {5.0, 0.1, kPi};  // the paper's disturbance: the plant must add it
  const int m = 3;
  std::vector<TraceRow> rows;
  const RunResult res = nom.run_rk4(rows, m);
  REQUIRE(res.status == RunStatus::ok);
  REQUIRE(rows.size() == 1001);
  CHECK(res.samples == 1001);
  CHECK(res.t_end == Approx(1.0).margin(1e-12));

  const GliderModel<double> plant(nom.plant);
  const double Ts = nom.opts.sample_time;
  double worst = 0, worst_other_input = 0;
  for (std::size_t k = 0; k + 1 < rows.size(); k += 37) {
    CHECK(rows[k].t == Approx(double(k) * Ts).margin(1e-12));
    worst =
        std::max(worst, max_abs_diff(advance_one(plant, nom.opts, rows[k], Ts, m), rows[k + 1].x));
    // Holding the *next* row's input (or no disturbance) instead would not reproduce the state.
    TraceRow shifted = rows[k];
    shifted.w1 = rows[k + 1].w1;
    shifted.u_b = rows[k + 1].u_b;
    worst_other_input =
        std::max(worst_other_input,
                 max_abs_diff(advance_one(plant, nom.opts, shifted, Ts, m), rows[k + 1].x));
  }
  INFO("re-integration error " << worst << ", with the next row's input " << worst_other_input);
  CHECK(worst < 1e-13);
  CHECK(worst_other_input > 1e-10);

  // The same interval without the disturbance lands elsewhere: the plant really adds it.
  ClosedLoopOptions undisturbed = nom.opts;
  undisturbed.disturbance = {};
  const TraceRow& r = rows[500];  // t = 0.5 s: sin(pi t) = 1
  REQUIRE(std::abs(r.delta1) > 0.1);
  CHECK(max_abs_diff(advance_one(plant, undisturbed, r, Ts, m), rows[501].x) > 1e-8);
}

TEST_CASE("closed loop: continuous mode integrates the super-twisting law", "[sim][closed_loop]") {
  // Classic STW: z_dot = -k2 sign(s), so while s keeps its sign over a sample z changes by
  // exactly -k2 sign(s) Ts.
  Nominal nom;
  nom.opts.duration = 1.0;
  nom.opts.mode = Mode::continuous;
  const double k2p = 0.1, k2b = 0.004;
  Controller c = nom.stw(k2p, k2b);
  std::vector<TraceRow> rows;
  const RunResult res = nom.run_rk4(c, rows, 2);
  REQUIRE(res.status == RunStatus::ok);
  REQUIRE(rows.size() == 1001);
  const double Ts = nom.opts.sample_time;
  CHECK(rows.front().z1 == 0.0);
  CHECK(rows.front().z2 == 0.0);
  long checked1 = 0, checked2 = 0;
  double worst1 = 0, worst2 = 0;
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const TraceRow &a = rows[k], &b = rows[k + 1];
    if (std::abs(a.s1) > 1e-3 && std::abs(b.s1) > 1e-3 && (a.s1 > 0) == (b.s1 > 0)) {
      ++checked1;
      worst1 = std::max(worst1, std::abs((b.z1 - a.z1) - (-k2p * (a.s1 > 0 ? 1 : -1) * Ts)));
    }
    if (std::abs(a.s2) > 1e-5 && std::abs(b.s2) > 1e-5 && (a.s2 > 0) == (b.s2 > 0)) {
      ++checked2;
      worst2 = std::max(worst2, std::abs((b.z2 - a.z2) - (-k2b * (a.s2 > 0 ? 1 : -1) * Ts)));
    }
  }
  INFO("checked " << checked1 << " / " << checked2 << " samples, worst " << worst1 << " / "
                  << worst2);
  CHECK(checked1 > 500);
  CHECK(checked2 > 200);
  CHECK(worst1 < 1e-12);
  CHECK(worst2 < 1e-12);
  CHECK(std::abs(rows.back().z1) > 10 * k2p * Ts);  // the integral really moved

  // The same law, sampled: z_k+1 = z_k - k2 sign(s_k) Ts (explicit Euler), so the sampled and
  // continuous integrals stay within a few samples' worth of each other over the reaching phase.
  Nominal sampled = nom;
  sampled.opts.mode = Mode::sampled;
  Controller cs = nom.stw(k2p, k2b);
  std::vector<TraceRow> srows;
  REQUIRE(sampled.run_rk4(cs, srows, 2).status == RunStatus::ok);
  REQUIRE(srows.size() == rows.size());
  CHECK(srows[200].z1 == Approx(rows[200].z1).margin(20 * k2p * Ts));
}

TEST_CASE("envelope: each reason is detected and named", "[sim][envelope]") {
  Nominal nom;
  aug::sim::EnvelopeLimits lim;
  lim.alpha_max = 20.0 * kDeg;
  lim.r_p1_max = 0.1;
  GliderState<double> x = nom.x0;
  REQUIRE(aug::sim::check_envelope(lim, x).inside);
  REQUIRE(std::strlen(aug::sim::check_envelope(lim, x).reason) == 0);

  SECTION("non-finite") {
    x[state::v3] = std::numeric_limits<double>::quiet_NaN();
    const auto c = aug::sim::check_envelope(lim, x);
    CHECK_FALSE(c.inside);
    CHECK(std::string(c.reason) == "non-finite state (x[3])");
    x[state::v3] = nom.x0[state::v3];
    x[state::z] = std::numeric_limits<double>::infinity();
    CHECK(std::string(aug::sim::check_envelope(lim, x).reason) == "non-finite state (x[8])");
  }
  SECTION("finite components whose sum overflows are inside") {
    x[state::x] = 1.7e308;  // the quick test sums the state: inf here, the exact tests decide
    x[state::m_b] = 1.7e308;
    const auto c = aug::sim::check_envelope(lim, x);
    CHECK(c.inside);
    CHECK(std::strlen(c.reason) == 0);
    x[state::omega2] = -std::numeric_limits<double>::infinity();
    CHECK(std::string(aug::sim::check_envelope(lim, x).reason) == "non-finite state (x[1])");
  }
  SECTION("v1 <= v1_min") {
    x[state::v1] = 0.0;  // equal to the limit is outside
    x[state::v3] = 0.0;
    const auto c = aug::sim::check_envelope(lim, x);
    CHECK_FALSE(c.inside);
    CHECK(contains(c.reason, "v1 = 0 m/s <= 0"));
    lim.v1_min = 0.5;
    x = nom.x0;  // v1 ~ 0.3
    CHECK(contains(aug::sim::check_envelope(lim, x).reason, "<= 0.5"));
  }
  SECTION("|alpha| > alpha_max") {
    x[state::v3] = x[state::v1] * std::tan(25.0 * kDeg);  // alpha = atan(v3 / v1) = 25 deg
    const auto c = aug::sim::check_envelope(lim, x);
    CHECK_FALSE(c.inside);
    CHECK(contains(c.reason, "|alpha| = 0.4363 rad > 0.349066"));
    x[state::v3] = -x[state::v3];  // negative alpha: the bound is on |alpha|
    CHECK_FALSE(aug::sim::check_envelope(lim, x).inside);
    x[state::v3] = x[state::v1] * std::tan(19.0 * kDeg);
    CHECK(aug::sim::check_envelope(lim, x).inside);
  }
  SECTION("moving-mass rail") {
    x[state::r_p1] = -0.1001;
    const auto c = aug::sim::check_envelope(lim, x);
    CHECK_FALSE(c.inside);
    CHECK(contains(c.reason, "|r_p1| = 0.1001 m beyond the rail 0.1"));
    x[state::r_p1] = 0.1;  // on the rail is inside
    CHECK(aug::sim::check_envelope(lim, x).inside);
  }
  SECTION("a run starting outside stops at t = 0 with the reason") {
    nom.opts.envelope.r_p1_max = 0.01;  // the dive trim has r_p1 ~ 0.0198 m
    nom.opts.duration = 1.0;
    std::vector<TraceRow> rows;
    const RunResult r = nom.run_rk4(rows);
    CHECK(r.status == RunStatus::envelope);
    CHECK(r.first_exit_time == 0.0);
    CHECK(r.samples == 1);
    CHECK(rows.size() == 1);
    CHECK(std::string(r.reason).rfind("envelope: |r_p1| = 0.01983 m beyond the rail 0.01 at t=0 s",
                                      0) == 0);
  }
}

TEST_CASE("envelope: the paper's law leaves the envelope on the nominal scenario",
          "[sim][envelope]") {
  Nominal nom;
  nom.opts.duration = 4.0;
  std::vector<TraceRow> rows;
  const RunResult stop = nom.run_rk4(rows);
  INFO("reason: " << stop.reason);
  REQUIRE(stop.status == RunStatus::envelope);
  CHECK(std::isfinite(stop.first_exit_time));
  CHECK(stop.first_exit_time > 0.5);
  CHECK(stop.first_exit_time < 3.0);
  CHECK(stop.t_end == stop.first_exit_time);
  CHECK(rows.back().t == stop.first_exit_time);
  CHECK(rows.size() == std::size_t(stop.samples));
  CHECK(contains(stop.reason, "envelope: "));
  // The recorded last row really is outside, and the one before inside.
  CHECK_FALSE(aug::sim::check_envelope(nom.opts.envelope, rows.back().x).inside);
  CHECK(aug::sim::check_envelope(nom.opts.envelope, rows[rows.size() - 2].x).inside);
  char at[64];
  std::snprintf(at, sizeof at, "at t=%.6g s", stop.first_exit_time);
  CHECK(contains(stop.reason, at));

  nom.opts.continue_past_envelope = true;
  std::vector<TraceRow> more;
  const RunResult go = nom.run_rk4(more);
  INFO("continued: " << go.reason << ", t_end " << go.t_end);
  CHECK(go.status == RunStatus::envelope);
  CHECK(go.first_exit_time == stop.first_exit_time);
  CHECK(std::string(go.reason) == stop.reason);  // the first exit is what is reported
  CHECK(go.t_end > stop.first_exit_time + 0.1);
  CHECK(go.samples > stop.samples + 100);
  // Up to the first exit the two runs are the same run.
  for (std::size_t k = 0; k < rows.size(); ++k)
    REQUIRE(more[k].x == rows[k].x);
}

TEST_CASE("closed loop: a parameter event changes the plant at its time", "[sim][events]") {
  Nominal nom;
  nom.opts.duration = 1.0;
  std::vector<TraceRow> base, ev;
  REQUIRE(nom.run_rk4(base).status == RunStatus::ok);
  Nominal with = nom;
  with.opts.events = {{0.5, 1.3}};
  REQUIRE(with.run_rk4(ev).status == RunStatus::ok);
  REQUIRE(base.size() == 1001);
  REQUIRE(ev.size() == base.size());

  // Identical up to and including the sample at the event time (the state at t = 0.5 s was
  // reached with the nominal plant); different from the next sample on.
  for (std::size_t k = 0; k <= 500; ++k) {
    INFO("k = " << k);
    REQUIRE(ev[k].x == base[k].x);
    REQUIRE(ev[k].w1 == base[k].w1);
  }
  CHECK(ev[501].x != base[501].x);
  CHECK(max_abs_diff(ev[1000].x, base[1000].x) > 1e-4);

  // From t = 0.5 s the plant has hydrodynamics 1.3 x nominal: re-integrating one interval with
  // the scaled plant reproduces the trace, with the nominal plant it does not.
  GliderParameters<double> scaled = nom.plant;
  scaled.hydro = nom.plant.hydro.scaled(1.3);
  const GliderModel<double> p_scaled(scaled), p_nominal(nom.plant);
  for (std::size_t k : {500u, 501u, 750u}) {
    CHECK(max_abs_diff(advance_one(p_scaled, with.opts, ev[k], 1e-3, 1), ev[k + 1].x) < 1e-13);
    CHECK(max_abs_diff(advance_one(p_nominal, with.opts, ev[k], 1e-3, 1), ev[k + 1].x) > 1e-10);
  }
  // ... and before it the nominal one.
  CHECK(max_abs_diff(advance_one(p_nominal, with.opts, ev[499], 1e-3, 1), ev[500].x) < 1e-13);

  // A factor of 1 changes nothing; an invalid factor is refused.
  Nominal unit = nom;
  unit.opts.events = {{0.5, 1.0}};
  std::vector<TraceRow> same;
  REQUIRE(unit.run_rk4(same).status == RunStatus::ok);
  CHECK(same.back().x == base.back().x);
  ClosedLoopOptions bad = nom.opts;
  bad.events = {{0.5, -1.3}};
  CHECK(std::string(bad.validate().error().field) == "events.hydro_factor");
}

TEST_CASE("closed loop: an event sets one plant parameter at its time", "[sim][events]") {
  using aug::sim::ParameterEvent;
  const std::size_t K_D0 = aug::glider_parameter_index("K_D0");
  const std::size_t m_p = aug::glider_parameter_index("m_p");
  Nominal nom;
  nom.opts.duration = 1.0;
  std::vector<TraceRow> base, ev;
  REQUIRE(nom.run_rk4(base).status == RunStatus::ok);
  Nominal with = nom;
  with.opts.events = {ParameterEvent::set(0.5, K_D0, 1.3 * 2.15)};
  REQUIRE(with.opts.validate().ok());
  REQUIRE(with.opts.GliderWorld::validate(nom.plant).ok());
  REQUIRE(with.run_rk4(ev).status == RunStatus::ok);
  REQUIRE(ev.size() == base.size());
  for (std::size_t k = 0; k <= 500; ++k) {
    INFO("k = " << k);
    REQUIRE(ev[k].x == base[k].x);
  }
  CHECK(ev[501].x != base[501].x);
  // From t = 0.5 s the plant has K_D0 = 1.3 x 2.15 and nothing else changed.
  GliderParameters<double> drag = nom.plant;
  drag.hydro.K_D0 = 1.3 * 2.15;
  const GliderModel<double> p_drag(drag), p_nominal(nom.plant);
  for (std::size_t k : {500u, 750u}) {
    CHECK(max_abs_diff(advance_one(p_drag, with.opts, ev[k], 1e-3, 1), ev[k + 1].x) < 1e-13);
    CHECK(max_abs_diff(advance_one(p_nominal, with.opts, ev[k], 1e-3, 1), ev[k + 1].x) > 1e-12);
  }

  // Events compose in order: a parameter set survives a later one on another field; a
  // hydro_factor scales the plant's coefficients at t = 0 (it replaces an earlier K_D0 change).
  GliderParameters<double> p = nom.plant;
  p = ParameterEvent::set(0.1, K_D0, 3.0).applied(p, nom.plant);
  p = ParameterEvent::set(0.2, m_p, 10.0).applied(p, nom.plant);
  CHECK(p.hydro.K_D0 == 3.0);
  CHECK(p.m_p == 10.0);
  p = ParameterEvent{0.3, 2.0}.applied(p, nom.plant);
  CHECK(p.hydro.K_D0 == 2 * 2.15);
  CHECK(p.hydro.K_L == 2 * 132.5);
  CHECK(p.m_p == 10.0);

  // A value that leaves the plant invalid is refused, naming the event's value.
  ClosedLoopOptions bad = nom.opts;
  bad.events = {ParameterEvent::set(0.5, aug::glider_parameter_index("K_L"), -1.0)};
  CHECK(bad.validate().ok());  // finite: only the plant it makes is wrong
  const aug::Status st = bad.GliderWorld::validate(nom.plant);
  REQUIRE_FALSE(st.ok());
  CHECK(std::string(st.error().field) == "events.value");
  CHECK(st.error().value == -1.0);
  bad.events = {ParameterEvent::set(0.5, m_p, std::numeric_limits<double>::quiet_NaN())};
  CHECK(std::string(bad.validate().error().field) == "events.value");
  bad.events = {ParameterEvent::set(0.5, aug::kGliderParameterCount + 1, 1.0)};
  CHECK(std::string(bad.validate().error().field) == "events.parameter");
}

TEST_CASE("closed loop: parameter events must be in time order", "[sim][events]") {
  // The events are applied by walking the list in order; one listed after a later one would
  // wait for it (a factor 2 meant for t = 0.5 s would only act from t = 1 s), so such a list is
  // refused.
  Nominal nom;
  nom.opts.duration = 2.0;
  nom.opts.events = {{1.0, 1.3}, {0.5, 2.0}};
  const aug::Status st = nom.opts.validate();
  REQUIRE_FALSE(st.ok());
  CHECK(std::string(st.error().field) == "events.t");
  CHECK(st.error().value == 0.5);
  nom.opts.events = {{0.5, 2.0}, {0.5, 1.5}, {1.0, 1.3}};  // equal times are fine: the last wins
  CHECK(nom.opts.validate().ok());
  std::vector<TraceRow> both, last;
  nom.opts.events = {{0.5, 2.0}, {0.5, 1.5}};
  REQUIRE(nom.run_rk4(both).status == RunStatus::ok);
  nom.opts.events = {{0.5, 1.5}};
  REQUIRE(nom.run_rk4(last).status == RunStatus::ok);
  CHECK(both.back().x == last.back().x);
}

TEST_CASE("closed loop: the disturbance formulas are what the trace records",
          "[sim][disturbance]") {
  Nominal nom;
  nom.opts.duration = 1.0;
  const double a1 = 5.0, a2 = 0.1, omega = kPi;
  nom.opts.disturbance = {a1, a2, omega};
  for (Mode mode : {Mode::sampled, Mode::continuous}) {
    nom.opts.mode = mode;
    std::vector<TraceRow> rows;
    REQUIRE(nom.run_rk4(rows).status == RunStatus::ok);
    REQUIRE(rows.size() == 1001);
    double worst = 0;
    for (const auto& r : rows) {
      const double s = std::sin(omega * r.t);
      worst = std::max(worst, std::abs(r.delta1 - a1 * r.x[state::theta] * s));
      worst = std::max(worst, std::abs(r.delta2 - a2 * r.x[state::m_b] * s));
    }
    CHECK(worst < 1e-15);
    CHECK(rows[0].delta1 == 0.0);  // sin(0) = 0
    // t = 0.5 s: sin = 1, so delta1 = a1 theta, delta2 = a2 m_b.
    CHECK(rows[500].delta1 == Approx(a1 * rows[500].x[state::theta]).epsilon(1e-12));
    CHECK(rows[500].delta2 == Approx(a2 * rows[500].x[state::m_b]).epsilon(1e-12));
    CHECK(std::abs(rows[500].delta1) > 0.5);
    CHECK(rows[500].delta2 > 0.05);
  }
}

TEST_CASE("envelope: the alpha verdict equals the exact atan2 test for any (v1, v3)",
          "[sim][envelope]") {
  // check_envelope skips the atan2 when |v3| <= alpha_max v1 proves |alpha| <= alpha_max; the
  // verdict must be the exact one everywhere, near the boundary and for v1 <= 0 too.
  Nominal nom;
  aug::sim::EnvelopeLimits lim;
  lim.v1_min = -10.0;  // let v1 <= 0 reach the alpha test
  std::uint64_t seed = 12345;
  const auto uniform = [&seed](double lo, double hi) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(seed >> 11) * 0x1.0p-53;
  };
  int outside = 0;
  for (int k = 0; k < 20000; ++k) {
    lim.alpha_max = uniform(0.05, 3.0);
    GliderState<double> x = nom.x0;
    x[state::v1] = uniform(-0.5, 0.5);
    // half the cases within 1e-9 rad of the boundary
    const double a = k % 2 ? uniform(-3.2, 3.2) : lim.alpha_max + uniform(-1e-9, 1e-9);
    const double V = uniform(0.01, 0.5);
    if (k % 2 == 0) x[state::v1] = V * std::cos(a);
    x[state::v3] = k % 2 ? uniform(-0.5, 0.5) : V * std::sin(a);
    const bool exact = std::abs(std::atan2(x[state::v3], x[state::v1])) <= lim.alpha_max;
    const auto c = aug::sim::check_envelope(lim, x);
    const bool alpha_reason = contains(c.reason, "|alpha|");
    if (!(x[state::v1] > lim.v1_min)) continue;
    CHECK(alpha_reason == !exact);
    outside += !exact;
  }
  CHECK(outside > 1000);  // both verdicts were exercised
}
