// SPDX-License-Identifier: MIT
#pragma once
// aug_calibrate's fit: the parameters a fit may choose (by name, with unit and range), the
// steady or dynamic flight model over the training part, and Eigen's Levenberg-Marquardt with
// the bounds as p = lo + (hi - lo) (1 + sin u) / 2 (docs/field-validation.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "aug/world/prescribed_flight.hpp"
#include "field_record.hpp"

namespace aug::apps::calibration {

using aug::sim::FlightInput;
using aug::sim::FlightTrace;
using aug::sim::FlightVehicle;

/// The parameters a fit may choose, by name, with their unit.
struct ParameterDef {
  const char* name;
  const char* unit;
  double lo, hi;  ///< the physically meaningful range (bounds and values outside are refused)
  double FlightVehicle::*top;
  double aug::SlocumPolar<double>::*polar;
};
inline const ParameterDef kParameters[] = {
    {"C_d0", "-", 0, 10, nullptr, &aug::SlocumPolar<double>::C_d0},
    {"C_d1", "1/rad^2", 0, 1000, nullptr, &aug::SlocumPolar<double>::C_d1},
    {"a_h", "1/rad", 0, 100, nullptr, &aug::SlocumPolar<double>::a_h},
    {"lift_factor", "-", 0.01, 10, &FlightVehicle::lift_factor, nullptr},
    {"V_g", "m^3", 1e-6, 10, &FlightVehicle::V_g, nullptr},
    {"kappa", "1/Pa", 0, 1e-7, &FlightVehicle::kappa, nullptr},
    {"m_b", "kg", 0, 1000, &FlightVehicle::m_b, nullptr},
};
inline double& field(FlightVehicle& v, const ParameterDef& d) {
  return d.top ? v.*d.top : v.polar.*d.polar;
}
inline const ParameterDef& parameter(const std::string& name, const std::string& option) {
  for (const auto& d : kParameters)
    if (name == d.name) return d;
  std::string names;
  for (const auto& d : kParameters)
    names += std::string(names.empty() ? "" : ", ") + d.name;
  throw BadOption(option + ": unknown parameter '" + name + "' (one of " + names + ")");
}

inline void check_range(const ParameterDef& d, double v, const std::string& option) {
  if (!(v >= d.lo && v <= d.hi)) {
    std::ostringstream m;
    m << option << ": " << d.name << " = " << v << " " << d.unit << " outside [" << d.lo << ", "
      << d.hi << "]";
    throw BadOption(m.str());
  }
}

struct FitParameter {
  const ParameterDef* def;
  double lo, hi;
};

inline FitParameter parse_fit(const std::string& spec) {
  const auto c1 = spec.find(':');
  const std::string name = spec.substr(0, c1);
  FitParameter f{&parameter(name, "--fit " + spec), 0, 0};
  if (c1 == std::string::npos)
    throw BadOption("--fit " + spec + ": parameter '" + name +
                    "' has no bounds (write NAME:LOWER:UPPER)");
  const auto c2 = spec.find(':', c1 + 1);
  if (c2 == std::string::npos)
    throw BadOption("--fit " + spec + ": parameter '" + name +
                    "' needs both bounds (write NAME:LOWER:UPPER)");
  f.lo = to_double(spec.substr(c1 + 1, c2 - c1 - 1), "--fit " + spec + " lower bound");
  f.hi = to_double(spec.substr(c2 + 1), "--fit " + spec + " upper bound");
  check_range(*f.def, f.lo, "--fit " + spec + " lower bound");
  check_range(*f.def, f.hi, "--fit " + spec + " upper bound");
  if (!(f.hi > f.lo))
    throw BadOption("--fit " + spec + ": upper bound must exceed the lower bound for '" + name +
                    "'");
  return f;
}

struct Stats {
  double rms = 0, bias = 0;
  std::size_t n = 0;
};
/// RMS and mean of model - measured over the masked samples with a finite measurement.
inline Stats stats(const std::vector<double>& model, const std::vector<double>& meas,
                   const std::vector<char>& mask) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    if (!mask[i] || !std::isfinite(meas[i])) continue;
    const double e = model[i] - meas[i];
    sum += e, sum2 += e * e, ++s.n;
  }
  if (s.n) s.bias = sum / double(s.n), s.rms = std::sqrt(sum2 / double(s.n));
  return s;
}

enum class Kind { steady, dynamic };

struct Problem {
  const std::vector<FlightInput>* in;
  const std::vector<double>* w_meas;
  const std::vector<char>* train;
  std::vector<FitParameter> fit;
  FlightVehicle base;
  Kind kind;
  aug::sim::DynamicFlightOptions dyn;
  std::size_t last_train = 0;  ///< the dynamic runs stop after the last training sample

  FlightVehicle vehicle(const Eigen::VectorXd& u) const {
    FlightVehicle v = base;
    for (std::size_t k = 0; k < fit.size(); ++k)
      field(v, *fit[k].def) =
          fit[k].lo + (fit[k].hi - fit[k].lo) * 0.5 * (1 + std::sin(u[Eigen::Index(k)]));
    return v;
  }
  FlightTrace run(const FlightVehicle& v, bool whole) const {
    if (kind == Kind::steady) return aug::sim::steady_flight(*in, v);
    if (whole) return aug::sim::dynamic_flight(*in, v, dyn);
    const std::vector<FlightInput> part(in->begin(), in->begin() + long(last_train + 1));
    return aug::sim::dynamic_flight(part, v, dyn);
  }
};

struct Functor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  const Problem* pr;
  std::vector<std::size_t> rows;
  int inputs() const { return int(pr->fit.size()); }
  int values() const { return int(std::max(rows.size(), pr->fit.size())); }
  int operator()(const Eigen::VectorXd& u, Eigen::VectorXd& f) const {
    const FlightTrace tr = pr->run(pr->vehicle(u), false);
    f.setZero(values());
    for (std::size_t k = 0; k < rows.size(); ++k)
      f[Eigen::Index(k)] = tr.z_dot[rows[k]] - (*pr->w_meas)[rows[k]];
    return 0;
  }
};

struct FitResult {
  FlightVehicle vehicle;
  FlightTrace trace;
  int lm_info = 0;
  long evaluations = 0;
  double seconds = 0;
};

inline FitResult calibrate(const Problem& pr) {
  const auto start = std::chrono::steady_clock::now();
  Functor fn{&pr, {}};
  for (std::size_t i = 0; i < pr.train->size(); ++i)
    if ((*pr.train)[i] && std::isfinite((*pr.w_meas)[i])) fn.rows.push_back(i);
  Eigen::VectorXd u(Eigen::Index(pr.fit.size()));
  FlightVehicle v0 = pr.base;
  for (std::size_t k = 0; k < pr.fit.size(); ++k) {
    const FitParameter& f = pr.fit[k];
    double s = 2 * (field(v0, *f.def) - f.lo) / (f.hi - f.lo) - 1;
    s = std::clamp(s, -0.9, 0.9);  // start inside the bounds (sin' = 0 on them)
    u[Eigen::Index(k)] = std::asin(s);
  }
  FitResult r;
  if (!pr.fit.empty()) {
    Eigen::NumericalDiff<Functor> nd(fn);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Functor>, double> lm(nd);
    lm.parameters.maxfev = 400;
    lm.parameters.xtol = 1e-8;
    lm.parameters.ftol = 1e-10;
    r.lm_info = int(lm.minimize(u));
    r.evaluations = long(lm.nfev);
  }
  r.vehicle = pr.vehicle(u);
  r.trace = pr.run(r.vehicle, true);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace aug::apps::calibration
