// SPDX-License-Identifier: MIT
#pragma once
// aug_calibrate's input: the field record (CSV columns time_s, pressure_bar, pitch_rad,
// buoyancy_drive_cm3, density_kg_m3, adcp_speed_m_s; docs/field-validation.md), read with errors
// that name the file, line and column, and the centred local quadratic fit that gives the
// vertical speed and the pitch's derivatives.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace aug::apps::calibration {

/// Bad data (exit 1) or, with usage = true, a bad option value (exit 2); the message names it.
struct BadInput : std::runtime_error {
  explicit BadInput(const std::string& m, bool usage_error = false)
      : std::runtime_error(m), usage(usage_error) {}
  bool usage;
};
struct BadOption : BadInput {
  explicit BadOption(const std::string& m) : BadInput(m, true) {}
};

inline constexpr const char* kColumns[] = {
    "time_s", "pressure_bar", "pitch_rad", "buoyancy_drive_cm3", "density_kg_m3", "adcp_speed_m_s"};

struct Record {
  std::vector<double> t, p_bar, pitch, drive, rho, adcp;
};

inline Record read_record(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw BadInput("--data " + path + ": cannot be opened");
  Record r;
  std::vector<double>* cols[] = {&r.t, &r.p_bar, &r.pitch, &r.drive, &r.rho, &r.adcp};
  std::string line;
  int index[6] = {-1, -1, -1, -1, -1, -1};
  std::size_t n_fields = 0, line_no = 0;
  bool header = false;
  while (std::getline(f, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string s; std::getline(ss, s, ',');)
      fields.push_back(s);
    if (!header) {
      header = true;
      n_fields = fields.size();
      for (int c = 0; c < 6; ++c) {
        const auto it = std::find(fields.begin(), fields.end(), kColumns[c]);
        if (it == fields.end())
          throw BadInput(path + ": missing column '" + kColumns[c] + "' in the header line " +
                         std::to_string(line_no));
        index[c] = int(it - fields.begin());
      }
      continue;
    }
    if (fields.size() != n_fields)
      throw BadInput(path + " line " + std::to_string(line_no) + ": " +
                     std::to_string(fields.size()) + " fields, the header has " +
                     std::to_string(n_fields));
    for (int c = 0; c < 6; ++c) {
      const std::string& s = fields[std::size_t(index[c])];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || (c != 5 && !std::isfinite(v)))
        throw BadInput(path + " line " + std::to_string(line_no) + ": column '" + kColumns[c] +
                       "' = '" + s + "' is not a finite number");
      cols[c]->push_back(v);
    }
    const std::size_t n = r.t.size();
    if (n > 1 && !(r.t[n - 1] > r.t[n - 2])) {
      std::ostringstream m;
      m.precision(17);
      m << path << " line " << line_no << ": time_s = " << r.t[n - 1]
        << " does not increase (previous " << r.t[n - 2] << "): time must be strictly monotonic";
      throw BadInput(m.str());
    }
  }
  if (!header) throw BadInput(path + ": no header line (columns time_s, pressure_bar, ...)");
  if (r.t.size() < 10)
    throw BadInput(path + ": " + std::to_string(r.t.size()) + " samples, need at least 10");
  return r;
}

/// Centred local quadratic least-squares fit of y(t) over |t - t_i| <= half: value, first and
/// second derivative at t_i (a Savitzky-Golay filter on non-uniform time; fewer than 3 points in
/// the window: linear, then the value alone).
struct Derivatives {
  std::vector<double> y, dy, d2y;
};
inline Derivatives local_fit(const std::vector<double>& t, const std::vector<double>& y,
                             double half) {
  const std::size_t n = t.size();
  Derivatives d{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t[i] - t[lo] > half)
      ++lo;
    while (hi + 1 < n && t[hi + 1] - t[i] <= half)
      ++hi;
    const std::size_t m = hi - lo + 1;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t k = lo; k <= hi; ++k) {
      const double tau = t[k] - t[i];
      const Eigen::Vector3d phi(1, tau, tau * tau);
      A += phi * phi.transpose();
      b += phi * y[k];
    }
    if (m >= 3) {
      const Eigen::Vector3d c = A.ldlt().solve(b);
      d.y[i] = c[0], d.dy[i] = c[1], d.d2y[i] = 2 * c[2];
    } else if (m == 2) {
      const std::size_t k = lo == i ? hi : lo;
      d.y[i] = y[i], d.dy[i] = (y[k] - y[i]) / (t[k] - t[i]), d.d2y[i] = 0;
    } else {
      d.y[i] = y[i], d.dy[i] = 0, d.d2y[i] = 0;
    }
  }
  return d;
}

inline double to_double(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    throw BadOption(what + ": '" + s + "' is not a finite number");
  return v;
}

}  // namespace aug::apps::calibration
