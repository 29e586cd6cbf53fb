// SPDX-License-Identifier: MIT
#pragma once
// The text of a scenario file, made safe before the TOML parser sees it.
//
// Refused with a message naming the file: a directory, a device or a FIFO, an unreadable file, a
// file over 1 MB, control characters (TOML forbids them everywhere), nesting that could exhaust
// the stack of toml++'s recursive parser (table headers or dotted keys with thousands of parts,
// thousands of nested brackets), and two shapes on which toml++ 3.3 (Debian 12's) asserts, which
// a release build turns into assumptions: a table header that does not start with a key, and a
// '}' inside an array. Every shipped scenario is a few kB with keys of two or three parts.
//
// toml++ 3.3 reaches __builtin_unreachable (undefined behaviour) in its non-ASCII whitespace test
// (upstream marzer/tomlplusplus #190 and #295, fixed after 3.3), and the inputs that get
// there come in many shapes. So the parser is never given a non-ASCII byte: every byte of the text
// toml++ reads is below 0x80, hence every code point it classifies is ASCII, and its Unicode
// tables return at their first range test. To keep the meaning of valid TOML:
//   - comments are blanked (their text is not TOML's business);
//   - a non-ASCII character in a basic string becomes a \uXXXX or \UXXXXXXXX escape, which TOML
//     decodes to the same characters;
//   - a literal string ('...' or '''...''') that holds one becomes the equal basic string;
//   - a non-ASCII character anywhere else (a bare key, a value) is invalid TOML and is refused
//     with its line and column, as is a byte sequence that is not UTF-8;
//   - a UTF-8 byte-order mark at the start (what some editors write) is dropped.
// Lines stay where they were, so the parser's line numbers are the file's; its column numbers
// count the rewritten line. The scan below follows TOML's lexical rules for strings and comments
// only; it is not a second TOML parser.

#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aug::apps {

/// Refusals of read_scenario_text; the message names the file and, where it can, the line.
class ScenarioInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxScenarioBytes = std::size_t(1) << 20;  ///< 1 MB
inline constexpr int kMaxScenarioNesting = 64;  ///< brackets/braces open at once
inline constexpr int kMaxKeyParts = 64;         ///< '.' outside strings on one line, + 1

namespace detail {

/// The code point of the UTF-8 sequence at text[i] and its length in bytes; length 0 when the
/// bytes there are not UTF-8 (overlong forms, surrogates and values past U+10FFFF included).
inline std::size_t decode_utf8(const std::string& text, std::size_t i, std::uint32_t& cp) {
  const auto byte = [&](std::size_t k) {
    return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u;
  };
  const unsigned b0 = byte(i);
  const auto cont = [&](std::size_t k, unsigned lo, unsigned hi) {
    const unsigned b = byte(k);
    return b >= lo && b <= hi;
  };
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  if (b0 >= 0xC2 && b0 <= 0xDF && cont(i + 1, 0x80, 0xBF)) {
    cp = ((b0 & 0x1Fu) << 6) | (byte(i + 1) & 0x3Fu);
    return 2;
  }
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const unsigned lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
    if (!cont(i + 1, lo, hi) || !cont(i + 2, 0x80, 0xBF)) return 0;
    cp = ((b0 & 0x0Fu) << 12) | ((byte(i + 1) & 0x3Fu) << 6) | (byte(i + 2) & 0x3Fu);
    return 3;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const unsigned lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
    if (!cont(i + 1, lo, hi) || !cont(i + 2, 0x80, 0xBF) || !cont(i + 3, 0x80, 0xBF)) return 0;
    cp = ((b0 & 0x07u) << 18) | ((byte(i + 1) & 0x3Fu) << 12) | ((byte(i + 2) & 0x3Fu) << 6) |
         (byte(i + 3) & 0x3Fu);
    return 4;
  }
  return 0;
}

