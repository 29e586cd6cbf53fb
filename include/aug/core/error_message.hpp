// SPDX-License-Identifier: MIT
#pragma once
// Host-side helpers: turn an aug::Error into a message, or into an exception.
// Not for embedded targets (uses std::string and exceptions).

#include <sstream>
#include <stdexcept>
#include <string>

#include "aug/core/result.hpp"

namespace aug {

/// Thrown by value_or_throw(); what() names the field, the value and the reason.
class InvalidArgument : public std::invalid_argument {
 public:
  explicit InvalidArgument(const Error& e) : std::invalid_argument(to_message(e)), error_(e) {}
  const Error& error() const noexcept { return error_; }

  static std::string to_message(const Error& e) {
    std::ostringstream os;
    os.precision(8);
    os << e.field << " = " << e.value << ": " << e.reason;
    if (e.has_limit) os << " (limit " << e.limit << ")";
    return os.str();
  }

 private:
  Error error_;
};

inline std::string to_message(const Error& e) {
  return InvalidArgument::to_message(e);
}

template <class T>
const T& value_or_throw(const Result<T>& r) {
  if (!r.ok()) throw InvalidArgument(r.error());
  return r.value();
}

inline void throw_if_error(const Status& s) {
  if (!s.ok()) throw InvalidArgument(s.error());
}

}  // namespace aug
