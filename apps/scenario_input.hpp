#pragma once
// The text of a scenario file, checked before the TOML parser sees it (issue 16): a directory, a
// device or a FIFO, an unreadable file, a file over 1 MB, and nesting that could exhaust the stack
// of toml++'s recursive parser (table headers or dotted keys with thousands of parts, thousands of
// nested brackets) are refused with a message naming the file. Every shipped scenario is a few kB
// with keys of two or three parts. So are the inputs on which toml++ 3.3 (Debian 12's) reaches
// __builtin_unreachable, i.e. undefined behaviour, in its Unicode whitespace test (upstream
// marzer/tomlplusplus issues 190 and 295, fixed after 3.3): a non-ASCII character where it tests
// for whitespace (outside strings and comments, or after a backslash in a multi-line basic
// string), and control characters, which TOML forbids everywhere but which let its reader go on;
// and a '}' inside an array, where toml++ 3.3 asserts (an assumption in a release build).
// Refusing them takes a scan of strings and comments (below), not a second TOML parser.

#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aug::apps {

/// Refusals of read_scenario_text; the message names the file and, for nesting, the line.
class ScenarioInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxScenarioBytes = std::size_t(1) << 20;  ///< 1 MB
inline constexpr int kMaxScenarioNesting = 64;  ///< brackets/braces open at once
inline constexpr int kMaxKeyParts = 64;         ///< '.' outside strings on one line, + 1