/// "line L, column C" of byte `pos` (columns count characters, from 1).
inline std::string text_position(const std::string& text, std::size_t pos) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k < pos && k < text.size(); ++k) {
    const unsigned char u = static_cast<unsigned char>(text[k]);
    if (u == '\n') {
      ++line;
      column = 1;
    } else if ((u & 0xC0u) != 0x80u) {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace detail

/// The text toml++ is given for `text`: ASCII only, with the meaning of valid TOML kept (see the
/// top of this file). Throws ScenarioInputError, naming `file` and the position, for what is
/// refused before parsing.
inline std::string scenario_parser_text(const std::string& file, const std::string& text) {
  const std::size_t n = text.size();
  std::string out;
  out.reserve(n + n / 8);
  const auto fail = [&](std::size_t pos, const std::string& what) {
    throw ScenarioInputError(file + ": " + detail::text_position(text, pos) + ": " + what +
                             " (refused before parsing)");
  };
  const auto code = [](std::uint32_t cp) {
    char b[16];
    std::snprintf(b, sizeof b, "U+%04X", unsigned(cp));
    return std::string(b);
  };
  // The escape of the non-ASCII character at text[i] (UTF-8 checked); returns its byte length.
  const auto escape_at = [&](std::size_t i) {
    std::uint32_t cp = 0;
    const std::size_t len = detail::decode_utf8(text, i, cp);
    if (len == 0) fail(i, "a byte sequence that is not UTF-8 (TOML files are UTF-8)");
    char b[16];
    if (cp <= 0xFFFF)
      std::snprintf(b, sizeof b, "\\u%04X", unsigned(cp));
    else
      std::snprintf(b, sizeof b, "\\U%08X", unsigned(cp));
    out += b;
    return len;
  };
  const auto non_ascii = [&](std::size_t k) {
    return k < n && static_cast<unsigned char>(text[k]) >= 0x80;
  };
  const auto quotes_at = [&](std::size_t k, char q) {  // the run of quotes q starting at k
    std::size_t r = 0;
    while (k + r < n && text[k + r] == q)
      ++r;
    return r;
  };

  for (std::size_t i = 0; i < n; ++i) {  // control characters: invalid TOML anywhere
    const unsigned char u = static_cast<unsigned char>(text[i]);
    if ((u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f)
      fail(i, "a control character " + code(u) +
                  " (TOML allows only tab, line feed and carriage return)");
  }

  int depth = 0, dots = 0;
  // The last character outside strings and comments other than blanks and line ends ('"' for a
  // string, 'a' for a bare token): a bare token after '=', or after '[' or ',' in an array, is a
  // value.
  char prev = '\n';
  char open[kMaxScenarioNesting + 2] = {};  // the open brackets, innermost last (depth of them)
  bool line_start = true;                   // only blanks so far on this line
  const auto digit = [&](std::size_t k) { return k < n && text[k] >= '0' && text[k] <= '9'; };
  const auto bare = [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-' || ch == '+' || ch == '.' || ch == ':';
  };
  const auto key_start = [](char ch) {  // what a key (segment) may start with
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-' || ch == '"' || ch == '\'';
  };
  const std::string too_many_parts =
      "a key or table header with more than " + std::to_string(kMaxKeyParts) + " dotted parts";

  // A bare value text[start, end) (a number, boolean or date) must end its value: only blanks,
  // then a comma, a closing bracket, a comment or the line's end may follow (toml++ 3.3 reaches
  // an assumption, i.e. undefined behaviour, scanning on past e.g. a date and a digit; found by
  // fuzzing). A date, a space and a time is one value: the space is written as TOML's 'T'.
  // Returns the end of the value.
  const auto end_of_value = [&](std::size_t start, std::size_t end) {
    const auto d = [&](std::size_t k, std::size_t count) {
      for (std::size_t m = 0; m < count; ++m)
        if (!digit(k + m)) return false;
      return true;
    };
    const bool date = end - start == 10 && d(start, 4) && text[start + 4] == '-' &&
                      d(start + 5, 2) && text[start + 7] == '-' && d(start + 8, 2);
    if (date && end + 3 < n && text[end] == ' ' && d(end + 1, 2) && text[end + 3] == ':') {
      out += 'T';
      std::size_t k = end + 1;
      for (; k < n && bare(text[k]); ++k)
        out += text[k];
      end = k;
    }
    std::size_t k = end;
    while (k < n && (text[k] == ' ' || text[k] == '\t'))
      ++k;
    // (A non-ASCII character there is refused as such by the scan, with its code.)
    if (k < n && !non_ascii(k) &&
        !(text[k] == '\n' || text[k] == '\r' || text[k] == '#' || text[k] == ',' ||
          text[k] == ']' || text[k] == '}'))
      fail(k,
           "more after a value on its line (TOML allows a comma, a closing bracket, a "
           "comment or the line's end)");
    return end;
  };

  std::size_t i = n >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // byte-order mark
  for (; i < n; ++i) {
    const char c = text[i];
    const bool at_line_start = line_start;
    line_start = (c == '\n') || (line_start && (c == ' ' || c == '\t' || c == '\r'));
    if (c == '\n') {
      dots = 0;
      out += c;
    } else if (c == '#') {  // a comment: blanked to its '#', but UTF-8 like the rest of a file
      out += c;
      while (i + 1 < n && text[i + 1] != '\n') {
        std::uint32_t cp = 0;
        const std::size_t len = detail::decode_utf8(text, i + 1, cp);
        if (len == 0) fail(i + 1, "a byte sequence that is not UTF-8 (TOML files are UTF-8)");
        i += len;
      }
    } else if (c == '"') {  // a basic string: non-ASCII escaped
      prev = '"';
      const bool multi = quotes_at(i, '"') >= 3;
      out.append(multi ? 3 : 1, '"');
      for (i += multi ? 3 : 1; i < n; ++i) {
        if (text[i] == '\n' && !multi) {  // unterminated: the parser reports it
          out += '\n';
          break;
        }
        if (text[i] == '\\') {  // an escape, or a line-ending backslash in a multi-line string
          if (non_ascii(i + 1)) fail(i + 1, "a non-ASCII character after a backslash");
          out += '\\';
          if (i + 1 < n) out += text[++i];
          continue;
        }
        if (non_ascii(i)) {
          i += escape_at(i) - 1;
          continue;
        }
        if (text[i] == '"') {
          const std::size_t r = quotes_at(i, '"');
          if (!multi || r >= 3) {  // the closing delimiter, with up to two quotes of content
            const std::size_t take = multi ? (r < 5 ? r : 5) : 1;
            out.append(take, '"');
            i += take - 1;
            break;
          }
        }
        out += text[i];
      }
    } else if (c == '\'') {  // a literal string: kept, or the equal basic string
      prev = '"';
      const bool multi = quotes_at(i, '\'') >= 3;
      const std::size_t from = i + (multi ? 3 : 1);
      std::size_t to = from, close = 0;  // the content is text[from, to), then `close` quotes
      for (; to < n; ++to) {
        if (text[to] == '\n' && !multi) break;  // unterminated
        if (text[to] == '\'') {
          const std::size_t r = quotes_at(to, '\'');
          if (!multi) {
            close = 1;
            break;
          }
          if (r >= 3) {
            to += (r < 5 ? r : 5) - 3;
            close = 3;
            break;
          }
        }
      }
      bool plain = true;
      for (std::size_t k = from; k < to; ++k)
        plain = plain && !non_ascii(k);
      if (plain) {
        out.append(text, i, to + close - i);
      } else {
        const char* quote = multi ? "\"\"\"" : "\"";
        out += quote;
        for (std::size_t k = from; k < to; ++k) {
          if (non_ascii(k)) {
            k += escape_at(k) - 1;
          } else {
            if (text[k] == '\\' || text[k] == '"') out += '\\';
            out += text[k];
          }
        }
        if (close) out += quote;
      }
      i = to + close - 1;
    } else if (c == '[' && at_line_start && depth == 0) {
      // A table header: toml++ 3.3 asserts (undefined behaviour where assertions become
      // assumptions) on a header that does not start with a key, e.g. "[;a]" (found by fuzzing).
      std::size_t j = i + 1;
      if (j < n && text[j] == '[') ++j;
      while (j < n && (text[j] == ' ' || text[j] == '\t'))
        ++j;
      if (j >= n || !key_start(text[j])) fail(i, "a table header must start with a key name");
      open[depth++] = 'h';  // a header, not an array
      out += c;
      prev = c;
    } else if (c == '[' || c == '{') {
      if (depth + 1 > kMaxScenarioNesting)
        fail(i, "nested deeper than " + std::to_string(kMaxScenarioNesting) + " brackets");
      open[depth++] = c;
      out += c;
      prev = c;
    } else if (c == ']' || c == '}') {
      if (c == '}' && depth > 0 && open[depth - 1] == '[') fail(i, "a '}' inside an array");
      if (depth > 0) --depth;
      out += c;
      prev = c;
    } else if (bare(c)) {
      // A bare token (key parts, a number, a date): its dots separate key parts, unless it is
      // a number or date with one decimal point.
      int in_token = 0;
      const std::size_t start = i;
      for (; i < n && bare(text[i]); ++i)
        in_token += text[i] == '.';
      const bool number =
          digit(start) || ((text[start] == '+' || text[start] == '-') && digit(start + 1));
      out.append(text, start, i - start);
      const bool value =
          prev == '=' || (depth > 0 && open[depth - 1] == '[' && (prev == '[' || prev == ','));
      prev = 'a';
      if (value) i = end_of_value(start, i);
      --i;
      dots += (number && in_token <= 1) ? 0 : in_token;
      if (dots >= kMaxKeyParts) fail(start, too_many_parts);
    } else if (c == '.') {
      if (++dots >= kMaxKeyParts) fail(i, too_many_parts);
      out += c;
      prev = c;
    } else if (non_ascii(i)) {
      std::uint32_t cp = 0;
      if (detail::decode_utf8(text, i, cp) == 0)
        fail(i, "a byte sequence that is not UTF-8 (TOML files are UTF-8)");
      fail(i, "a non-ASCII character " + code(cp) +
                  " outside a string or comment (TOML bare keys and values are ASCII; quote "
                  "the key)");
    } else {
      if (c != ' ' && c != '\t' && c != '\r') prev = c;
      out += c;
    }
  }
  return out;
}

/// Reads a scenario file (a regular file of at most kMaxScenarioBytes) and returns the text for
/// the TOML parser (scenario_parser_text).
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
  return scenario_parser_text(file, text);
}

}  // namespace aug::apps
