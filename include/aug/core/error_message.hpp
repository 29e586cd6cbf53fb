// SPDX-License-Identifier: MIT
#pragma once
// Host-side helpers: turn an aug::Error into a message, or into an exception; Expected<T>, the
// Result of host code whose refusals are composed messages (the scenario runner's).
// Not for embedded targets (uses std::string and exceptions).

#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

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

/// Why host code refused: the whole message (what, which key or name, the value).
struct Failure {
  std::string message;
};

/// A value or a Failure: the library's host-side functions (the scenario runner) return it;
/// the apps turn a Failure into an exception or an exit code at their boundary.
template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}              // NOLINT: implicit by design
  Expected(Failure failure) : failure_(std::move(failure)) {}  // NOLINT
  /// An Error of the core, prefixed with where it came from ("cascade.stw: ").
  static Expected from(const Error& e, const std::string& where = "") {
    return Failure{where + to_message(e)};
  }

  bool ok() const noexcept { return value_.has_value(); }
  explicit operator bool() const noexcept { return ok(); }
  /// Only meaningful when ok().
  const T& value() const& noexcept { return *value_; }
  T&& value() && noexcept { return std::move(*value_); }
  /// Only meaningful when !ok().
  const std::string& error() const noexcept { return failure_.message; }
  const Failure& failure() const noexcept { return failure_; }

 private:
  std::optional<T> value_;
  Failure failure_{};
};

/// The value, or std::invalid_argument with the failure's message (the apps' boundary).
template <class T>
T value_or_throw(Expected<T>&& r) {
  if (!r.ok()) throw std::invalid_argument(r.error());
  return std::move(r).value();
}

}  // namespace aug
