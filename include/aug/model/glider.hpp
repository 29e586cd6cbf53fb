// SPDX-License-Identifier: MIT
#pragma once
// The longitudinal glider plant with a moving mass under acceleration input (docs/model.md).
// Stateless: every function is a const function of (t, x, u); the parameters are its only data.

#include <cmath>

#include "aug/model/parameters.hpp"
#include "aug/model/state.hpp"

namespace aug {

/// omega2_dot = f1(x) - g1(x) w1: the pitch channel in the paper's controller form (Eq. 29).
template <class Scalar>
struct PitchSplit {
  Scalar f1;
  Scalar g1;
};

/// Accelerations of the three coupled degrees of freedom.
template <class Scalar>
struct Accelerations {
  Scalar omega2_dot;
  Scalar v1_dot;
  Scalar v3_dot;
};

/// Velocity of the water at the hull, in body axes [m/s] (docs/model.md, "Ocean"): the
/// hydrodynamic forces act on the velocity through the water, v - water. Zero: still water.
template <class Scalar>
struct WaterVelocity {
  Scalar u1 = Scalar(0);  ///< along body x
  Scalar u3 = Scalar(0);  ///< along body z
  /// The water's material acceleration Du/Dt in body axes [m/s^2] (waves, internal waves): the
  /// Froude-Krylov and added-mass forces of the accelerating fluid. Zero: a steady current.
  Scalar a1 = Scalar(0);
  Scalar a3 = Scalar(0);
};

/// Pitch and flow angles of one state (GliderModel::flow): what every evaluation needs of the
/// trigonometry, computed once.
template <class Scalar>
struct Flow {
  Scalar st, ct;  ///< sin, cos of theta
  Scalar u1, u3;  ///< velocity through the water, body axes [m/s]
  Scalar V2, V;   ///< its square and the speed through the water [m^2/s^2, m/s]
  Scalar alpha;   ///< angle of attack atan2(u3, u1) [rad]
};

/// Generalised forces of the equations of motion before the inertia coupling (docs/model.md).
template <class Scalar>
struct BodyForces {
  Scalar X1;  ///< body-x force without the mass-acceleration term [N]
  Scalar X3;  ///< body-z force [N]
  Scalar Y;   ///< pitch moment [N m]
};

template <class Scalar>
class GliderModel {
 public:
  using State = GliderState<Scalar>;
  using Input = GliderInput<Scalar>;
  using Parameters = GliderParameters<Scalar>;

  /// Build from validated parameters (validate() first: this constructor does not check).
  explicit GliderModel(const Parameters& p = Parameters{}) noexcept : p_(p) {}

  /// Validating factory: refuses parameters that fail Parameters::validate().
  static Result<GliderModel> create(const Parameters& p) noexcept {
    const Status s = p.validate();
    if (!s.ok()) return s.error();
    return GliderModel(p);
  }

  const Parameters& parameters() const noexcept { return p_; }
  /// Replace the hydrodynamic coefficients (parameter events of a simulation).
  void set_hydrodynamics(const Hydrodynamics<Scalar>& h) noexcept { p_.hydro = h; }
  /// In place, without a temporary model (an MCU's start-up stack).
  void set_parameters(const Parameters& p) noexcept { p_ = p; }

  // --- derived outputs ---------------------------------------------------------------------------
  /// Net buoyancy, heavy positive: m_em = m_h + m_p + m_b - m_df [kg].
  Scalar m_em(const State& x) const noexcept { return p_.m_h + p_.m_p + x[state::m_b] - p_.m_df; }
  static Scalar alpha(const State& x) noexcept { return std::atan2(x[state::v3], x[state::v1]); }
  static Scalar xi(const State& x) noexcept { return x[state::theta] - alpha(x); }
  static Scalar speed(const State& x) noexcept { return std::hypot(x[state::v1], x[state::v3]); }
  /// Hull + ballast + added mass along body x and z (without the moving mass).
  Scalar m1(const State& x) const noexcept { return p_.m_h + x[state::m_b] + p_.m_f1; }
  Scalar m3(const State& x) const noexcept { return p_.m_h + x[state::m_b] + p_.m_f3; }

