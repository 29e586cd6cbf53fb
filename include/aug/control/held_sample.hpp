// SPDX-License-Identifier: MIT
#pragma once
// The refusal the sampled pitch laws share (lqi, sliding, pilot): a cycle with a non-finite
// input is not acted on; the last accepted sample comes back marked held, and the controller's
// fault latches (sticky until reset()).

namespace aug::control::detail {

/// `last` marked held and faulted; sets `fault`. Sample has bool members held and fault.
template <class Sample>
[[nodiscard]] Sample held_sample(const Sample& last, bool& fault) noexcept {
  fault = true;
  Sample held = last;
  held.held = true;
  held.fault = true;
  return held;
}

}  // namespace aug::control::detail
