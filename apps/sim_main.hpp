// SPDX-License-Identifier: MIT
#pragma once
// aug_sim's main() over a list of plants: the command line, the scenario search, the checks
// before the first run, the thread pool, the atomic outputs and the exit codes are the same for
// every plant; a plant's scenario files, runs, metrics and printed summary are its app type's
// (apps/glider_app.hpp; docs/development.md "Adding a plant"). A scenario file names its plant
// with the top-level key `plant_type`; absent, it is the first plant of the list.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "aug_sim_cli.hpp"
#include "cli_parse.hpp"
#include "csv_writer.hpp"
#include "parallel_for.hpp"
#include "run_checks.hpp"
#include "signal_cleanup.hpp"
#include "toml_section.hpp"

namespace aug::apps {

namespace sim_main_detail {

namespace fs = std::filesystem;

constexpr int kExitRunFailed = 1;

/// Folders searched for a scenario NAME, in order.
inline std::vector<fs::path> scenario_dirs(const char* argv0) {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("AUG_SCENARIO_PATH")) dirs.emplace_back(env);
  dirs.emplace_back(AUG_SOURCE_SCENARIO_DIR);
  std::error_code ec;
  const fs::path exe = fs::canonical(fs::path(argv0), ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "aug" / "scenarios");
  dirs.emplace_back(AUG_INSTALL_SCENARIO_DIR);
  return dirs;
}

inline std::optional<fs::path> find_scenario(const std::string& arg,
                                             const std::vector<fs::path>& dirs) {
  const bool is_path = arg.find('/') != std::string::npos ||
                       (arg.size() > 5 && arg.compare(arg.size() - 5, 5, ".toml") == 0);
  // exists() with an error code: a name too long for a path is refused by the caller, not thrown
  // as a filesystem_error quoting the whole path.
  const auto exists = [&](const fs::path& p) {
    std::error_code ec;
    const bool e = fs::exists(p, ec);
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      throw std::invalid_argument("--scenario " + shown(arg) + ": " + ec.message());
    return e;
  };
  if (is_path) return exists(arg) ? std::optional<fs::path>(arg) : std::nullopt;
  for (const auto& d : dirs) {
    const fs::path p = d / (arg + ".toml");
    if (exists(p)) return p;
  }
  return std::nullopt;
}

inline std::map<std::string, fs::path> list_scenarios(const std::vector<fs::path>& dirs) {
  std::map<std::string, fs::path> found;
  for (const auto& d : dirs) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.path().extension() == ".toml") found.emplace(e.path().stem().string(), e.path());
    }
  }
  return found;
}

template <class P>
struct Tag {
  using type = P;
};

/// Calls f(Tag<P>{}) for the i-th plant P of Ps.
template <class... Ps, class F>
void visit_plant(std::size_t i, F&& f) {
  std::size_t k = 0;
  (void)((k++ == i ? (f(Tag<Ps>{}), true) : false) || ...);
}

/// Calls f(Tag<P>{}, i) for each plant P of Ps, in order (i: its index).
template <class... Ps, class F>
void for_each_plant(F&& f) {
  std::size_t i = 0;
  (f(Tag<Ps>{}, i++), ...);
}

/// The index in Ps of the plant that `file` names (key `plant_type`; absent: the first). Throws
/// ScenarioError for a file that does not parse and for a name no plant has.
template <class... Ps>
std::size_t plant_of(const fs::path& file) {
  const std::string f = file.string();
  const toml::table root = parse_scenario_toml(f);
  Section top(root, "", f);
  const char* names[] = {Ps::name...};
  const std::string name = top.text("plant_type", names[0]);
  for (std::size_t i = 0; i < sizeof...(Ps); ++i)
    if (name == names[i]) return i;
  std::string known;
  for (const char* n : names)
    known += std::string(known.empty() ? "" : ", ") + n;
  top.fail("plant_type", "unknown plant " + shown(name) + " (known: " + known + ")");
}

/// The scenarios of one plant and the records of their runs.
template <class P>
struct Runs {
  struct Loaded {
    typename P::Scenario sc;
    fs::path file;
  };
  std::vector<Loaded> loaded;
  std::vector<typename P::Record> records;
};

}  // namespace sim_main_detail