  /// The trigonometry of one evaluation: pitch and the flow through the water. body_forces(),
  /// the kinematics and the trace all need it; computed once (one sincos, one atan2, one sqrt).
  static Flow<Scalar> flow(const State& x, const WaterVelocity<Scalar>& water = {}) noexcept {
    using std::cos;
    using std::sin;
    Flow<Scalar> f;
    f.st = sin(x[state::theta]);
    f.ct = cos(x[state::theta]);
    f.u1 = x[state::v1] - water.u1;
    f.u3 = x[state::v3] - water.u3;
    f.V2 = f.u1 * f.u1 + f.u3 * f.u3;
    f.alpha = std::atan2(f.u3, f.u1);
    f.V = std::sqrt(f.V2);
    return f;
  }

  /// flow(x) in still water into `out` from the flow f0 = flow(x0) of a nearby state x0 with
  /// pitch theta0, without libm: sin/cos(theta) by angle addition from x0's, alpha as x0's plus
  /// the angle between the two velocities. Near means |theta - theta0| <= 1e-3 rad and a velocity
  /// turn <= 1e-3 rad (an RK4 stage or a few samples of x0 in gliding flight): there the series
  /// below are exact to double precision and `out` is within 3 ulp of flow(x) (ulps of the larger
  /// of the two values and x0's: an angle crossing zero keeps x0's absolute rounding;
  /// tests/model). Returns false, `out` unchanged, when x is not near x0 (use flow(x)).
  static bool flow_near(Scalar theta0, const Flow<Scalar>& f0, const State& x,
                        Flow<Scalar>& out) noexcept {
    constexpr Scalar near = Scalar(1e-3);  // [rad]: the next series terms are < 1e-21 relative
    const Scalar d = x[state::theta] - theta0;
    const Scalar u1 = x[state::v1], u3 = x[state::v3];
    // The turn of the velocity: atan2(cross, dot) with cross from the (exact) differences, so
    // that it carries no cancellation error.
    const Scalar cross = f0.u1 * (u3 - f0.u3) - f0.u3 * (u1 - f0.u1);
    const Scalar dot = f0.u1 * u1 + f0.u3 * u3;
    if (!(std::abs(d) <= near) || !(dot > Scalar(0)) || !(std::abs(cross) <= near * dot) ||
        !(std::abs(f0.alpha) < Scalar(3)))  // alpha + turn stays within (-pi, pi]
      return false;
    const Scalar d2 = d * d;
    const Scalar sd = d + d * d2 * (Scalar(-1) / Scalar(6) + d2 / Scalar(120));
    const Scalar cd = Scalar(1) - d2 * (Scalar(0.5) - d2 / Scalar(24));
    const Scalar e = cross / dot, e2 = e * e;
    out.st = f0.st * cd + f0.ct * sd;
    out.ct = f0.ct * cd - f0.st * sd;
    out.u1 = u1;
    out.u3 = u3;
    out.V2 = u1 * u1 + u3 * u3;
    out.alpha = f0.alpha + (e + e * e2 * (Scalar(-1) / Scalar(3) + e2 / Scalar(5)));
    out.V = std::sqrt(out.V2);
    return true;
  }

