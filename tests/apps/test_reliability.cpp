// SPDX-License-Identifier: MIT
// The classes of failure a hostile user can provoke, each tested as a class on the scenario
// reader (the command line's share is in CMakeLists.txt and Reliability.cmake).
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>

#include "../../apps/csv_writer.hpp"
#include "../../apps/scenario_file.hpp"
#include "../support/scratch.hpp"
#include "run_scenario.hpp"

namespace {

namespace fs = std::filesystem;
using aug::apps::read_scenario_file;
using aug::apps::ScenarioError;

const fs::path kFixtures = fs::path(AUG_SOURCE_DIR) / "tests" / "apps" / "scenario_fixtures";

std::string minimal_text() {
  std::ifstream in(kFixtures / "minimal.toml");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The scratch folder of this process, removed at exit.
fs::path scratch_dir() {
  return aug::test::scratch_path("reliability");
}

/// `text` written to a scratch file of this process.
fs::path scratch_file(const std::string& text, const std::string& name = "scenario") {
  const fs::path& dir = scratch_dir();
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".toml");
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// minimal.toml with the line starting `key =` in table `[table]` replaced by `key = value`
/// (added when absent). `table` empty: the top level.
std::string with_key(const std::string& table, const std::string& key, const std::string& value) {
  std::string text = minimal_text();
  std::size_t from = 0;
  if (!table.empty()) {
    const std::string header = "[" + table + "]\n";
    from = text.find(header);
    if (from == std::string::npos) {
      text += "\n" + header;
      from = text.size() - header.size();
    }
    from += header.size();
  }
  const std::size_t next = text.find("\n[", from);
  const std::size_t end = next == std::string::npos ? text.size() : next + 1;
  const std::size_t at = text.find(key + " =", from);
  const std::string line = key + " = " + value + "\n";
  if (at != std::string::npos && at < end && (at == 0 || text[at - 1] == '\n')) {
    text.replace(at, text.find('\n', at) + 1 - at, line);
  } else {
    text.insert(table.empty() ? 0 : from, line);
  }
  return text;
}

std::string error_reading(const fs::path& p) {
  try {
    read_scenario_file(p);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("reliability: a glide speed outside the model's range is refused naming the key",
          "[apps][reliability][trim]") {
  for (const char* table : {"initial", "reference"}) {
    for (const char* v : {"5.001", "6.0", "1e10", "1e200", "1e308", "1.7976931348623157e308"}) {
      INFO(table << ".speed = " << v);
      const std::string err = error_reading(scratch_file(with_key(table, "speed", v)));
      CHECK_THAT(err, Catch::Contains(std::string("key '") + table + ".speed'") &&
                          Catch::Contains("valid range 0 < V <= 5 m/s"));
    }
    INFO(table << ".speed = 5");
    CHECK(error_reading(scratch_file(with_key(table, "speed", "0.5"))).empty());
  }
}

TEST_CASE("reliability: whole-number keys are refused beyond their range naming the value",
          "[apps][reliability][limits]") {
  const struct {
    const char *table, *key, *value, *expect;
  } bad[] = {
      {"", "rk4_substeps", "1001",
       "key 'rk4_substeps' (line 1): must be a whole number 1..1000, got 1001"},
      {"", "rk4_substeps", "1e6", "must be a whole number 1..1000, got 1e+06"},
      {"", "rk4_substeps", "0", "must be a whole number 1..1000, got 0"},
      {"", "rk4_substeps", "2.5", "must be a whole number 1..1000, got 2.5"},
      {"", "rk4_substeps", "1e308", "must be a whole number 1..1000, got 1e+308"},
      {"cvode", "max_steps", "1e19",
       "key 'cvode.max_steps' (line 21): must be a whole number "
       "1..9223372036854775807, got 1e+19"},
      {"cvode", "max_steps", "9223372036854775808.0", "got 9223372036854775808"},
      {"cvode", "max_steps", "1e300", "got 1e+300"},
      {"cvode", "max_steps", "0.5", "got 0.5"},
      {"cvode", "max_steps", "-1", "got -1"},
      {"", "sample_time", "-1e-9", "key 'sample_time' (line 1): must be > 0, got -1e-09"},
  };
  for (const auto& b : bad) {
    INFO(b.table << "." << b.key << " = " << b.value);
    const std::string err = error_reading(scratch_file(with_key(b.table, b.key, b.value)));
    CHECK_THAT(err, Catch::Contains(b.expect));
  }
  CHECK(error_reading(scratch_file(with_key("", "rk4_substeps", "1000"))).empty());
  CHECK(error_reading(scratch_file(with_key("cvode", "max_steps", "9e18"))).empty());
  const auto sc = read_scenario_file(scratch_file(with_key("cvode", "max_steps", "123456789012")));
  CHECK(sc.cvode.max_steps == 123456789012L);
}

TEST_CASE("reliability: what is not a scenario file is refused before parsing",
          "[apps][reliability][input]") {
  const fs::path dir = scratch_file("").parent_path() / "a_folder.toml";
  fs::create_directories(dir);
  CHECK_THAT(error_reading(dir), Catch::Contains("a_folder.toml: is a directory"));
  CHECK_THAT(error_reading("/dev/null"), Catch::Contains("/dev/null: not a regular file"));
  CHECK_THAT(error_reading(dir / "no_such.toml"),
             Catch::Contains("cannot read: No such file or directory"));
  // Over 1 MB (a comment: otherwise valid).
  const std::string big = minimal_text() + "#" + std::string(std::size_t(1) << 20, 'x') + "\n";
  CHECK_THAT(error_reading(scratch_file(big)), Catch::Contains("beyond the limit of 1 MB"));
}

TEST_CASE("reliability: nesting that would exhaust the parser's stack is refused",
          "[apps][reliability][input]") {
  const auto parts = [](int n, const std::string& part) {
    std::string s = part;
    for (int i = 1; i < n; ++i)
      s += "." + part;
    return s;
  };
  const int n = 50000;
  const std::string deep[] = {
      parts(n, "a") + " = 1\n",                                   // dotted key
      "[" + parts(n, "a") + "]\n",                                // table header
      "[[" + parts(n, "a") + "]]\n",                              // array-of-tables header
      "[" + parts(n, "\"q\"") + "]\n",                            // quoted parts
      "[" + parts(n, " a ") + "]\n",                              // spaced parts
      parts(n, "1") + " = 1\n",                                   // digit parts: not decimal points
      "x = " + std::string(n, '[') + std::string(n, ']') + "\n",  // arrays
      "x = " +
          [&] {
            std::string s;
            for (int i = 0; i < n; ++i)
              s += "{a=";
            return s + "1" + std::string(n, '}');
          }() +
          "\n",  // inline tables
  };
  for (const auto& text : deep) {
    INFO(text.substr(0, 40));
    CHECK_THAT(error_reading(scratch_file(minimal_text() + text)),
               Catch::Contains("refused before parsing"));
  }
  // Within the limits: parsed (and refused for the unknown key, by the reader, not the scanner).
  const std::string fine[] = {"[" + parts(60, "a") + "]\n",
                              "x = " + std::string(60, '[') + std::string(60, ']') + "\n",
                              "description2 = \"" + parts(1000, "a") + "\"\n",
                              "# " + parts(1000, "a") + "\n" + "t = 1.5\n"};
  for (const auto& text : fine) {
    INFO(text.substr(0, 40));
    const std::string err = error_reading(scratch_file(minimal_text() + text));
    CHECK_THAT(err, !Catch::Contains("refused before parsing"));
  }
}

TEST_CASE("reliability: refused before parsing, with the line and column",
          "[apps][reliability][input]") {
  const std::string refused[][2] = {
      // Control characters: TOML forbids them anywhere, but toml++ 3.3 reads on.
      {std::string("# a NUL \x00 in a comment\n", 23), "control character U+0000"},
      {"# a form feed \x0c\n", "control character U+000C"},
      {"x = \"a \x7f b\"\n", "control character U+007F"},
      // Where toml++ 3.3 asserts: a '}' where an array expects a value, a header without a key.
      {"d = [}\n", "a '}' inside an array"},
      {"d = [1, # c\n}\n", "a '}' inside an array"},
      {"d = {a = [1,}}\n", "a '}' inside an array"},
      {"[;a]\n", "a table header must start with a key name"},
      // Non-ASCII outside strings and comments (invalid TOML), with the character's code.
      {"\xce\xb8_d = 1\n", "column 1: a non-ASCII character U+03B8 outside a string or comment"},
      {"d = 25\xc2\xb0\n", "column 7: a non-ASCII character U+00B0 outside"},
      // Not UTF-8: a stray continuation byte, an overlong '/', a surrogate, past U+10FFFF.
      {"d = \"\x80\"\n", "column 6: a byte sequence that is not UTF-8"},
      {"d = '\xc0\xaf'\n", "not UTF-8"},
      {"d = \"\xed\xa0\x80\"\n", "not UTF-8"},
      {"d = \"\xf4\x90\x80\x80\"\n", "not UTF-8"},
      {"# \xff\n", "not UTF-8"},  // comments are UTF-8 too
      // A value run on into more on its line: toml++ 3.3 scans on and reaches an assumption.
      {"d = 1979-05-27 5\n", "column 16: more after a value on its line"},
      {"d = 0000-u0-1= 5\n", "more after a value"},
      {"d = 1 2\n", "more after a value"},
      {"d = 1.5\"x\"\n", "more after a value"},
      {"d = [1 2]\n", "more after a value"},
      {"d = {a = true b = 2}\n", "more after a value"},
      {"d = 0070\"\"(\"7p\xc9\x8f\n", "more after a value"},
      // A backslash before a non-ASCII character is no TOML escape.
      {"d = \"\\\xc2\xb0\"\n", "a non-ASCII character after a backslash"},
      {"d = \"\"\"\\\xc2\xb0\"\"\"\n", "a non-ASCII character after a backslash"},
  };
  const std::string minimal = minimal_text();
  const int last = 1 + int(std::count(minimal.begin(), minimal.end(), '\n'));
  for (const auto& r : refused) {
    INFO(r[0]);
    const fs::path file = scratch_file(minimal + r[0]);
    const std::string input = r[0];
    const int line = last + int(std::count(input.begin(), input.end(), '\n')) - 1;
    const std::string err = error_reading(file);
    CHECK_THAT(
        err, Catch::Contains(r[1]) && Catch::Contains("refused before parsing") &&
                 Catch::StartsWith(file.string() + ": line " + std::to_string(line) + ", column "));
  }
}

TEST_CASE("reliability: the parser is given ASCII only, and Unicode reads as written",
          "[apps][reliability][input]") {
  using aug::apps::scenario_parser_text;
  const auto ascii = [](const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return (unsigned char)c < 0x80; });
  };
  // (TOML, the value of d as UTF-8): strings of every kind, comments in any language.
  const std::string cases[][2] = {
      {"d = \"25\xc2\xb0 \xce\xb8_d\"", "25\xc2\xb0 \xce\xb8_d"},
      {"d = \"\xf0\x9f\x98\x80 and \\\" \xe2\x82\xac\"", "\xf0\x9f\x98\x80 and \" \xe2\x82\xac"},
      {"d = 'C:\\temp \"25\xc2\xb0\"'", "C:\\temp \"25\xc2\xb0\""},
      {"d = '''\nline \"one\" \xc2\xb1 1\n\xce\xb8'''", "line \"one\" \xc2\xb1 1\n\xce\xb8"},
      {"d = '''a\xc2\xb0'''''", "a\xc2\xb0''"},
      {"d = \"\"\"\\\n   \xc2\xa7\"\"\"", "\xc2\xa7"},
      {"d = \"\"\"a\\  \n  \n \xc2\xb0\"\"\"", "a\xc2\xb0"},
      {"d = \"\"\"\"\xc2\xb0\"\"\"\"\"", "\"\xc2\xb0\"\""},
      {"# \xe8\xa7\x92\xe5\xba\xa6 (pitch), 25\xc2\xb0 down\nd = 'x' # \xce\xb8\n", "x"},
      {"\xef\xbb\xbf"
       "d = \"bom\"",
       "bom"},  // a byte-order mark at the start
      {"\"\xd0\xba\xd0\xbb\xd1\x8e\xd1\x87\" = 1\nd = \"\xd0\xb7\"", "\xd0\xb7"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    const std::string text = scenario_parser_text("t.toml", c[0]);
    CHECK(ascii(text));
    const toml::table t = toml::parse(text, std::string("t.toml"));
    CHECK(t["d"].value_or(std::string("?")) == c[1]);
  }
  // Values end where TOML says, and a date, a space and a time is one value (written with 'T').
  const toml::table values =
      toml::parse(scenario_parser_text("t.toml",
                                       "a = 1979-05-27 07:32:00Z # c\nb = [1, 2, # c\n 3]\n"
                                       "c = {x = 1, y = 2.5}\nd = 1979-05-27\ne = -inf\n"),
                  std::string("t.toml"));
  CHECK(values["a"].is_date_time());
  CHECK(values["b"].as_array()->size() == 3);
  CHECK(values["c"]["y"].value_or(0.0) == 2.5);
  CHECK(values["d"].is_date());
  CHECK(std::isinf(values["e"].value_or(0.0)));
  // A quoted key keeps its name.
  const toml::table keys = toml::parse(
      scenario_parser_text("t.toml", "[\"\xce\xb8\"]\n'\xc2\xb0' = 2\n"), std::string("t.toml"));
  CHECK(keys["\xce\xb8"]["\xc2\xb0"].value_or(0) == 2);
  // Lines stay where they were: the parser's line numbers are the file's.
  try {
    (void)toml::parse(scenario_parser_text("t.toml", "# \xce\xb8\nd = '\xce\xb8'\ne = [\n"),
                      std::string("t.toml"));
    FAIL("parsed");
  } catch (const toml::parse_error& e) {
    CHECK(e.source().begin.line == 3);
  }
  // Through the reader: a description in any language is the scenario's, byte for byte.
  const std::string description = "\xce\xa9mega, 25\xc2\xb0 \xe8\xa7\x92\xe5\xba\xa6";
  const aug::sim::Scenario sc = read_scenario_file(
      scratch_file(with_key("", "description", "'" + description + "'") + "# \xce\xb8\n"));
  CHECK(sc.description == description);
  // Any bytes at all: refused with a message, or given to the parser as ASCII.
  std::mt19937 rng(20261221);
  const std::string alphabet = "ab=.[]{}'\"\\# \n\t1\xc2\xb0\xce\xe8\xff\x80\xf0\x9f";
  int read = 0;
  for (int k = 0; k < 20000; ++k) {
    std::string s(std::size_t(rng() % 24), ' ');
    for (char& ch : s)
      ch = alphabet[rng() % alphabet.size()];
    std::string text, error;
    try {
      text = scenario_parser_text("t.toml", s);
      ++read;
    } catch (const aug::apps::ScenarioInputError& e) {
      error = e.what();
    }
    CHECK(ascii(text));
    if (!error.empty()) CHECK_THAT(error, Catch::StartsWith("t.toml: line "));
  }
  CHECK(read > 1000);
}

TEST_CASE("reliability: a failed write names the system's reason", "[apps][reliability][files]") {
  // /dev/full: every write fails with ENOSPC, as on a full disk.
  const int fd = ::open("/dev/full", O_WRONLY);
  if (fd < 0) return;  // no /dev/full here
  aug::apps::FdOutBuf buf(fd, "X.csv");
  std::ostream out(&buf);
  out.exceptions(std::ios::badbit);
  std::string message;
  try {
    for (int i = 0; i < 100000; ++i)
      out << "0.123456789,";
    out.flush();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::close(fd);
  CHECK(message == "failed writing X.csv: No space left on device");
}

TEST_CASE("reliability: an atomic file is the old one or a complete new one",
          "[apps][reliability][files]") {
  const fs::path dir = scratch_file("").parent_path() / "atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "t.csv";
  aug::apps::write_text_atomically(target, "old\n");
  {
    aug::apps::AtomicFile a(target), b(target);  // two writers: two temporaries
    CHECK(a.temporary() != b.temporary());
    CHECK(fs::exists(a.temporary()));
    a.stream() << "from a\n";
    b.stream() << "from b\n";
    a.commit();
    std::ifstream in(target);
    std::string line;
    std::getline(in, line);
    CHECK(line == "from a");
    // b is destroyed without commit: its temporary goes, the file stays a's.
  }
  std::ifstream in(target);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(all == "from a\n");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  CHECK(files == 1);
  // The file has the mode of a plain creation, not mkstemp's 0600.
  const auto perms = fs::status(target).permissions();
  CHECK((perms & fs::perms::owner_read) != fs::perms::none);
  const ::mode_t mask = ::umask(0);
  ::umask(mask);
  CHECK(((perms & fs::perms::others_read) != fs::perms::none) == ((mask & S_IROTH) == 0));
}

TEST_CASE("reliability: aug's temporary names are recognised exactly",
          "[apps][reliability][files]") {
  using aug::apps::parse_temporary_name;
  aug::apps::TemporaryOwner o;
  REQUIRE(parse_temporary_name("nominal_stw.csv.1234@vm.aB3xY9.partial", o));
  CHECK(o.pid == 1234);
  CHECK(o.host == "vm");
  REQUIRE(parse_temporary_name("a.b@c.csv.77@node-1.cluster.example.ZZZZZZ.partial", o));
  CHECK(o.pid == 77);
  CHECK(o.host == "node-1.cluster.example");
  REQUIRE(parse_temporary_name(".aug_write_test.99@vm", o));
  CHECK(o.pid == 99);
  for (const char* other :
       {"nominal_stw.csv.aB3xY9.partial",           // before pids were in the name: kept
        "nominal_stw.csv.1234@vm.aB3xY.partial",    // five random characters
        "nominal_stw.csv.1234@vm.aB3x_9.partial",   // not mkstemp's alphabet
        "nominal_stw.csv.1234@vm.aB3xY9.partial~",  // anything after
        "nominal_stw.csv.1234@.aB3xY9.partial",     // no host
        "nominal_stw.csv.@vm.aB3xY9.partial",       // no pid
        "nominal_stw.csv.0123@vm.aB3xY9.partial",   // leading zero
        "nominal_stw.csv.12a4@vm.aB3xY9.partial",   // not a number
        "nominal_stw.csv.99999999999@vm.aB3xY9.partial", ".1234@vm.aB3xY9.partial",
        "nominal_stw.csv.1234@v_m.aB3xY9.partial", ".aug_write_test.12@", ".aug_write_test.x@vm",
        "nominal_stw.csv", "metrics.csv.partial"}) {
    INFO(other);
    CHECK_FALSE(parse_temporary_name(other, o));
  }
  // AtomicFile's own temporary carries this process and host.
  const fs::path dir = scratch_file("").parent_path() / "names";
  fs::create_directories(dir);
  aug::apps::AtomicFile f(dir / "t.csv");
  REQUIRE(parse_temporary_name(fs::path(f.temporary()).filename().string(), o));
  CHECK(o.pid == long(::getpid()));
  CHECK(o.host == aug::apps::temporary_host());
}

TEST_CASE("reliability: only the temporaries of dead runs on this host are removed",
          "[apps][reliability][files]") {
  const fs::path dir = scratch_file("").parent_path() / "stale";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A pid that has ended: a child that exits at once, reaped.
  const ::pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  REQUIRE(child > 0);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::string host = aug::apps::temporary_host();
  const std::string dead = std::to_string(child) + "@" + host;
  const std::string live = std::to_string(::getppid()) + "@" + host;
  const auto touch = [&](const std::string& name) {
    std::ofstream(dir / name) << "x\n";
    return dir / name;
  };
  const fs::path stale = touch("n_stw.csv." + dead + ".abc123.partial");
  const fs::path probe = touch(".aug_write_test." + dead);
  const fs::path alive = touch("n_stw.csv." + live + ".abc123.partial");
  const fs::path other_host =
      touch("n_stw.csv." + std::to_string(child) + "@elsewhere.abc123.partial");
  const fs::path old_style = touch("n_stw.csv.abc123.partial");
  const fs::path finished = touch("n_stw.csv");
  const fs::path locked = touch("n_vgstw.csv." + dead + ".xyz789.partial");
  fs::create_directories(dir / ("d.csv." + dead + ".qqqqqq.partial"));        // a folder: kept
  fs::create_symlink(finished, dir / ("l.csv." + dead + ".llllll.partial"));  // a link: kept
  // A live writer in another pid namespace holds its lock: kept although its pid looks dead.
  const int fd = ::open(locked.c_str(), O_RDONLY);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  // (flock locks belong to the open file: the cleaner's own open conflicts like another
  // process's would.)
  const auto removed = aug::apps::remove_stale_temporaries(dir);
  ::close(fd);
  CHECK(removed.size() == 2);
  CHECK_FALSE(fs::exists(stale));
  CHECK_FALSE(fs::exists(probe));
  for (const fs::path& kept : {alive, other_host, old_style, finished, locked})
    CHECK(fs::exists(kept));
  CHECK(fs::is_directory(dir / ("d.csv." + dead + ".qqqqqq.partial")));
  CHECK(fs::is_symlink(dir / ("l.csv." + dead + ".llllll.partial")));
  // check_output_dir does it, and names each removal.
  touch("n_stw.csv." + dead + ".abc124.partial");
  std::ostringstream log;
  aug::apps::check_output_dir(dir, &log);
  CHECK_THAT(log.str(), Catch::Contains("n_stw.csv." + dead + ".abc124.partial"));
  CHECK_FALSE(fs::exists(dir / ("n_stw.csv." + dead + ".abc124.partial")));
  CHECK_FALSE(fs::exists(locked));  // its lock went with its writer: stale now
}

TEST_CASE("reliability: each input the fuzzer found is refused with a message",
          "[apps][reliability][fuzz]") {
  int found = 0;
  for (const auto& e : fs::directory_iterator(kFixtures)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("fuzz_", 0) != 0) continue;
    ++found;
    INFO(name);
    CHECK_THAT(error_reading(e.path()), Catch::Contains(name));
  }
  CHECK(found >= 1);
}

TEST_CASE("reliability: extreme values of every numeric key: refused naming a key or a finite run",
          "[apps][reliability][property]") {
  const struct {
    const char *table, *key;
  } keys[] = {{"", "duration"},
              {"", "sample_time"},
              {"", "rk4_substeps"},
              {"", "outer_sample_time"},
              {"", "thin"},
              {"initial", "glide_angle"},
              {"initial", "depth"},
              {"initial", "speed"},
              {"reference", "glide_angle"},
              {"reference", "speed"},
              {"controllers.stw", "c1"},
              {"controllers.stw.pitch", "k1"},
              {"controllers.stw.pitch", "k2"},
              {"controllers.stw.buoyancy", "k1"},
              {"disturbance", "a1"},
              {"disturbance", "omega"},
              {"envelope", "v1_min"},
              {"envelope", "alpha_max_deg"},
              {"envelope", "sea_floor"},
              {"ocean", "rho"},
              {"ocean", "compressibility"},
              {"actuators", "saturation_time"},
              {"energy", "pump_efficiency"},
              {"ocean.vertical_velocity", "wavelength"},
              {"ocean.vertical_velocity", "period"},
              {"energy", "drive_efficiency"},
              {"energy", "hotel_power"},
              {"actuators", "r_p1_max"},
              {"actuators", "m_b_max"},
              {"cvode", "rtol"},
              {"cvode", "max_steps"},
              {"cvode", "max_step"},
              {"plant", "m_h"},
              {"plant", "K_D"},
              {"model", "m_p"}};
  const char* values[] = {"0",   "-0.0",  "-1",    "5e-324", "1e-308", "1e-9",
                          "0.5", "1e6",   "1e19",  "1e308",  "-1e308", "1.7976931348623157e308",
                          "3.0", "-25.0", "89.99", "inf",    "nan",    "\"x\""};
  for (const auto& k : keys) {
    for (const char* v : values) {
      const std::string where = k.table[0] ? std::string(k.table) + "." + k.key : k.key;
      INFO(where << " = " << v);
      const fs::path file = scratch_file(with_key(k.table, k.key, v));
      aug::sim::Scenario sc;
      try {
        sc = read_scenario_file(file);
      } catch (const ScenarioError& e) {
        const std::string err = e.what();
        CHECK_THAT(err, Catch::StartsWith(file.string() + ": key '"));
        continue;
      }
      // Read: run it when it is short (a huge duration is the size check's, in aug_sim).
      if (sc.loop.duration / sc.loop.sample_time > 20000 || sc.loop.rk4_substeps > 10) continue;
      for (const auto& name : sc.controller_names()) {
        bool finite = true;
        const auto out = aug::apps::run_scenario(sc, name, [&](const aug::sim::TraceRow& r) {
          for (const auto& c : aug::sim::Columns<aug::sim::TraceRow>::list)
            finite = finite && std::isfinite(c.get(r));
        });
        if (out.result.status == aug::sim::RunStatus::ok) CHECK(finite);
      }
    }
  }
}
