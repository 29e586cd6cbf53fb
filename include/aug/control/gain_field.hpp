// SPDX-License-Identifier: MIT
#pragma once
// The gains of a super-twisting algorithm by name: what a scenario reader reads and a tuner
// tunes, declared beside the parameters they fill (each Params' gain_fields()), so that a new
// algorithm brings its own keys.

namespace aug::control {

/// What a gain must be (validate() refuses anything else); required: a file must give it.
enum class GainRule { required_positive, non_negative, number };

template <class Params>
struct GainField {
  const char* name;  ///< the key in a scenario file and the field validate() names
  typename Params::Scalar& (*of)(Params&);
  GainRule rule = GainRule::number;
  bool tunable = true;  ///< a tuner may vary it (bounds of the disturbance are not gains)
};

}  // namespace aug::control