  /// X1, X3, Y of docs/model.md: gravity, hydrodynamics and the Coriolis-like terms.
  /// `water`: the water's velocity in body axes; lift, drag, the hydrodynamic moment and the
  /// added-mass terms act on the velocity through the water (docs/model.md, "Ocean"). Zero
  /// reproduces still water exactly.
  BodyForces<Scalar> body_forces(const State& x,
                                 const WaterVelocity<Scalar>& water = {}) const noexcept {
    return body_forces(x, water, flow(x, water));
  }
  /// The same with the state's flow() already computed (fl = flow(x, water)).
  BodyForces<Scalar> body_forces(const State& x, const WaterVelocity<Scalar>& water,
                                 const Flow<Scalar>& fl) const noexcept {
    BodyForces<Scalar> f = body_forces(x, fl);
    if (water.u1 != Scalar(0) || water.u3 != Scalar(0)) {
      // The added-mass parts of the Coriolis and Munk terms act on the velocity through the
      // water (m_f1, m_f3); the hull's, the ballast's and the moving mass's on the ground's.
      const Scalar omega2 = x[state::omega2];
      f.X1 += p_.m_f3 * water.u3 * omega2;
      f.X3 -= p_.m_f1 * water.u1 * omega2;
      f.Y += (p_.m_f3 - p_.m_f1) * (fl.u1 * fl.u3 - x[state::v1] * x[state::v3]);
    }
    if (water.u1 != Scalar(0) || water.u3 != Scalar(0) || water.a1 != Scalar(0) ||
        water.a3 != Scalar(0)) {
      // The added mass accelerates with the velocity through the water: its rate in body axes is
      // v_dot - (a - omega x water), so M_A (omega x water) and M_A a join the forces; the
      // pressure gradient of the accelerating fluid adds m_df a (Froude-Krylov). With a steady
      // uniform current (a = 0) this makes the motion through the water exactly that of still
      // water (docs/model.md "Currents and waves").
      const Scalar omega2 = x[state::omega2];
      f.X1 += -p_.m_f1 * omega2 * water.u3 + (p_.m_df + p_.m_f1) * water.a1;
      f.X3 += p_.m_f3 * omega2 * water.u1 + (p_.m_df + p_.m_f3) * water.a3;
    }
    return f;
  }
  /// Still water (fl = flow(x)): the forces without the water's terms, no test of the water's
  /// velocity in the simulation's per-stage path.
  BodyForces<Scalar> body_forces(const State& x, const Flow<Scalar>& fl) const noexcept {
    const Scalar omega2 = x[state::omega2];
    const Scalar v1 = x[state::v1], v3 = x[state::v3];
    const Scalar r_p1 = x[state::r_p1], r_p1_dot = x[state::r_p1_dot];
    const Scalar m_p = p_.m_p, r_p3 = p_.r_p3, g = p_.g;
    const Scalar mass1 = m1(x), mass3 = m3(x), m_em0 = m_em(x);
    const auto& h = p_.hydro;

    const Scalar u1 = fl.u1, u3 = fl.u3, V = fl.V, a = fl.alpha;  // through the water
    // Lift L = C_L V^2 across and drag D = C_D V^2 against the flow, in body axes with
    // sin/cos(alpha) = u3 / V, u1 / V: L sin(alpha) - D cos(alpha) = V (C_L u3 - C_D u1) along x,
    // -L cos(alpha) - D sin(alpha) = -V (C_L u1 + C_D u3) along z (no division; zero at rest).
    const Scalar C_L = h.K_L0 + h.K_L * a, C_D = h.K_D0 + h.K_D * a * a;
    const Scalar M_DL2 =
        (h.K_M0 + h.K_M * a) * fl.V2 + h.K_q1 * omega2 + h.K_q2 * omega2 * std::abs(omega2);

    // Moving-mass momentum (the paper's Eq. 16 misses r_p1_dot and the r_p3 omega2 term).
    const Scalar P_p1 = m_p * (v1 + r_p1_dot + r_p3 * omega2);
    const Scalar P_p3 = m_p * (v3 - r_p1 * omega2);
    const Scalar st = fl.st, ct = fl.ct;
    BodyForces<Scalar> f;
    f.X1 = -mass3 * v3 * omega2 - P_p3 * omega2 - m_em0 * g * st + V * (C_L * u3 - C_D * u1);
    f.X3 = mass1 * v1 * omega2 + P_p1 * omega2 + m_em0 * g * ct - V * (C_L * u1 + C_D * u3);
    f.Y = (mass3 - mass1) * v1 * v3 - (r_p1 * P_p1 + r_p3 * P_p3) * omega2 -
          m_p * g * (r_p1 * ct + r_p3 * st) + M_DL2;
    // The ballast's weight at r_b forward of the centre of buoyancy (Graver's model; its inertia,
    // m_b r_b^2 ~ 0.01 kg m^2 against J2 = 12, is neglected).
    if (p_.r_b != Scalar(0)) f.Y -= x[state::m_b] * g * p_.r_b * ct;
    return f;
  }

