// SPDX-License-Identifier: MIT
#pragma once
// aug_sim's checks of a whole command line, before the first simulation runs: the
// size of each trace, two runs writing one file, events after the end, and the message of a
// mode / integrator conflict naming where each came from. Each throws std::invalid_argument
// (exit 2) or warns on a stream.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aug/record/columns.hpp"
#include "aug/record/trace.hpp"
#include "aug/scenario/scenario.hpp"

namespace aug::apps {

/// The largest trace aug_sim writes: 2 GB (2e9 bytes), as estimated by trace_size_bound().
inline constexpr double kMaxTraceBytes = 2e9;
/// Bytes per value in the estimate: the longest shortest-form double ("-1.2345678901234567e-308",
/// 24 characters) and its separator. Real traces are about half of this bound.
inline constexpr double kBytesPerValue = 25;

/// Rows of a run's trace: the samples of `duration` at `sample_time` (t = 0 included), every
/// `thin`-th, and the last.
inline double trace_rows(double duration, double sample_time, int thin) {
  const double samples = std::floor(duration / sample_time) + 1;
  return std::ceil(samples / double(thin < 1 ? 1 : thin)) + 1;
}

/// An upper bound of the bytes of a trace of `rows` rows.
inline double trace_size_bound(double rows) {
  const double columns = double(sim::Columns<sim::TraceRow>::list.size());
  return (rows + 1) * columns * kBytesPerValue;
}

namespace run_checks_detail {
/// `v` with `digits` significant digits, or (digits = 17) the shortest text that reads back as v.
inline std::string g(double v, int digits = 4) {
  char buf[64];
  if (digits >= 17) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}
}  // namespace run_checks_detail

/// Refuses a run whose trace would exceed kMaxTraceBytes, with the numbers and the fix.
inline void check_trace_size(const std::filesystem::path& file, const sim::Scenario& sc, int thin) {
  using run_checks_detail::g;
  const double rows = trace_rows(sc.loop.duration, sc.loop.sample_time, thin);
  const double bytes = trace_size_bound(rows);
  if (bytes <= kMaxTraceBytes) return;
  const double rows1 = trace_rows(sc.loop.duration, sc.loop.sample_time, 1);
  const double need = std::ceil(trace_size_bound(rows1) / kMaxTraceBytes);
  // need <= 1e6 (the --thin range): LoopOptions::validate allows at most 1e9 samples.
  const std::string fix =
      "use --thin " + g(need, 17) + " (or more), a shorter duration or a longer sample_time";
  throw std::invalid_argument(file.string() + ": each trace would hold " + g(rows) +
                              " rows, up to " + g(bytes / 1e9) + " GB (duration " +
                              g(sc.loop.duration, 17) + " s / sample_time " +
                              g(sc.loop.sample_time, 17) + " s / --thin " + std::to_string(thin) +
                              "), beyond the limit of " + g(kMaxTraceBytes / 1e9) + " GB: " + fix);
}

/// Refuses two runs of one command line that would write the same trace file (two scenario files
/// with the same stem, or one file given twice), naming both files. traces[i]: the trace names of
/// files[i].
inline void check_distinct_outputs(const std::vector<std::filesystem::path>& files,
                                   const std::vector<std::vector<std::string>>& traces) {
  std::map<std::string, std::filesystem::path> writer;  // trace file name -> scenario file
  for (std::size_t i = 0; i < traces.size() && i < files.size(); ++i) {
    for (const std::string& name : traces[i]) {
      const auto [it, fresh] = writer.emplace(name, files[i]);
      if (fresh) continue;
      std::error_code ec;
      const bool same = std::filesystem::equivalent(it->second, files[i], ec);
      if (same)
        throw std::invalid_argument(files[i].string() + " is given twice: both runs would write " +
                                    name);
      throw std::invalid_argument(it->second.string() + " and " + files[i].string() +
                                  " would both write " + name +
                                  " (a scenario is named after its file's stem): rename one, or "
                                  "run them with different --out folders");
    }
  }
}

/// Warns (on `err`) about each event at or after the end of the run: it never happens.
inline void warn_late_events(const std::filesystem::path& file, const sim::Scenario& sc,
                             std::ostream& err) {
  using run_checks_detail::g;
  for (std::size_t i = 0; i < sc.loop.events.size(); ++i) {
    const double t = sc.loop.events[i].t;
    if (t > sc.loop.duration)
      err << "aug_sim: warning: " << file.string() << ": key 'events[" << i << "].t' = " << g(t, 17)
          << " s is after the end of the run (duration " << g(sc.loop.duration, 17)
          << " s): the event never happens\n";
  }
}

/// The message refusing continuous mode with CVODE, naming where each setting came from.
inline std::string mode_integrator_conflict(const std::filesystem::path& file, bool mode_from_cli,
                                            bool integrator_from_cli) {
  const std::string mode = mode_from_cli ? "--mode continuous" : "key 'mode' = \"continuous\"";
  const std::string integ =
      integrator_from_cli ? "--integrator cvode" : "key 'integrator' = \"cvode\"";
  const bool both_cli = mode_from_cli && integrator_from_cli;
  return (both_cli ? std::string() : file.string() + ": ") + mode + " with " + integ +
         ": CVODE must not integrate sign() (use the sampled mode with cvode, or the rk4 "
         "integrator in continuous mode)";
}

}  // namespace aug::apps
