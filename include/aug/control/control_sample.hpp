#pragma once
// What one evaluation of a two-channel structure (SingleLoopController, CascadeController)
// returns: the commands and what a trace shows.

#include "aug/control/references.hpp"
#include "aug/model/state.hpp"

namespace aug::control {

template <class Scalar>
struct ControlSample {
  GliderInput<Scalar> u = GliderInput<Scalar>::Zero();  ///< [w1, u_b]
  Scalar s1{}, s2{};  ///< sliding variables of the pitch and buoyancy loops
  Scalar z1{}, z2{};  ///< super-twisting integrals of the pitch and buoyancy loops
  bool valid = true;
};

}  // namespace aug::control
