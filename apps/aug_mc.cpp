// SPDX-License-Identifier: MIT
// aug_mc: Monte Carlo over a scenario file's [uncertainty] (docs/monte_carlo.md). Draw k's values
// depend only on --seed and k, so any --jobs and any --shard split give the same rows;
// `aug_mc merge` joins shards into the files one run writes.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "aug/version.hpp"
#include "cli_parse.hpp"
#include "csv_writer.hpp"
#include "mc_runner.hpp"
#include "parallel_for.hpp"
#include "scenario_file.hpp"
#include "signal_cleanup.hpp"

namespace fs = std::filesystem;
using namespace aug;

namespace {

constexpr int kExitCouldNotRun = 1;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

fs::path find_scenario(const std::string& arg) {
  const bool is_path = arg.find('/') != std::string::npos ||
                       (arg.size() > 5 && arg.compare(arg.size() - 5, 5, ".toml") == 0);
  if (is_path) {
    if (!fs::exists(arg)) throw UsageError("--scenario: no file '" + arg + "'");
    return arg;
  }
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("AUG_SCENARIO_PATH")) dirs.emplace_back(env);
  dirs.emplace_back(AUG_SOURCE_SCENARIO_DIR);
  dirs.emplace_back(AUG_INSTALL_SCENARIO_DIR);
  for (const auto& d : dirs)
    if (fs::exists(d / (arg + ".toml"))) return d / (arg + ".toml");
  throw UsageError("--scenario: unknown scenario '" + arg + "' (give a path to a .toml file)");
}

/// FNV-1a of the scenario file's text: shards of different files are not merged.
std::string text_hash(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::uint64_t h = 1469598103934665603ULL;
  for (char c; in.get(c);)
    h = (h ^ std::uint8_t(c)) * 1099511628211ULL;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/// mc_meta.txt: what a shard's output is of (merge checks it); no times, no paths of the run.
struct Meta {
  std::string scenario, hash, controllers;
  unsigned long long seed = 0, draws = 0, shard = 0, shards = 1;
  std::string text() const {
    return "scenario=" + scenario + "\nscenario_hash=" + hash + "\nseed=" + std::to_string(seed) +
           "\ndraws=" + std::to_string(draws) + "\nshard=" + std::to_string(shard) + "/" +
           std::to_string(shards) + "\ncontrollers=" + controllers + "\n";
  }
  static Meta read(const fs::path& dir) {
    std::ifstream in(dir / "mc_meta.txt");
    if (!in) throw std::runtime_error(dir.string() + ": no mc_meta.txt (not an aug_mc output)");
    Meta m;
    for (std::string line; std::getline(in, line);) {
      const auto eq = line.find('=');
      if (eq == std::string::npos) continue;
      const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
      if (k == "scenario") m.scenario = v;
      if (k == "scenario_hash") m.hash = v;
      if (k == "seed") m.seed = std::stoull(v);
      if (k == "draws") m.draws = std::stoull(v);
      if (k == "controllers") m.controllers = v;
      if (k == "shard") {
        m.shard = std::stoull(v.substr(0, v.find('/')));
        m.shards = std::stoull(v.substr(v.find('/') + 1));
      }
    }
    return m;
  }
};

void write_summary(const fs::path& dir) {
  std::ifstream runs(dir / "mc_runs.csv");
  if (!runs) throw std::runtime_error("cannot read " + (dir / "mc_runs.csv").string());
  apps::write_text_atomically(dir / "mc_summary.csv", apps::summary_csv(runs));
}

/// The draws of shard i of n: i, i + n, i + 2n, ... below N (no list: memory flat in N).
struct ShardDraws {
  unsigned long long first = 0, step = 1, total = 0;
  std::size_t size() const {
    return std::size_t(total > first ? (total - first + step - 1) / step : 0);
  }
  std::uint64_t operator[](std::size_t p) const { return first + p * step; }
};

/// The journal's complete draws: the number of whole groups of `per_draw` rows whose draw
/// indices are the shard's first ones; the journal is cut after them (a row cut by an
/// interruption, or a draw with some of its controllers, is run again).
std::size_t resume_journal(const fs::path& journal, const std::string& header,
                           const ShardDraws& indices, std::size_t per_draw) {
  std::ifstream in(journal, std::ios::binary);
  if (!in) return 0;
  std::string line;
  if (!std::getline(in, line) || line + "\n" != header)
    throw std::runtime_error(journal.string() +
                             ": its columns differ from this run's (another scenario or "
                             "[uncertainty]?); remove it or run without --resume");
  std::size_t done = 0, rows = 0;
  std::streamoff keep = std::streamoff(header.size());
  std::streamoff pos = keep;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: cut by an interruption
    pos += std::streamoff(line.size() + 1);
    const std::size_t draw = done;
    if (draw >= indices.size() || line.rfind(std::to_string(indices[draw]) + ",", 0) != 0) break;
    if (++rows == per_draw) {
      rows = 0;
      ++done;
      keep = pos;
    }
  }
  in.close();
  fs::resize_file(journal, std::uintmax_t(keep));
  return done;
}

