// SPDX-License-Identifier: MIT
#pragma once
// Result<T>: a value or an Error, for design and validation functions that must also build
// without exceptions (microcontroller targets). Apps turn an Error into text with
// aug/core/error_message.hpp.

#include <cmath>
#include <limits>

namespace aug {

/// Why an input was refused. Strings are static; nothing here allocates.
struct Error {
  const char* field = "";   ///< name of the offending parameter or argument (paper symbol)
  const char* reason = "";  ///< what is wrong with it
  double value = 0.0;       ///< the offending value
  bool has_limit = false;   ///< whether `limit` carries a bound (e.g. the smallest glide angle)
  double limit = 0.0;
};

/// [[nodiscard]]: a refused Status or Result is never dropped silently.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(const T& value) : value_(value), ok_(true) {}       // NOLINT: implicit by design
  Result(const Error& error) : error_(error), ok_(false) {}  // NOLINT

  bool ok() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  /// Only meaningful when ok().
  const T& value() const noexcept { return value_; }
  /// Only meaningful when !ok().
  const Error& error() const noexcept { return error_; }

 private:
  T value_{};
  Error error_{};
  bool ok_;
};

/// Result for checks that produce no value.
struct Ok {};
using Status = Result<Ok>;

namespace detail {
template <class Scalar>
bool is_finite(Scalar v) noexcept {
  // |v| <= max is false for +-inf and NaN: one mask and one compare (GCC's fabs is a builtin), no
  // <cmath> classification (which differs between embedded libcs) and no branch.
  return std::abs(v) <= std::numeric_limits<Scalar>::max();
}

/// `T::create(p)` of every controller: a T built by its in-place `init(p)` (which validates p),
/// or init's error.
template <class T, class Params>
Result<T> create_by_init(const Params& p) noexcept {
  T c;
  const Status st = c.init(p);
  if (!st) return st.error();
  return c;
}
}  // namespace detail

}  // namespace aug
