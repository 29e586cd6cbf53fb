// SPDX-License-Identifier: MIT
// float and double give the same closed loop on a short run (the float build is what a
// microcontroller runs).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "aug/control/generalized_super_twisting.hpp"
#include "aug/control/super_twisting.hpp"
#include "aug/control/variable_gain_super_twisting.hpp"
#include "scalar_plant.hpp"

using aug::control::Discretisation;
using aug::control::GeneralizedSuperTwisting;
using aug::control::SuperTwisting;
using aug::control::VariableGainSuperTwisting;

namespace {

template <class Scalar>
struct Controllers {
  SuperTwisting<Scalar> stw;
  GeneralizedSuperTwisting<Scalar> gstw;
  VariableGainSuperTwisting<Scalar> vgstw;
};

template <class Scalar>
Controllers<Scalar> make_all(Discretisation disc) {
  typename SuperTwisting<Scalar>::Params a;
  a.k1 = Scalar(1.5);
  a.k2 = Scalar(1.1);
  a.discretisation = disc;
  a.limits.v_min = Scalar(-2);
  a.limits.v_max = Scalar(2);
  typename GeneralizedSuperTwisting<Scalar>::Params b;
  b.k1 = Scalar(3);
  b.k2 = Scalar(4);
  b.k3 = Scalar(1);
  b.discretisation = disc;
  typename VariableGainSuperTwisting<Scalar>::Params c;
  c.beta = Scalar(1);
  c.epsilon = Scalar(0.5);
  c.delta = Scalar(0.1);
  c.k3 = Scalar(0.5);
  c.bounds = {Scalar(0), Scalar(2)};
  c.discretisation = disc;
  return {SuperTwisting<Scalar>::create(a).value(),
          GeneralizedSuperTwisting<Scalar>::create(b).value(),
          VariableGainSuperTwisting<Scalar>::create(c).value()};
}

// Largest |v_float - v_double| over n samples of s_dot = v + 0.5 sin 2t, each in its precision.
template <class Update>
double max_difference(Update&& update, int n) {
  const aug_test::Sine<float> df;
  const aug_test::Sine<double> dd;
  const double h = 1e-3;
  float s_f = 1.0f;
  double s_d = 1.0;
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    float v_f = 0.0f;
    double v_d = 0.0;
    update(s_f, s_d, static_cast<float>(h), h, v_f, v_d);
    worst = std::max(worst, std::abs(static_cast<double>(v_f) - v_d));
    s_f += static_cast<float>(h) * v_f + df.integral(static_cast<float>(t), static_cast<float>(h));
    s_d += h * v_d + dd.integral(t, h);
  }
  return worst;
}

}  // namespace

TEST_CASE("float and double agree on a short run", "[control][float]") {
  for (const auto disc : {Discretisation::explicit_euler, Discretisation::implicit}) {
    auto f = make_all<float>(disc);
    auto d = make_all<double>(disc);
    const int n = 500;  // 0.5 s: the reaching phase, before s is within float resolution
    const double stw = max_difference(
        [&](float sf, double sd, float hf, double hd, float& vf, double& vd) {
          vf = f.stw.update(sf, hf);
          vd = d.stw.update(sd, hd);
        },
        n);
    const double gstw = max_difference(
        [&](float sf, double sd, float hf, double hd, float& vf, double& vd) {
          vf = f.gstw.update(sf, hf);
          vd = d.gstw.update(sd, hd);
        },
        n);
    const double vgstw = max_difference(
        [&](float sf, double sd, float hf, double hd, float& vf, double& vd) {
          vf = f.vgstw.update(sf, hf);
          vd = d.vgstw.update(sd, hd);
        },
        n);
    WARN("discretisation " << static_cast<int>(disc) << ": max |v_float - v_double| STW " << stw
                           << ", GSTW " << gstw << ", VGSTW " << vgstw);
    // |v| is up to ~7 here; float rounding (6e-8 relative) accumulates over the run.
    CHECK(stw < 3e-4);
    CHECK(gstw < 3e-4);
    CHECK(vgstw < 3e-4);
    CHECK(f.stw.z() == Approx(d.stw.z()).margin(1e-4));
    CHECK(f.gstw.z() == Approx(d.gstw.z()).margin(1e-4));
    CHECK(f.vgstw.z() == Approx(d.vgstw.z()).margin(1e-4));
    CHECK(f.vgstw.gains().k1 == Approx(d.vgstw.gains().k1).epsilon(1e-6));
    // the runs did something: the outputs are far from their start
    CHECK(std::abs(d.stw.z()) > 0.1);
  }
}