struct RunOptions {
  std::string scenario, out = "out/mc", keep_traces = "none", shard = "0/1";
  std::vector<std::string> controllers;
  long long draws = 0;
  unsigned long long seed = 1;
  int jobs = 1;
  bool resume = false;
  std::optional<double> duration;
};

int run(const RunOptions& o) {
  // Everything that can be refused is refused before a draw runs (exit 2).
  sim::Scenario nominal;
  apps::UncertaintySpec spec;
  std::vector<std::string> names;
  fs::path file;
  unsigned long long shard = 0, shards = 1;
  try {
    if (o.draws <= 0) throw UsageError("--draws must be >= 1, got " + std::to_string(o.draws));
    {
      const auto slash = o.shard.find('/');
      std::size_t a = 0, b = 0;
      try {
        shard = std::stoull(o.shard.substr(0, slash), &a);
        shards = std::stoull(o.shard.substr(slash + 1), &b);
      } catch (const std::exception&) {
        a = 0;
      }
      if (slash == std::string::npos || a != slash || b != o.shard.size() - slash - 1 ||
          o.shard[0] == '-' || o.shard[slash + 1] == '-')
        throw UsageError("--shard must be i/n (whole numbers), got '" + o.shard + "'");
      if (shards < 1 || shard >= shards)
        throw UsageError("--shard " + o.shard + ": i must be < n (shards 0/" +
                         std::to_string(shards) + " .. " + std::to_string(shards - 1) + "/" +
                         std::to_string(shards) + ")");
    }
    file = find_scenario(o.scenario);
    nominal = apps::read_scenario_file(file);
    spec = apps::read_uncertainty(file);
    if (o.duration) nominal.loop.duration = *o.duration;
    if (const Status st = nominal.loop.validate(); !st)
      throw UsageError("--duration: " + to_message(st.error()));
    const std::vector<std::string> all = nominal.controller_names();
    if (o.controllers.empty() || o.controllers == std::vector<std::string>{"all"}) {
      names = all;
    } else {
      for (const auto& c : o.controllers) {
        if (std::find(all.begin(), all.end(), c) == all.end()) {
          std::string known;
          for (const auto& a : all)
            known += " " + a;
          throw UsageError("--controller: '" + c + "' is not a controller of " + file.string() +
                           " (it has:" + known + ")");
        }
        names.push_back(c);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "aug_mc: " << e.what() << "\n";
    return apps::kExitUsage;
  }
  try {
    const fs::path dir = o.out;
    apps::check_output_dir(dir);
    if (o.keep_traces != "none") apps::check_output_dir(dir / "traces");  // stale ones removed
    Meta meta{file.string(), text_hash(file), "", o.seed, (unsigned long long)o.draws,
              shard,         shards};
    for (const auto& n : names)
      meta.controllers += (meta.controllers.empty() ? "" : " ") + n;
    if (o.resume && fs::exists(dir / "mc_meta.txt")) {
      const Meta old = Meta::read(dir);
      if (old.text() != meta.text())
        throw std::runtime_error((dir / "mc_meta.txt").string() +
                                 " is of another run (scenario, seed, draws, shard or "
                                 "controllers differ): remove it or run without --resume");
    }
    apps::write_text_atomically(dir / "mc_meta.txt", meta.text());
    const ShardDraws indices{shard, shards, (unsigned long long)o.draws};
    const std::string header = apps::runs_header(spec);
    const fs::path journal = dir / "mc_runs.csv.journal", final_runs = dir / "mc_runs.csv";
    std::size_t done = 0;
    if (o.resume && !fs::exists(journal) && fs::exists(final_runs)) {
      fs::rename(final_runs, journal);  // a finished run: checked and summarised again
    }
    if (o.resume) done = resume_journal(journal, header, indices, names.size());
    if (done == 0) apps::write_text_atomically(journal, header);
    std::FILE* out = std::fopen(journal.c_str(), "ab");
    if (!out) throw std::runtime_error("cannot append to " + journal.string());

    // Draws run on `jobs` threads; their rows are written in draw order (a reorder buffer), so
    // the journal is always a prefix of the shard's draws and --resume continues after it.
    std::mutex mu;
    std::map<std::size_t, std::string> ready;
    std::size_t emitted = done;
    const bool tty = ::isatty(2) == 1;
    const auto t0 = std::chrono::steady_clock::now();
    std::exception_ptr error;
    try {
      apps::parallel_for(done, indices.size(), unsigned(std::max(1, o.jobs)), [&](std::size_t p) {
        const apps::Draw d = apps::draw(spec, o.seed, indices[p]);
        std::string rows;
        for (const auto& name : names) {
          apps::DrawResult r = apps::run_draw(nominal, spec, d, name, [](const sim::TraceRow&) {});
          const bool keep = o.keep_traces == "all" || (o.keep_traces == "failures" && !r.success);
          if (keep && r.status != apps::kStatusRefused) {
            // Deterministic: flown again with the trace written (failures are known after).
            const std::string f = "draw" + std::to_string(d.index) + "_" + name + ".csv";
            apps::AtomicFile tf(dir / "traces" / f);
            apps::CsvTraceWriter<sim::TraceRow> trace(
                tf.stream(), sim::recording_thin(nominal.loop.sample_time, nominal.thin));
            apps::run_draw(nominal, spec, d, name,
                           [&](const sim::TraceRow& row) { trace.add(row); });
            trace.finish();
            tf.commit();
          }
          rows += apps::runs_row(spec, d, name, r);
        }
        std::lock_guard<std::mutex> lock(mu);
        ready.emplace(p, std::move(rows));
        for (auto it = ready.find(emitted); it != ready.end(); it = ready.find(emitted)) {
          if (std::fwrite(it->second.data(), 1, it->second.size(), out) != it->second.size() ||
              std::fflush(out) != 0)
            throw std::runtime_error("failed writing " + journal.string());
          ready.erase(it);
          ++emitted;
        }
        if (tty) {
          const double s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double rate = double(emitted - done) / std::max(s, 1e-9);
          std::fprintf(stderr, "\raug_mc: %zu/%zu draws, %.1f draws/s, ETA %.0f s   ", emitted,
                       indices.size(), rate, double(indices.size() - emitted) / rate);
        }
      });
    } catch (...) {
      error = std::current_exception();  // the journal is closed first
    }
    if (tty) std::fprintf(stderr, "\n");
    const bool closed = std::fclose(out) == 0;
    if (error) std::rethrow_exception(error);
    if (!closed) throw std::runtime_error("failed writing " + journal.string());
    fs::rename(journal, final_runs);
    write_summary(dir);
    std::printf("aug_mc: %zu draws x %zu controllers; %s/mc_runs.csv, mc_summary.csv\n",
                indices.size(), names.size(), dir.c_str());
  } catch (const std::exception& e) {
    std::cerr << "aug_mc: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  return 0;
}

/// Joins shard folders into `out`: the rows in draw order, exactly as one run writes them.
int merge(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::vector<Meta> metas;
  try {
    for (const auto& d : dirs)
      metas.push_back(Meta::read(d));
    const Meta& m0 = metas.front();
    std::vector<int> seen(m0.shards, -1);
    for (std::size_t i = 0; i < metas.size(); ++i) {
      const Meta& m = metas[i];
      if (m.hash != m0.hash || m.seed != m0.seed || m.draws != m0.draws || m.shards != m0.shards ||
          m.controllers != m0.controllers)
        throw UsageError(dirs[i] + " is a shard of another run than " + dirs[0] +
                         " (scenario, seed, draws, shard count or controllers differ)");
      if (seen[m.shard] >= 0)
        throw UsageError(dirs[i] + " and " + dirs[std::size_t(seen[m.shard])] + " are both shard " +
                         std::to_string(m.shard) + "/" + std::to_string(m.shards));
      seen[m.shard] = int(i);
    }
    for (std::size_t s = 0; s < seen.size(); ++s)
      if (seen[s] < 0)
        throw UsageError("shard " + std::to_string(s) + "/" + std::to_string(m0.shards) +
                         " is missing");
  } catch (const std::exception& e) {
    std::cerr << "aug_mc merge: " << e.what() << "\n";
    return apps::kExitUsage;
  }
  try {
    const Meta& m0 = metas.front();
    std::vector<std::ifstream> in(m0.shards);
    std::string header;
    for (std::size_t i = 0; i < metas.size(); ++i) {
      auto& f = in[metas[i].shard];
      f.open(fs::path(dirs[i]) / "mc_runs.csv", std::ios::binary);
      std::string h;
      if (!f || !std::getline(f, h))
        throw std::runtime_error(dirs[i] +
                                 ": no finished mc_runs.csv (run it to the end, or "
                                 "--resume it)");
      if (i > 0 && h != header) throw std::runtime_error(dirs[i] + ": other columns");
      header = h;
    }
    std::size_t per_draw = 1;
    for (char c : m0.controllers)
      per_draw += c == ' ';
    apps::check_output_dir(out_dir);
    apps::write_file_atomically(fs::path(out_dir) / "mc_runs.csv", [&](std::ostream& os) {
      os << header << '\n';
      for (unsigned long long k = 0; k < m0.draws; ++k) {
        auto& f = in[k % m0.shards];
        for (std::size_t c = 0; c < per_draw; ++c) {
          std::string line;
          if (!std::getline(f, line) || line.rfind(std::to_string(k) + ",", 0) != 0)
            throw std::runtime_error("shard " + std::to_string(k % m0.shards) + ": draw " +
                                     std::to_string(k) + " is missing");
          os << line << '\n';
        }
      }
    });
    Meta m = m0;
    m.shard = 0;
    m.shards = 1;
    apps::write_text_atomically(fs::path(out_dir) / "mc_meta.txt", m.text());
    write_summary(out_dir);
    std::printf("aug_mc merge: %llu draws into %s\n", m0.draws, out_dir.c_str());
  } catch (const std::exception& e) {
    std::cerr << "aug_mc merge: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  apps::remove_temporaries_on_signal();
  if (argc > 1 && std::string(argv[1]) == "merge") {
    CLI::App app{"Joins aug_mc shard folders (--shard i/n) into the files one run writes."};
    std::vector<std::string> dirs;
    std::string out_dir;
    app.add_option("dirs", dirs, "the shard folders (every i of n once)")->required();
    app.add_option("--out", out_dir, "output folder")->required();
    if (const auto rc = apps::parse_command_line(app, argc - 1, argv + 1)) return *rc;
    return merge(dirs, out_dir);
  }
  CLI::App app{
      "Monte Carlo over a scenario file's [uncertainty] (docs/monte_carlo.md).\n"
      "Writes DIR/mc_runs.csv (one row per draw and controller) and DIR/mc_summary.csv.\n"
      "Exit 0 when it ran (whatever the success rate), 1 when it could not run, 2 on usage\n"
      "errors. 'aug_mc merge DIR... --out DIR' joins shards."};
  RunOptions o;
  app.add_option("--scenario", o.scenario, "scenario NAME or PATH to a .toml file")->required();
  app.add_option("--draws", o.draws, "number of draws N (>= 1)")->required();
  app.add_option("--seed", o.seed, "seed S: draw k's values depend only on S and k")
      ->capture_default_str();
  app.add_option("--controller", o.controllers, "controller(s) to fly (repeat; default all)");
  const unsigned cores = std::thread::hardware_concurrency();
  o.jobs = cores > 0 ? int(cores) : 1;
  app.add_option("--jobs", o.jobs, "threads (the files do not depend on it; default: cores)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--out", o.out, "output folder DIR")->capture_default_str();
  app.add_option("--shard", o.shard, "run only draws i, i+n, i+2n, ... (i/n, 0 <= i < n)")
      ->capture_default_str();
  app.add_flag("--resume", o.resume, "continue an interrupted run in DIR, skipping done draws");
  app.add_option("--keep-traces", o.keep_traces,
                 "write DIR/traces/draw<k>_<controller>.csv for failures or all runs (at the "
                 "scenario's recording rate: its `thin`, else one row per 0.1 s)")
      ->check(CLI::IsMember({"none", "failures", "all"}))
      ->capture_default_str();
  app.add_option("--duration", o.duration, "simulated time [s] (default: the file's)");
  app.set_version_flag("--version", AUG_VERSION_STRING);
  if (const auto rc = apps::parse_command_line(app, argc, argv)) return *rc;
  // The signal handler's table holds 8 temporaries: a trace each per thread, and the summary.
  if (o.keep_traces != "none") o.jobs = std::min(o.jobs, 6);
  return run(o);
}
