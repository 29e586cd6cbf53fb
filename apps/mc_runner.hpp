// SPDX-License-Identifier: MIT
#pragma once
// One Monte Carlo draw flown by one controller, its row of mc_runs.csv, and mc_summary.csv
// computed from mc_runs.csv (so a merged set of shards gives the same summary as one run).
// Shared by aug_mc and aug_tune. Format: docs/monte_carlo.md.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "csv_writer.hpp"
#include "run_scenario.hpp"
#include "uncertainty.hpp"

namespace aug::apps {

struct DrawResult {
  int status = kStatusRefused;  ///< sim::RunStatus, or kStatusRefused
  bool success = false;
  std::string reason;
  double t_end = std::numeric_limits<double>::quiet_NaN();
  sim::Metrics metrics{};
};

/// Flies draw `d` of `nominal` with controller `name`; `record` sees each trace row.
/// A drawn scenario that cannot be flown is a "refused" result (its reason), not an exception.
inline DrawResult run_draw(const sim::Scenario& nominal, const UncertaintySpec& spec, const Draw& d,
                           const std::string& name, const Recorder& record) {
  DrawResult r;
  try {
    const sim::Scenario sc = drawn_scenario(nominal, spec, d);
    const sim::RunOutcome out = run_scenario(sc, name, record);
    r.status = int(out.result.status);
    r.reason = out.result.reason;
    r.t_end = out.result.t_end;
    r.metrics = out.metrics;
  } catch (const std::invalid_argument& e) {
    r.status = kStatusRefused;
    r.reason = e.what();
  }
  r.success = r.status != kStatusRefused && succeeded(spec.success, r.status, r.metrics);
  return r;
}

inline std::string csv_quoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return q + "\"";
}

/// The columns of mc_runs.csv before the metrics.
inline std::string runs_header(const UncertaintySpec& spec) {
  std::string h = "draw,controller";
  for (const auto& v : spec.variables)
    h += "," + v.name;
  if (spec.sensor_seed) h += ",sensors.seed";
  h += ",status,success,reason,t_end";
  for (const auto& c : sim::Columns<sim::Metrics>::list)
    h += std::string(",") + c.name;
  return h + "\n";
}

inline std::string runs_row(const UncertaintySpec& spec, const Draw& d, const std::string& name,
                            const DrawResult& r) {
  std::string row = std::to_string(d.index) + "," + name;
  for (std::size_t k = 0; k < spec.variables.size(); ++k) {
    row += ',';
    append_number(row, d.values[k] / spec.variables[k].unit);
  }
  if (spec.sensor_seed) row += "," + std::to_string(d.sensor_seed);
  row += std::string(",") + status_name(r.status) + "," + (r.success ? "1" : "0") + "," +
         csv_quoted(r.reason) + ",";
  append_number(row, r.t_end);
  for (const auto& c : sim::Columns<sim::Metrics>::list) {
    row += ',';
    append_number(row, r.metrics.*c.value);
  }
  return row + "\n";
}

/// The fields of one CSV line (RFC 4180 quotes; the line without its newline).
inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        f.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        f.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      f.emplace_back();
    } else {
      f.back() += c;
    }
  }
  return f;
}

/// A 95 % Wilson score interval of k successes in n.
inline void wilson_interval(double k, double n, double& lo, double& hi) {
  const double z = 1.959963984540054, p = k / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z / (1 + z2n) * std::sqrt(p * (1 - p) / n + z2n / (4 * n));
  lo = std::max(0.0, centre - half);
  hi = std::min(1.0, centre + half);
}

/// The q-quantile of sorted values (linear between order statistics, R's type 7).
inline double quantile(const std::vector<double>& sorted, double q) {
  const double h = (double(sorted.size()) - 1) * q;
  const std::size_t lo = std::size_t(std::floor(h));
  const std::size_t hi = std::min(sorted.size() - 1, lo + 1);
  return sorted[lo] + (h - double(lo)) * (sorted[hi] - sorted[lo]);
}

/// mc_summary.csv from the text of mc_runs.csv: per controller (in order of appearance) the
/// success rate with its Wilson interval, then each metric's count of finite values, mean and
/// quantiles. Memory: one double per run and metric.
inline std::string summary_csv(std::istream& runs) {
  std::string line;
  if (!std::getline(runs, line)) throw std::runtime_error("mc_runs.csv is empty");
  const std::vector<std::string> header = csv_fields(line);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("mc_runs.csv has no column " + name);
    return std::size_t(it - header.begin());
  };
  const std::size_t c_ctrl = col("controller"), c_success = col("success");
  const std::size_t c_first = col("t_end") + 1;
  struct Acc {
    double runs = 0, successes = 0;
    std::vector<std::vector<double>> values;
  };
  std::vector<std::string> order;
  std::map<std::string, Acc> acc;
  const std::size_t n_metrics = header.size() - c_first;
  while (std::getline(runs, line)) {
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() != header.size())
      throw std::runtime_error("mc_runs.csv: a row of the wrong width");
    auto [it, fresh] = acc.try_emplace(f[c_ctrl]);
    if (fresh) {
      order.push_back(f[c_ctrl]);
      it->second.values.resize(n_metrics);
    }
    Acc& a = it->second;
    a.runs += 1;
    a.successes += f[c_success] == "1";
    for (std::size_t m = 0; m < n_metrics; ++m) {
      const double v = std::strtod(f[c_first + m].c_str(), nullptr);
      if (std::isfinite(v)) a.values[m].push_back(v);
    }
  }
  std::string out = "controller,quantity,count,value,ci_lo,ci_hi,min,q05,q25,q50,q75,q95,max\n";
  const auto num = [&](double v) {
    out += ',';
    append_number(out, v);
  };
  for (const auto& name : order) {
    Acc& a = acc[name];
    double lo, hi;
    wilson_interval(a.successes, a.runs, lo, hi);
    out += name + ",success_rate," + std::to_string(long(a.runs));
    num(a.successes / a.runs);
    num(lo);
    num(hi);
    out += ",,,,,,,\n";
    for (std::size_t m = 0; m < n_metrics; ++m) {
      std::vector<double>& v = a.values[m];
      out += name + "," + header[c_first + m] + "," + std::to_string(v.size());
      if (v.empty()) {
        out += ",,,,,,,,,,\n";
        continue;
      }
      std::sort(v.begin(), v.end());
      double sum = 0;
      for (double x : v)
        sum += x;
      num(sum / double(v.size()));
      out += ",,";
      num(v.front());
      for (double q : {0.05, 0.25, 0.5, 0.75, 0.95})
        num(quantile(v, q));
      num(v.back());
      out += '\n';
      std::vector<double>().swap(v);
    }
  }
  return out;
}

}  // namespace aug::apps
