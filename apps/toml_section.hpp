// SPDX-License-Identifier: MIT
#pragma once
// One TOML table of a scenario file and the keys it may hold (apps/scenario_file.hpp and the
// sections aug_mc and aug_tune read): every value is checked, and anything the readers did not
// ask for is an unknown key. Errors throw ScenarioError naming the file, the key and its line.
// Key<T> rows (apps/scenario/keys.hpp) tie a TOML key to the field it fills and to the field name
// its validator reports, so an error names the key the user wrote.

#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <string>

#include "aug/core/error_message.hpp"
#include "aug/core/result.hpp"
#include "aug/scenario/names.hpp"
#include "scenario_input.hpp"

namespace aug::apps {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Degrees: the files give angles in degrees.
inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// How a Key's value is read: a finite number or one > 0 (optional, or required), or one >= 0.
enum class Read { number, required_number, positive, required_positive, nonnegative };

/// One TOML key of a table: the field it fills (`of`; nullptr: read by hand) and the name its
/// validator's Error::field gives it. The field holds value * unit (degrees in the file).
template <class T>
struct Key {
  const char* key;
  const char* field;
  double& (*of)(T&) = nullptr;
  Read read = Read::number;
  double unit = 1;
  bool gain = false;  ///< aug_tune may tune it
};

/// The row whose field is `field` (nullptr: none).
template <class T, std::size_t N>
const Key<T>* row_of_field(const Key<T> (&rows)[N], const std::string& field) {
  for (const Key<T>& r : rows)
    if (field == r.field) return &r;
  return nullptr;
}

/// The row of key `key`; a key not in the table is the reader's bug.
template <class T, std::size_t N>
const Key<T>& row_of_key(const Key<T> (&rows)[N], const std::string& key) {
  for (const Key<T>& r : rows)
    if (key == r.key) return r;
  throw std::logic_error("no row for key '" + key + "'");
}

/// One TOML table with the keys it may hold; reports anything else as unknown.
class Section {
 public:
  Section(const toml::table& table, std::string path, std::string file)
      : table_(table), path_(std::move(path)), file_(std::move(file)) {}
  /// A section whose errors on keys it does not hold are reported under `absent` instead (the
  /// [model] keys over the [plant] ones: a model parameter not in [model] is the plant's).
  Section(const toml::table& table, std::string path, std::string file, const Section& absent)
      : Section(table, std::move(path), std::move(file)) {
    absent_ = &absent;
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    if (absent_ && !key.empty() && !table_.get(key)) absent_->fail(key, problem);
    std::string where = file_;
    const toml::node* n = key.empty() ? nullptr : table_.get(key);
    const std::string full = path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key);
    if (!full.empty()) where += ": key '" + full + "'";
    if (n && n->source().begin.line > 0)
      where += " (line " + std::to_string(n->source().begin.line) + ")";
    throw ScenarioError(where + ": " + problem);
  }

  double number(const char* key, double fallback, bool required = false) {
    const toml::node* n = use(key);
    if (!n) {
      if (required) fail(key, "missing (a number is required)");
      return fallback;
    }
    if (!n->is_number()) fail(key, std::string("expected a number, got ") + type_name(*n));
    const double v = n->value<double>().value();
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }

  double positive(const char* key, double fallback, bool required = false) {
    const double v = number(key, fallback, required);
    if (!(v > 0)) fail(key, "must be > 0, got " + shortest(v));
    return v;
  }

  /// A whole number lo..hi (a number without a fraction); the message gives the range.
  long whole(const char* key, long fallback, long lo, long hi) {
    const double v = number(key, double(fallback));
    // hi + 1.0 is exact for hi = LONG_MAX (2^63): a value >= it does not fit a long.
    if (!(v >= double(lo) && v < double(hi) + 1.0 && v == std::floor(v) && long(v) <= hi))
      fail(key, "must be a whole number " + std::to_string(lo) + ".." + std::to_string(hi) +
                    ", got " + shortest(v));
    return long(v);
  }