/// aug_sim's main() flying the plants Ps (each an app type as apps/glider_app.hpp's GliderApp).
/// The first plant writes metrics.csv and is the one --list-columns prints; another plant writes
/// metrics_<name>.csv, so one command line may mix plants.
template <class... Plants>
int sim_main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace sim_main_detail;
  using First = std::tuple_element_t<0, std::tuple<Plants...>>;
  SimOptions opt;
  const auto app_ptr = make_sim_cli(opt);
  CLI::App& app = *app_ptr;
  if (const auto rc = parse_command_line(app, argc, argv)) return *rc;
  try {
    check_sim_options(app, opt);
  } catch (const std::exception& e) {
    std::cerr << "aug_sim: " << e.what() << "\n";
    return kExitUsage;
  }
  remove_temporaries_on_signal();  // SIGINT/SIGTERM: no *.partial left, exit 130/143

  if (opt.list_columns) {
    First::print_columns();
    return 0;
  }
  const auto dirs = scenario_dirs(argv[0]);
  if (opt.list) {
    for (const auto& [name, path] : list_scenarios(dirs)) {
      std::string desc;
      try {
        visit_plant<Plants...>(plant_of<Plants...>(path), [&, &path = path](auto tag) {
          using P = typename decltype(tag)::type;
          desc = P::description(P::read(path));
        });
      } catch (const std::exception& e) {
        desc = std::string("(invalid: ") + e.what() + ")";
      }
      std::printf("%-22s %s\n    %s\n", name.c_str(), path.c_str(), desc.c_str());
    }
    return 0;
  }
  if (opt.scenarios.empty()) {
    std::cerr << "aug_sim: --scenario is required (try --list)\n" << app.help();
    return kExitUsage;
  }
  if (std::find(opt.scenarios.begin(), opt.scenarios.end(), "all") != opt.scenarios.end()) {
    opt.scenarios.clear();
    for (const auto& entry : list_scenarios({dirs.begin(), dirs.end()}))
      opt.scenarios.push_back(entry.first);
  }

  // Everything that can be refused is checked before the first simulation runs.
  std::tuple<Runs<Plants>...> all;
  std::vector<std::pair<std::size_t, std::size_t>> order;  // (plant, scenario) as given
  std::vector<fs::path> files;
  std::vector<std::vector<std::string>> traces;  // each file's trace names
  try {
    for (const auto& name : opt.scenarios) {
      const auto path = find_scenario(name, dirs);
      if (!path) {
        std::string known;
        for (const auto& entry : list_scenarios(dirs))
          known += " " + entry.first;
        std::cerr << "aug_sim: unknown scenario " << shown(name) << " (known:" << known
                  << "; or give a path to a .toml file)\n";
        return kExitUsage;
      }
      const std::size_t plant = plant_of<Plants...>(*path);
      visit_plant<Plants...>(plant, [&](auto tag) {
        using P = typename decltype(tag)::type;
        auto& runs = std::get<Runs<P>>(all);
        typename P::Scenario sc = P::read(*path);
        P::prepare(sc, *path, opt, std::cerr);
        std::vector<std::string> names;
        for (const std::string& ctrl : P::controllers(sc))
          names.push_back(path->stem().string() + "_" + ctrl + ".csv");
        traces.push_back(std::move(names));
        order.emplace_back(plant, runs.loaded.size());
        runs.loaded.push_back({std::move(sc), *path});
      });
      files.push_back(*path);
    }
    check_distinct_outputs(files, traces);
    check_output_dir(opt.out_dir);
  } catch (const std::exception& e) {
    std::cerr << "aug_sim: " << e.what() << "\n";
    return kExitUsage;
  }

  // One job per (scenario, controller) in the order given: the records keep it, so the output
  // does not depend on the number of threads; after a failure no new run starts and the first
  // failure (in that order) is rethrown.
  std::vector<std::function<void()>> jobs;
  for (const auto& [plant, k] : order)
    visit_plant<Plants...>(plant, [&, k = k](auto tag) {
      using P = typename decltype(tag)::type;
      auto& runs = std::get<Runs<P>>(all);
      for (const std::string& ctrl : P::controllers(runs.loaded[k].sc)) {
        const std::size_t r = runs.records.size();
        runs.records.emplace_back();
        jobs.push_back([&runs, &opt, k, r, ctrl] {
          const auto& l = runs.loaded[k];
          AtomicFile file(fs::path(opt.out_dir) / (l.file.stem().string() + "_" + ctrl + ".csv"));
          runs.records[r] = P::run_one(l.sc, ctrl, file.stream(), P::thin(l.sc, opt.thin));
          file.commit();
        });
      }
    });
  std::string written;  // the metrics files, for the last line
  try {
    parallel_for(0, jobs.size(), unsigned(opt.jobs), [&](std::size_t i) { jobs[i](); });
    for_each_plant<Plants...>([&](auto tag, std::size_t i) {
      using P = typename decltype(tag)::type;
      const auto& records = std::get<Runs<P>>(all).records;
      if (records.empty()) return;
      const std::string file = i == 0 ? "metrics.csv" : "metrics_" + std::string(P::name) + ".csv";
      write_text_atomically(fs::path(opt.out_dir) / file, P::metrics_csv(records));
      P::write_outputs(records, opt.out_dir);
      written += (written.empty() ? "" : ", ") + file;
    });
  } catch (const std::exception& e) {
    std::cerr << "aug_sim: " << e.what() << "\n";
    return kExitRunFailed;
  }
  bool failed = false;
  for_each_plant<Plants...>([&](auto tag, std::size_t) {
    using P = typename decltype(tag)::type;
    const auto& records = std::get<Runs<P>>(all).records;
    if (records.empty()) return;
    P::print(records);
    for (const auto& r : records)
      failed = failed || P::failed(r);
  });
  std::printf("traces and %s written to %s\n", written.c_str(), opt.out_dir.c_str());
  return failed ? kExitRunFailed : 0;
}

}  // namespace aug::apps
