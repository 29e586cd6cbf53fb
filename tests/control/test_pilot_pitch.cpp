// SPDX-License-Identifier: MIT
// The Slocum operators' pitch law (aug/control/pilot_pitch_controller.hpp): the nudge's sign and
// size, the drive deadband, the rail, the closed loop on the linear sampled plant (held mass) at
// a Slocum's 4 s cycle, refusals, float and double.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "aug/control/pilot_pitch_controller.hpp"
#include "aug/model/sampled_pitch_model.hpp"

using namespace aug;
using namespace aug::control;

// Own namespace: the executable is a unity build (tests/control/CMakeLists.txt).
namespace test_pilot_pitch {

namespace {
constexpr double deg = 3.14159265358979323846 / 180.0;
constexpr double inch = 0.0254;

struct Run {
  double settle = 0;      // last time |e| > 0.1 deg [s]
  double late_error = 0;  // max |e| over the last 200 s [rad]
  int late_sends = 0;     // commands sent over the last 200 s
};

// The linear sampled plant with the mass held at the command, a 1 deg step, `duration` s.
template <class S>
Run fly(double T, double deadband, double duration) {
  const Trim<double> t = compute_trim(GliderParameters<double>{}, 25 * deg, 0.3).value();
  const SampledPitchModel m =
      sample_pitch_model(GliderParameters<double>{}, t, T, MassModel::held).value();
  PilotPitchParams<S> p;
  p.deadband = S(deadband);
  auto c = PilotPitchController<S>::create(p).value();
  Eigen::Vector4d y = Eigen::Vector4d::Zero();
  double r = t.r_p1;
  PitchReference<S> ref;
  ref.theta_d = S(t.theta + 1 * deg);
  Run out;
  const int n = static_cast<int>(duration / T);
  for (int k = 0; k < n; ++k) {
    GliderState<double> x = t.state();
    x[state::theta] += y[0];
    x[state::omega2] = y[1];
    x[state::v1] += y[2];
    x[state::v3] += y[3];
    x[state::r_p1] = r;
    const PilotSample<S> s = c.update(x.cast<S>(), ref);
    const double e = y[0] - 1 * deg;
    if (std::abs(e) > 0.1 * deg) out.settle = (k + 1) * T;
    if (k * T >= duration - 200) {
      out.late_error = std::max(out.late_error, std::abs(e));
      out.late_sends += s.sent;
    }
    r = double(s.r_c);
    y = m.Ad.topLeftCorner<4, 4>() * y + m.Bd.head<4>() * (r - t.r_p1);
  }
  return out;
}
}  // namespace

TEST_CASE("pilot: each cycle nudges the command by k_p times the tan(pitch) error", "[pilot]") {
  PilotPitchParams<double> p;
  CHECK(p.k_p == Approx(0.4 * inch));  // glidersim's pitchPID Kp, in metres
  p.deadband = 0;
  auto c = PilotPitchController<double>::create(p).value();
  GliderState<double> x = GliderState<double>::Zero();
  x[state::r_p1] = 0.005;
  x[state::theta] = 0.3;
  PitchReference<double> ref;
  ref.theta_d = 0.2;
  const PilotSample<double> s = c.update(x, ref);
  // Too nose-up: the mass goes forward, from the measured position.
  CHECK(s.tan_error == Approx(std::tan(0.3) - std::tan(0.2)));
  CHECK(s.r_c == Approx(0.005 + p.k_p * (std::tan(0.3) - std::tan(0.2))));
  CHECK(s.sent);
  // It integrates: the same error nudges again, from the command (not the mass position).
  x[state::r_p1] = -0.01;
  const PilotSample<double> s2 = c.update(x, ref);
  CHECK(s2.r_c == Approx(0.005 + 2 * p.k_p * (std::tan(0.3) - std::tan(0.2))));
  ref.theta_d = 0.3;  // no error: the command stays
  CHECK(c.update(x, ref).r_c == s2.r_c);
}

TEST_CASE("pilot: the drive deadband and the rail", "[pilot]") {
  PilotPitchParams<double> p;
  p.deadband = 0.05 * inch;  // 1.27 mm
  auto c = PilotPitchController<double>::create(p).value();
  GliderState<double> x = GliderState<double>::Zero();
  PitchReference<double> ref;
  x[state::theta] = std::atan(0.05);  // nudge 0.05 k_p = 0.508 mm per cycle
  CHECK_FALSE(c.update(x, ref).sent);
  CHECK_FALSE(c.update(x, ref).sent);  // 1.016 mm accumulated, not yet sent
  const PilotSample<double> s = c.update(x, ref);
  CHECK(s.sent);  // 1.524 mm > 1.27 mm
  CHECK(s.r_c == Approx(3 * 0.05 * p.k_p));
  CHECK(s.command == s.r_c);
  // Far nose-up for long: the command stops at the rail (and does not wind up beyond it).
  x[state::theta] = 1.0;
  PilotSample<double> r{};
  for (int k = 0; k < 50; ++k)
    r = c.update(x, ref);
  CHECK(r.r_c == p.r_p1_max);
  CHECK(r.at_rail);
  x[state::theta] = -1.0;
  CHECK(c.update(x, ref).r_c < p.r_p1_max);  // leaves the rail on the first reversed cycle
}

TEST_CASE("pilot: closed loop on the linear sampled plant", "[pilot]") {
  // Measured on the climb trim (25 deg, 0.3 m/s; 0.97 deg of pitch per mm of mass), 1 deg step.
  SECTION("no deadband: settles to zero error") {
    for (const double T : {1.0, 4.0, 8.0}) {
      CAPTURE(T);
      const Run r = fly<double>(T, 0.0, 600);
      CHECK(r.settle <= 80);  // 53 / 36 / 72 s
      CHECK(r.late_error < 1e-6 * deg);
    }
  }
  SECTION("a Slocum's deadband at its 4 s cycle: the pitch stays within the deadband's worth") {
    // 0.02 in = 0.51 mm of mass is about 0.5 deg of pitch: the law hunts within that, sending a
    // new command every minute or so instead of every cycle.
    const Run deep = fly<double>(4.0, 0.02 * inch, 600);
    CHECK(deep.late_error < 0.5 * deg);
    CHECK(deep.late_sends <= 8);
    const Run shallow = fly<double>(4.0, 0.05 * inch, 600);
    CHECK(shallow.late_error < 1.3 * deg);
    CHECK(shallow.late_sends <= 8);
  }
  SECTION("float and double fly alike") {
    const Run d = fly<double>(4.0, 0.0, 400), f = fly<float>(4.0, 0.0, 400);
    CHECK(std::abs(f.settle - d.settle) <= 4.0);
    CHECK(f.late_error < 1e-3 * deg);
  }
}

TEST_CASE("pilot: refused input and parameters", "[pilot]") {
  auto c = PilotPitchController<double>::create(PilotPitchParams<double>{}).value();
  GliderState<double> x = GliderState<double>::Zero();
  PitchReference<double> ref;
  ref.theta_d = 0.1;
  const PilotSample<double> good = c.update(x, ref);
  ref.theta_d = std::nan("");
  const PilotSample<double> bad = c.update(x, ref);
  CHECK(bad.held);
  CHECK(bad.fault);
  CHECK(bad.r_c == good.r_c);
  CHECK(bad.command == good.command);
  ref.theta_d = 0.1;
  CHECK(c.update(x, ref).fault);  // sticky
  c.reset();
  CHECK_FALSE(c.fault());

  PilotPitchParams<double> p;
  p.k_p = 0;
  CHECK(std::string(PilotPitchController<double>::create(p).error().field) == "k_p");
  p = {};
  p.deadband = -1e-3;
  CHECK(std::string(p.validate().error().field) == "deadband");
  p = {};
  p.r_p1_max = std::nan("");
  CHECK(std::string(p.validate().error().field) == "r_p1_max");
  p = {};
  p.theta_max = 2.0;
  CHECK(std::string(p.validate().error().field) == "theta_max");
}

}  // namespace test_pilot_pitch