  /// Closed-form solution of the 3x3 inertia system for a moving-mass acceleration w1.
  Accelerations<Scalar> accelerations(const State& x, Scalar w1,
                                      const WaterVelocity<Scalar>& water = {}) const noexcept {
    return accelerations(x, w1, body_forces(x, water));
  }
  /// The same from the state's body_forces() (already evaluated, e.g. with its flow()).
  Accelerations<Scalar> accelerations(const State& x, Scalar w1,
                                      const BodyForces<Scalar>& f) const noexcept {
    const Scalar omega2 = x[state::omega2];
    const Scalar r1 = x[state::r_p1], r1_dot = x[state::r_p1_dot];
    const Scalar mp = p_.m_p, r3 = p_.r_p3, J2 = p_.J2;
    const Scalar mass1 = m1(x), mass3 = m3(x);
    const Scalar M1 = mp + mass1, M3 = mp + mass3;  // total translational inertia per axis
    const Scalar c = r1_dot * omega2;

    // Cramer's rule on the 3x3 inertia system (docs/model.md), its cofactors factored:
    // P1, P3 the moving mass's first moments, B1, B3 the cofactors' shared parts, and the forces
    // as they enter with the mass's acceleration w1 and the rail's Coriolis term c.
    const Scalar a = determinant(x);
    const Scalar P1 = mp * r1, P3 = mp * r3;
    const Scalar B1 = J2 * M1 + P3 * mass1 * r3, B3 = J2 * M3 + P1 * mass3 * r1;
    const Scalar Q1 = f.X1 + mass1 * w1, Q3 = f.X3 - mass3 * c;
    Accelerations<Scalar> acc;
    acc.omega2_dot = (M1 * (M3 * f.Y + P1 * Q3) - P3 * M3 * Q1) / a;
    acc.v1_dot = (B3 * (f.X1 - mp * w1) + P3 * (M3 * (r3 * f.X1 - f.Y) - P1 * Q3)) / a;
    acc.v3_dot = (B1 * (f.X3 + mp * c) + P1 * (M1 * (f.Y + r1 * f.X3) - P3 * Q1)) / a;
    return acc;
  }

  /// Determinant a of the inertia matrix (the paper's Eq. 12 lacks the square on r_p3); > 0.
  Scalar determinant(const State& x) const noexcept {
    const Scalar mp = p_.m_p, r1 = x[state::r_p1], r3 = p_.r_p3;
    const Scalar mass1 = m1(x), mass3 = m3(x);
    return p_.J2 * (mp + mass1) * (mp + mass3) + mp * mass3 * (mp + mass1) * r1 * r1 +
           mp * mass1 * (mp + mass3) * r3 * r3;
  }

  /// omega2_dot = f1 - g1 w1. g1 = m_p m1 (m_p + m3) r_p3 / a > 0 for r_p3 > 0.
  PitchSplit<Scalar> pitch_split(const State& x) const noexcept {
    const Scalar g1 = p_.m_p * m1(x) * (p_.m_p + m3(x)) * p_.r_p3 / determinant(x);
    return {accelerations(x, Scalar(0)).omega2_dot, g1};
  }

  /// dx/dt for input u = [w1, u_b]; allocation-free. `water`: the water's velocity in body axes
  /// (the hydrodynamics see v - water; the kinematics x_dot, z_dot are over ground).
  State derivative(Scalar t, const State& x, const Input& u,
                   const WaterVelocity<Scalar>& water = {}) const noexcept {
    // One flow() per evaluation: the forces and the kinematics share sin/cos(theta).
    return derivative(t, x, u, water, flow(x, water));
  }
  /// The same with the state's flow() already computed (fl = flow(x, water)); `moment`: an
  /// external pitch moment [N m, nose up positive] added to the hydrodynamic one (a disturbance).
  State derivative(Scalar /*t*/, const State& x, const Input& u, const WaterVelocity<Scalar>& water,
                   const Flow<Scalar>& fl, Scalar moment = Scalar(0)) const noexcept {
    BodyForces<Scalar> f = body_forces(x, water, fl);
    f.Y += moment;
    return derivative_from(x, u, fl, f);
  }
  /// Still water, the state's flow() already computed (fl = flow(x)).
  State derivative(Scalar /*t*/, const State& x, const Input& u, const Flow<Scalar>& fl,
                   Scalar moment = Scalar(0)) const noexcept {
    BodyForces<Scalar> f = body_forces(x, fl);
    f.Y += moment;
    return derivative_from(x, u, fl, f);
  }

 private:
  // dx/dt from the state's flow and forces.
  State derivative_from(const State& x, const Input& u, const Flow<Scalar>& fl,
                        const BodyForces<Scalar>& f) const noexcept {
    const Accelerations<Scalar> acc = accelerations(x, u[input::w1], f);
    const Scalar v1 = x[state::v1], v3 = x[state::v3];
    State dx;
    dx[state::theta] = x[state::omega2];
    dx[state::omega2] = acc.omega2_dot;
    dx[state::v1] = acc.v1_dot;
    dx[state::v3] = acc.v3_dot;
    dx[state::r_p1] = x[state::r_p1_dot];
    dx[state::r_p1_dot] = u[input::w1];
    dx[state::m_b] = u[input::u_b];
    dx[state::x] = v1 * fl.ct + v3 * fl.st;
    dx[state::z] = -v1 * fl.st + v3 * fl.ct;
    return dx;
  }

  Parameters p_;
};

}  // namespace aug
