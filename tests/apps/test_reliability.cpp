// Issue 16: the classes of failure a hostile user found, each tested as a class on the scenario
// reader (the command line's share is in CMakeLists.txt and Reliability.cmake).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../../apps/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;
using aug::apps::read_scenario_file;
using aug::apps::ScenarioError;

const fs::path kFixtures = fs::path(AUG_SOURCE_DIR) / "tests" / "apps" / "scenario_fixtures";

std::string minimal_text() {
  std::ifstream in(kFixtures / "minimal.toml");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// `text` written to a scratch file of this process.
fs::path scratch_file(const std::string& text, const std::string& name = "scenario") {
  const fs::path dir =
      fs::temp_directory_path() / ("aug_reliability." + std::to_string(::getpid()));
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