/// Throws ScenarioInputError when `text` nests deeper than the limits above or holds what toml++
/// 3.3 cannot take safely (see the top of this file). Strings (basic, literal, multi-line) and
/// comments are skipped; the one '.' of a number is a decimal point.
inline void check_scenario_text(const std::string& file, const std::string& text) {
  int depth = 0, dots = 0, line = 1;
  char open[kMaxScenarioNesting + 2] = {};  // the open brackets, innermost last (depth of them)
  bool line_start = true;                   // only blanks so far on this line
  const std::size_t n = text.size();
  const auto fail = [&](const std::string& what) {
    throw ScenarioInputError(file + ": line " + std::to_string(line) + ": " + what);
  };
  const auto digit = [&](std::size_t k) { return k < n && text[k] >= '0' && text[k] <= '9'; };
  const auto bare = [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-' || ch == '+' || ch == '.' || ch == ':';
  };
  const std::string too_many_parts = "a key or table header with more than " +
                                     std::to_string(kMaxKeyParts) +
                                     " dotted parts (refused before parsing)";
  const auto key_start = [](char ch) {  // what a key (segment) may start with
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-' || ch == '"' || ch == '\'';
  };
  for (std::size_t i = 0; i < n; ++i) {  // control characters: invalid TOML anywhere
    const unsigned char u = static_cast<unsigned char>(text[i]);
    if (u == '\n') ++line;
    if ((u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "U+%04X", unsigned(u));
      fail(std::string("a control character ") + code +
           " (TOML allows only tab, line feed and carriage return; refused before parsing)");
    }
  }
  line = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    const bool at_line_start = line_start;
    line_start = (c == '\n') || (line_start && (c == ' ' || c == '\t' || c == '\r'));
    if (c == '\n') {
      ++line;
      dots = 0;
    } else if (c == '#') {
      while (i + 1 < n && text[i + 1] != '\n')
        ++i;
    } else if (c == '"' || c == '\'') {
      const bool multi = text.compare(i, 3, std::string(3, c)) == 0;
      i += multi ? 3 : 1;
      for (; i < n; ++i) {
        if (text[i] == '\n') {
          ++line;
          if (!multi) break;  // unterminated: the parser reports it
        }
        if (c == '"' && text[i] == '\\') {
          if (multi) {  // toml++ 3.3 tests what follows for whitespace, past a line ending too
            std::size_t j = i + 1;
            while (j < n &&
                   (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n'))
              ++j;
            if (j < n && static_cast<unsigned char>(text[j]) >= 0x80)
              fail(
                  "a non-ASCII character after a backslash in a multi-line string (write it as "
                  "a \\u escape; refused before parsing)");
          }
          ++i;
          if (i < n && text[i] == '\n') ++line;
          continue;
        }
        if (text[i] == c && (!multi || text.compare(i, 3, std::string(3, c)) == 0)) {
          if (multi) i += 2;
          break;
        }
      }
    } else if (c == '[' && at_line_start && depth == 0) {
      // A table header: toml++ 3.3 asserts (undefined behaviour where assertions become
      // assumptions) on a header that does not start with a key, e.g. "[;a]" (found by fuzzing).
      std::size_t j = i + 1;
      if (j < n && text[j] == '[') ++j;
      while (j < n && (text[j] == ' ' || text[j] == '\t'))
        ++j;
      if (j >= n || !key_start(text[j]))
        fail("a table header must start with a key name (refused before parsing)");
      open[depth++] = 'h';  // a header, not an array
    } else if (c == '[' || c == '{') {
      if (depth + 1 > kMaxScenarioNesting)
        fail("nested deeper than " + std::to_string(kMaxScenarioNesting) +
             " brackets (refused before parsing)");
      open[depth++] = c;
    } else if (c == ']' || c == '}') {
      if (c == '}' && depth > 0 && open[depth - 1] == '[')
        fail("a '}' inside an array (refused before parsing)");
      if (depth > 0) --depth;
    } else if (bare(c)) {
      // A bare token (key parts, a number, a date): its dots separate key parts, unless it is
      // a number or date with one decimal point.
      int in_token = 0;
      const std::size_t start = i;
      for (; i < n && bare(text[i]); ++i)
        in_token += text[i] == '.';
      const bool number =
          digit(start) || ((text[start] == '+' || text[start] == '-') && digit(start + 1));
      --i;
      dots += (number && in_token <= 1) ? 0 : in_token;
      if (dots >= kMaxKeyParts) fail(too_many_parts);
      // A quote right after a bare value (or a key not ending in the '.' of a dotted key) is
      // invalid; toml++ 3.3 reads such a value on through the quote, testing each character
      // for whitespace (the undefined behaviour above on a non-ASCII one; found by fuzzing).
      if (i + 1 < n && (text[i + 1] == '"' || text[i + 1] == '\'') && (number || text[i] != '.'))
        fail("a quote right after a bare value or key (refused before parsing)");
    } else if (c == '.') {
      if (++dots >= kMaxKeyParts) fail(too_many_parts);
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      // Invalid TOML outside strings and comments, and toml++ 3.3's whitespace test reaches
      // __builtin_unreachable (undefined behaviour) on e.g. U+00A1 there (found by fuzzing).
      fail("a non-ASCII character outside a string or comment (refused before parsing)");
    }
  }
}

/// Reads a scenario file: a regular file of at most kMaxScenarioBytes, nested within the limits.
inline std::string read_scenario_text(const std::string& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    const int err = errno;
    throw ScenarioInputError(file + ": cannot read: " + std::strerror(err));
  }
  if (S_ISDIR(st.st_mode)) throw ScenarioInputError(file + ": is a directory, not a scenario file");
  if (!S_ISREG(st.st_mode))
    throw ScenarioInputError(file + ": not a regular file (a device, FIFO or socket)");
  if (std::size_t(st.st_size) > kMaxScenarioBytes)
    throw ScenarioInputError(file + ": " + std::to_string(st.st_size) +
                             " bytes, beyond the limit of 1 MB for a scenario file");
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) {
    const int err = errno;
    throw ScenarioInputError(file + ": cannot read: " + std::strerror(err));
  }
  std::string text;
  char buf[1 << 14];
  std::size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, got);
    if (text.size() > kMaxScenarioBytes) break;  // grew while being read
  }
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) throw ScenarioInputError(file + ": cannot read: " + std::strerror(err));
  if (text.size() > kMaxScenarioBytes)
    throw ScenarioInputError(file + ": beyond the limit of 1 MB for a scenario file");
  check_scenario_text(file, text);
  return text;
}

}  // namespace aug::apps