  /// The shortest text that reads back as `v` (what the user wrote, not std::to_string's %f).
  static std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }

  bool flag(const char* key, bool fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, std::string("expected true or false, got ") + type_name(*n));
    return n->value<bool>().value();
  }

  std::string text(const char* key, const std::string& fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    if (!n->is_string()) fail(key, std::string("expected a string, got ") + type_name(*n));
    return n->value<std::string>().value();
  }

  /// One of the names of enumeration E (aug/scenario/names.hpp); absent: `fallback`.
  template <class E>
  E choice(const char* key, E fallback) {
    const toml::node* n = table_.get(key);
    if (!n) {
      use(key);
      return fallback;
    }
    const std::string v = text(key, "");
    if (const auto e = sim::parse_name<E>(v)) return *e;
    fail(key, "'" + v + "' is not one of: " + sim::name_list<E>());
  }

  bool has(const char* key) const { return table_.get(key) != nullptr; }

  /// A sub-table, or nullptr when absent.
  const toml::table* table(const char* key) {
    const toml::node* n = use(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(key, std::string("expected a table, got ") + type_name(*n));
    return n->as_table();
  }

  Section section(const char* key) {
    static const toml::table empty;
    const toml::table* t = table(key);
    return Section(t ? *t : empty, path_.empty() ? key : path_ + "." + key, file_);
  }

  const toml::array* array_of_tables(const char* key) {
    const toml::node* n = use(key);
    if (!n) return nullptr;
    if (!n->is_array_of_tables())
      fail(key, "expected an array of tables ([[" + std::string(key) + "]])");
    return n->as_array();
  }

  /// Throws for any key that no reader asked for.
  void done() const {
    for (auto&& [k, v] : table_) {
      const std::string key(k.str());
      if (!used_.count(key)) fail(key, "unknown key");
    }
  }

  /// Reads row `k` into its field of `t` (the field's value is the default).
  template <class T>
  void read(const Key<T>& k, T& t) {
    double& v = k.of(t);
    switch (k.read) {
      case Read::number:
        v = number(k.key, v / k.unit) * k.unit;
        break;
      case Read::required_number:
        v = number(k.key, 0, true) * k.unit;
        break;
      case Read::positive:
        v = positive(k.key, v / k.unit) * k.unit;
        break;
      case Read::required_positive:
        v = positive(k.key, 0, true) * k.unit;
        break;
      case Read::nonnegative:
        v = number(k.key, v / k.unit) * k.unit;
        if (v < 0) fail(k.key, "must be >= 0");
        break;
    }
  }

  /// Reads every row of `rows` that has a field, in order.
  template <class T, std::size_t N>
  void read_all(const Key<T> (&rows)[N], T& t) {
    for (const Key<T>& k : rows)
      if (k.of) read(k, t);
  }

  /// Fails on a validator's error under the key `rows` gives its field (the table itself when
  /// no row does).
  template <class T, std::size_t N>
  [[noreturn]] void fail(const Error& e, const Key<T> (&rows)[N]) const {
    const Key<T>* k = row_of_field(rows, e.field);
    fail(k ? k->key : "", to_message(e));
  }

 private:
  const toml::node* use(const char* key) {
    used_.insert(key);
    return table_.get(key);
  }
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::table:
        return "a table";
      case toml::node_type::array:
        return "an array";
      default:
        return "a date/time";
    }
  }

  const toml::table& table_;
  std::string path_, file_;
  std::set<std::string> used_;
  const Section* absent_ = nullptr;
};

/// The TOML of a scenario file; ScenarioError for a file the reader refuses before parsing (a
/// directory, a device, over 1 MB, nested too deep for the parser) or malformed TOML.
inline toml::table parse_scenario_toml(const std::string& file) {
  try {
    return toml::parse(read_scenario_text(file), file);
  } catch (const ScenarioInputError& e) {
    throw ScenarioError(e.what());
  } catch (const toml::parse_error& e) {
    throw ScenarioError(file + ": line " + std::to_string(e.source().begin.line) +
                        ": malformed TOML: " + std::string(e.description()));
  }
}

}  // namespace aug::apps
