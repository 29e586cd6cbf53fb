// SPDX-License-Identifier: MIT
#pragma once
// A second plant for the sim layer's and the apps' tests: a damped pendulum with its own state,
// input, reference, world (disturbance torque, an inertia event, envelope) and trace row, and a
// super-twisting controller for it. Nothing of the glider is used
// (tests/sim/test_second_plant.cpp, tests/apps/pendulum_app.hpp).
#include <array>
#include <cmath>
#include <cstdio>

#include <Eigen/Core>

#include "aug/control/super_twisting.hpp"
#include "aug/record/columns.hpp"
#include "aug/sim/closed_loop.hpp"

namespace pendulum {

using State = Eigen::Vector2d;              ///< [phi, phi_dot]
using Input = Eigen::Matrix<double, 1, 1>;  ///< torque [N m]

struct Params {
  double g_over_l = 9.81;  ///< [1/s^2]; 0 = no gravity (a damped rotor, solvable in closed form)
  double damping = 0.5;    ///< viscous damping b [1/s]
  double inertia = 0.2;    ///< J [kg m^2]
};

/// The pendulum's world: a disturbance torque, one inertia change, the envelope.
struct World {
  double torque_amplitude = 0;  ///< d(t) = a sin(w t) [N m]
  double torque_omega = 0;      ///< w [rad/s]
  double event_time = -1;       ///< at this time the inertia is scaled (< 0: never)
  double inertia_factor = 1;
  double phi_max = 3.0;  ///< [rad]
  double rate_max = 20;  ///< [rad/s]
};

struct Reference {
  double phi_d = 0;  ///< [rad]
};

struct Known {};  ///< the controller is told nothing of the disturbance

struct Row {
  double t = 0, phi = 0, phi_dot = 0, phi_ref = 0, torque = 0, disturbance = 0, s = 0, z = 0;
};

class Plant {
 public:
  using State = pendulum::State;
  using Input = pendulum::Input;
  using Reference = pendulum::Reference;
  using Known = pendulum::Known;
  using Row = pendulum::Row;

  Plant(const Params& p, const World& w) : p_(p), w_(w) {}

  const Params& params() const noexcept { return p_; }

  void apply_events(double t) noexcept {
    if (!event_applied_ && w_.event_time >= 0 && t >= w_.event_time - 1e-12) {
      p_.inertia *= w_.inertia_factor;
      event_applied_ = true;
    }
  }
  State derivative(double t, const State& x, const Input& u) const noexcept {
    const double torque = u[0] + disturbance(t, x)[0];
    return State(x[1], -p_.g_over_l * std::sin(x[0]) - p_.damping * x[1] + torque / p_.inertia);
  }
  Input disturbance(double t, const State&) const noexcept {
    return Input(w_.torque_amplitude * std::sin(w_.torque_omega * t));
  }
  Known known(const Input&) const noexcept { return {}; }
  aug::sim::EnvelopeCheck check(const State& x) const noexcept {
    aug::sim::EnvelopeCheck c;
    const char* why = nullptr;
    if (!x.allFinite())
      why = "state not finite";
    else if (std::abs(x[0]) > w_.phi_max)
      why = "|phi| > phi_max";
    else if (std::abs(x[1]) > w_.rate_max)
      why = "|phi_dot| > rate_max";
    if (why) {
      c.inside = false;
      std::snprintf(c.reason, sizeof c.reason, "%s", why);
    }
    return c;
  }
  template <class Sample>
  Row row(double t, const State& x, const Reference& ref, const Sample& cs,
          const Input& d) const noexcept {
    return {t, x[0], x[1], ref.phi_d, cs.u[0], d[0], cs.s, cs.z};
  }

 private:
  Params p_;
  World w_;
  bool event_applied_ = false;
};

struct Sample {
  Input u = Input::Zero();
  double s = 0;  ///< sliding variable c e + e_dot [rad/s]
  double z = 0;  ///< super-twisting integral used for this sample's output [rad/s^2]
};

/// Super-twisting on s = c e + e_dot with the nominal model's terms cancelled:
/// u = J (g/l sin(phi) + b phi_dot - c phi_dot + v), so that s_dot = v + d/J for the nominal plant.
class Controller {
 public:
  static constexpr int integral_count = 1;
  using Integrals = Eigen::Matrix<double, 1, 1>;

  Controller(double c, const Params& nominal, const aug::control::SuperTwistingParams<double>& g)
      : c_(c), nominal_(nominal), stw_(aug::control::SuperTwisting<double>::create(g).value()) {}

  Sample update(const State& x, const Reference& ref, double dt, const Known&) {
    const double s = sliding(x, ref);
    const double z = stw_.z();
    return command(x, s, stw_.update(s, dt), z);
  }

  Integrals initial_integrals(const State&) const { return Integrals::Zero(); }
  Sample continuous(const State& x, const Reference& ref, const Integrals& z, Integrals& z_dot,
                    const Known&) const {
    const double s = sliding(x, ref);
    const auto d = stw_.continuous(s, z[0]);
    z_dot[0] = d.z_dot;
    return command(x, s, d.v, z[0]);
  }

 private:
  double sliding(const State& x, const Reference& ref) const {
    return c_ * (x[0] - ref.phi_d) + x[1];
  }
  Sample command(const State& x, double s, double v, double z) const {
    const Params& n = nominal_;
    Sample cs;
    cs.u[0] = n.inertia * (n.g_over_l * std::sin(x[0]) + n.damping * x[1] - c_ * x[1] + v);
    cs.s = s;
    cs.z = z;
    return cs;
  }

  double c_;
  Params nominal_;
  aug::control::SuperTwisting<double> stw_;
};

/// Disturbance d/J = sin(2 t) rad/s^2: |d(d/J)/dt| <= 2; the gains are Levant's for L = 4.
inline aug::control::SuperTwistingParams<double> gains() {
  return aug::control::SuperTwistingParams<double>::from_lipschitz_bound(4.0).value();
}

}  // namespace pendulum

namespace aug::sim {
template <>
struct Columns<pendulum::Row> {
  using R = pendulum::Row;
  static constexpr std::array<Column<R>, 8> list{{
      {"t", "s", "time", [](const R& r) { return r.t; }},
      {"phi", "rad", "pendulum angle", [](const R& r) { return r.phi; }},
      {"phi_dot", "rad/s", "angular rate", [](const R& r) { return r.phi_dot; }},
      {"phi_ref", "rad", "angle reference", [](const R& r) { return r.phi_ref; }},
      {"torque", "N m", "torque command, held until the next row",
       [](const R& r) { return r.torque; }},
      {"disturbance", "N m", "disturbance torque at t", [](const R& r) { return r.disturbance; }},
      {"s", "rad/s", "sliding variable", [](const R& r) { return r.s; }},
      {"z", "rad/s^2", "super-twisting integral", [](const R& r) { return r.z; }},
  }};
};
}  // namespace aug::sim
