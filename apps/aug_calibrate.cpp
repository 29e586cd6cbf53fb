// SPDX-License-Identifier: MIT
// aug_calibrate: fit the flight model's parameters to a glider's measured vertical speed and
// validate them against an independent speed through water (docs/field-validation.md).
//
// The record (data/field/comet_2016.csv) gives pressure, pitch, buoyancy drive and density; the
// vertical speed is the pressure's derivative (a centred local quadratic least-squares fit over
// --dzdt-window seconds), the imposed pitch and its first two derivatives come from the same fit
// over --pitch-window seconds. Chosen parameters (--fit NAME:LOWER:UPPER) are fitted with Eigen's
// Levenberg-Marquardt (bounds by the transform p = lo + (hi - lo) (1 + sin u) / 2) on the training
// part, for the steady-state glide relations and for the dynamic model (aug/sim/
// prescribed_flight.hpp, RK4); both are reported on the held-out part as JSON.
// Exit 0 on success, 1 for bad data, 2 for a bad option (each message names the column, line,
// option or parameter).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aug/world/prescribed_flight.hpp"
#include "calibration.hpp"
#if AUG_CALIBRATE_WITH_CVODE
#include "aug/sim/cvode_stepper.hpp"
#endif
#include "aug/version.hpp"
#include "cli_parse.hpp"

namespace {

using namespace aug::apps::calibration;

std::vector<double> fractions(const std::string& spec, const std::string& option) {
  const auto c = spec.find(':');
  if (c == std::string::npos)
    throw BadOption(option + " " + spec + ": write START:END (fractions)");
  const double a = to_double(spec.substr(0, c), option + " start");
  const double b = to_double(spec.substr(c + 1), option + " end");
  if (!(a >= 0 && b <= 1 && b > a))
    throw BadOption(option + " " + spec + ": need 0 <= START < END <= 1");
  return {a, b};
}

void print_stats(const char* name, const Stats& s, bool comma) {
  std::printf("      \"%s\": {\"rms\": %.6g, \"bias\": %.6g, \"n\": %zu}%s\n", name, s.rms, s.bias,
              s.n, comma ? "," : "");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Calibrate the flight model (steady-state and dynamic, pitch imposed) on a glider record "
      "and validate it on a held-out part (docs/field-validation.md).\n"
      "Prints one JSON object. Exit 0 on success, 1 for bad data, 2 for usage errors."};
  std::string data, series;
  std::vector<std::string> fit_specs, set_specs;
  std::string train_spec = "0:0.5", test_spec = "0.5:1", model = "both";
  double min_depth = 10, max_depth = 35, dzdt_window = 10, pitch_window = 10;
  double k1 = 0.2, k2 = 0.92, mass = 70.1, rho0 = 0, adcp_outlier = 0.05, turn_window = 60;
  FlightVehicle base;
  base.glider.m_p = 9;
  base.m_b = 1;
  aug::sim::DynamicFlightOptions dyn;
  app.add_option("--data", data, "record CSV (columns: data/field/README.md)")->required();
  app.add_option("--fit", fit_specs,
                 "NAME:LOWER:UPPER, repeatable; NAME one of C_d0 C_d1 a_h lift_factor V_g kappa "
                 "m_b");
  app.add_option("--set", set_specs, "NAME=VALUE: a fixed (or starting) value, repeatable");
  app.add_option("--train", train_spec, "training part START:END, fractions of the record's time")
      ->capture_default_str();
  app.add_option("--test", test_spec, "held-out part START:END")->capture_default_str();
  app.add_option("--min-depth", min_depth, "samples shallower are not fitted nor scored [m]")
      ->capture_default_str();
  app.add_option("--max-depth", max_depth, "samples deeper are not fitted nor scored [m]")
      ->capture_default_str();
  app.add_option("--dzdt-window", dzdt_window, "width of the depth-rate filter [s]")
      ->capture_default_str();
  app.add_option("--pitch-window", pitch_window, "width of the pitch filter [s]")
      ->capture_default_str();
  app.add_option("--mass", mass, "vehicle mass m_h + m_p + m_b [kg]")->capture_default_str();
  app.add_option("--k1", k1, "added mass along the hull, fraction of the mass")
      ->capture_default_str();
  app.add_option("--k2", k2, "added mass across the hull, fraction of the mass")
      ->capture_default_str();
  app.add_option("--rho0", rho0, "density converting pressure to depth [kg/m^3] (0: the mean)");
  app.add_option("--max-step", dyn.max_step, "RK4 step bound of the dynamic model [s]")
      ->capture_default_str();
  app.add_option("--model", model, "steady, dynamic or both")
      ->check(CLI::IsMember({"steady", "dynamic", "both"}))
      ->capture_default_str();
  app.add_option("--adcp-outlier", adcp_outlier,
                 "drop an ADCP profile whose median w/U (the sine of the glide angle it implies "
                 "with the pressure's depth rate) differs from the profiles' median by more (0: "
                 "keep all)")
      ->capture_default_str();
  app.add_option("--turn-window", turn_window,
                 "the inflection score: samples within this time of a pitch sign change [s]")
      ->capture_default_str();
  bool cvode = false;
  app.add_flag("--cvode", cvode,
               "also run the fitted dynamic model through CVODE and report it (dynamic_cvode)");
  app.add_option("--series", series, "write the modelled series to this CSV (for the figures)");
  app.set_version_flag("--version", AUG_VERSION_STRING);
  if (const auto rc = aug::apps::parse_command_line(app, argc, argv)) return *rc;

  try {
    const auto check_positive = [](double v, const char* name) {
      if (!std::isfinite(v) || !(v > 0))
        throw BadOption(std::string(name) + " " + std::to_string(v) + ": must be > 0");
    };
    check_positive(dzdt_window, "--dzdt-window");
    check_positive(pitch_window, "--pitch-window");
    check_positive(mass, "--mass");
    check_positive(dyn.max_step, "--max-step");
    check_positive(turn_window, "--turn-window");
    if (!std::isfinite(adcp_outlier) || adcp_outlier < 0)
      throw BadOption("--adcp-outlier " + std::to_string(adcp_outlier) + ": must be >= 0");
    if (!(k1 >= 0 && k2 >= 0)) throw BadOption("--k1/--k2: added mass fractions must be >= 0");
    if (!(max_depth > min_depth)) throw BadOption("--max-depth must exceed --min-depth");
    std::vector<FitParameter> fit;
    for (const auto& s : fit_specs) {
      fit.push_back(parse_fit(s));
      for (std::size_t k = 0; k + 1 < fit.size(); ++k)
        if (fit[k].def == fit.back().def) throw BadOption("--fit " + s + ": parameter given twice");
    }
    for (const auto& s : set_specs) {
      const auto eq = s.find('=');
      if (eq == std::string::npos) throw BadOption("--set " + s + ": write NAME=VALUE");
      const ParameterDef& d = parameter(s.substr(0, eq), "--set " + s);
      const double v = to_double(s.substr(eq + 1), "--set " + s);
      check_range(d, v, "--set " + s);
      field(base, d) = v;
    }
    const auto train_f = fractions(train_spec, "--train");
    const auto test_f = fractions(test_spec, "--test");

    const Record rec = read_record(data);
    const std::size_t n = rec.t.size();
    double rho_mean = 0;
    for (double r : rec.rho)
      rho_mean += r / double(n);
    if (rho0 == 0) rho0 = rho_mean;
    if (!std::isfinite(rho0) || !(rho0 > 0)) throw BadOption("--rho0: must be > 0");
    const double g = base.glider.g;
    base.glider.m_h = mass - base.glider.m_p - base.m_b;
    check_positive(base.glider.m_h, "--mass minus m_p and m_b (the hull mass m_h)");
    base.glider.m_f1 = k1 * mass;
    base.glider.m_f3 = k2 * mass;

    // Depth from pressure, its rate and the pitch through the local quadratic fits.
    std::vector<double> depth(n), t_rel(n);
    for (std::size_t i = 0; i < n; ++i)
      depth[i] = rec.p_bar[i] * 1e5 / (rho0 * g), t_rel[i] = rec.t[i] - rec.t[0];
    const Derivatives dz = local_fit(t_rel, depth, 0.5 * dzdt_window);
    const Derivatives th = local_fit(t_rel, rec.pitch, 0.5 * pitch_window);
    std::vector<FlightInput> in(n);
    for (std::size_t i = 0; i < n; ++i) {
      in[i].t = t_rel[i];
      in[i].p = rec.p_bar[i] * 1e5;
      in[i].theta = th.y[i];
      in[i].omega2 = th.dy[i];
      in[i].omega2_dot = th.d2y[i];
      in[i].V_bp = rec.drive[i] * 1e-6;
      in[i].rho = rec.rho[i];
    }
    const double T = t_rel.back();
    std::vector<char> train(n), test(n);
    std::size_t n_train = 0, n_test = 0, last_train = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const bool depth_ok = depth[i] >= min_depth && depth[i] <= max_depth;
      const double f = t_rel[i] / T;
      train[i] = depth_ok && f >= train_f[0] && f <= train_f[1];
      test[i] = depth_ok && f >= test_f[0] && f <= test_f[1];
      n_train += train[i], n_test += test[i];
      if (f <= train_f[1]) last_train = i;
    }
    if (n_train < 2 * fit.size() + 10)
      throw BadOption("--train " + train_spec + ": the training window holds " +
                      std::to_string(n_train) + " samples between --min-depth and --max-depth" +
                      " (empty window; need at least " + std::to_string(2 * fit.size() + 10) + ")");
    if (n_test == 0)
      throw BadOption("--test " + test_spec +
                      ": the held-out window holds no sample between --min-depth and --max-depth");

    // ADCP profiles (runs of finite samples): one whose implied glide angle departs from the
    // others' is an instrument outlier, found without the model (docs/field-validation.md).
    std::vector<double> adcp_ok = rec.adcp;
    std::vector<std::pair<double, double>> dropped;
    {
      struct Profile {
        std::size_t a, b;
        double ratio;
      };
      std::vector<Profile> profiles;
      for (std::size_t i = 0; i < n;) {
        if (!std::isfinite(rec.adcp[i])) {
          ++i;
          continue;
        }
        std::size_t j = i;
        std::vector<double> r;
        for (; j < n && std::isfinite(rec.adcp[j]); ++j)
          if (rec.adcp[j] > 0) r.push_back(dz.dy[j] / rec.adcp[j]);
        if (!r.empty()) {
          std::nth_element(r.begin(), r.begin() + long(r.size() / 2), r.end());
          profiles.push_back({i, j, r[r.size() / 2]});
        }
        i = j;
      }
      if (adcp_outlier > 0 && profiles.size() >= 3) {
        std::vector<double> med;
        for (const auto& p : profiles)
          med.push_back(p.ratio);
        std::nth_element(med.begin(), med.begin() + long(med.size() / 2), med.end());
        const double m = med[med.size() / 2];
        for (const auto& p : profiles)
          if (std::abs(p.ratio - m) > adcp_outlier) {
            dropped.emplace_back(t_rel[p.a], t_rel[p.b - 1]);
            for (std::size_t k = p.a; k < p.b; ++k)
              adcp_ok[k] = std::numeric_limits<double>::quiet_NaN();
          }
      }
    }
    // Inflections: within turn_window of a change of the pitch's sign, deeper than 2 m.
    std::vector<char> turn(n, 0), turn_test(n, 0);
    for (std::size_t i = 1; i < n; ++i) {
      if ((in[i].theta < 0) == (in[i - 1].theta < 0) || depth[i] < 2) continue;
      for (std::size_t k = i; k-- > 0 && t_rel[i] - t_rel[k] <= turn_window;)
        turn[k] = 1;
      for (std::size_t k = i; k < n && t_rel[k] - t_rel[i] <= turn_window; ++k)
        turn[k] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double f = t_rel[i] / T;
      turn_test[i] = turn[i] && depth[i] >= 2 && f >= test_f[0] && f <= test_f[1];
    }

    std::vector<Kind> kinds;
    if (model != "dynamic") kinds.push_back(Kind::steady);
    if (model != "steady") kinds.push_back(Kind::dynamic);
    std::vector<FitResult> results;
    for (Kind k : kinds) {
      Problem pr{&in, &dz.dy, &train, fit, base, k, dyn, last_train};
      results.push_back(calibrate(pr));
    }

    // The dynamic model's fit through the other plant integrator (CVODE, BDF, restarted at every
    // sample like the closed loop's): the same parameters, not refitted.
    bool have_cvode = false;
    FlightTrace cvode_trace;
    double cvode_seconds = 0;
#if AUG_CALIBRATE_WITH_CVODE
    if (model != "steady" && cvode) {
      const auto start = std::chrono::steady_clock::now();
      aug::sim::CvodeOptions co;
      co.rtol = 1e-8;
      co.atol = 1e-10;
      aug::sim::CvodeStepper<4> stepper(co);
      cvode_trace =
          aug::sim::dynamic_flight(in, results.back().vehicle, dyn,
                                   [&](const auto& sys, Eigen::Vector4d& y, double t0, double t1) {
                                     return stepper.integrate(sys, y, t0, t1).ok();
                                   });
      cvode_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      have_cvode = true;
    }
#else
    if (cvode) throw BadOption("--cvode: aug_calibrate was built without SUNDIALS");
#endif
    for (const FitResult& r : results)
      for (double v : r.trace.V)
        if (!std::isfinite(v))
          throw BadInput("the model's speed is not finite: check the parameters");
    std::printf(
        "{\n  \"data\": \"%s\", \"samples\": %zu, \"train_samples\": %zu, "
        "\"test_samples\": %zu,\n",
        data.c_str(), n, n_train, n_test);
    std::printf(
        "  \"dzdt_filter\": \"centred local quadratic least squares, %g s\", "
        "\"pitch_filter\": \"centred local quadratic least squares, %g s\",\n",
        dzdt_window, pitch_window);
    std::printf("  \"adcp_profiles_dropped\": [");
    for (std::size_t k = 0; k < dropped.size(); ++k)
      std::printf("%s[%.1f, %.1f]", k ? ", " : "", dropped[k].first, dropped[k].second);
    std::printf("], \"adcp_outlier\": %g,\n", adcp_outlier);
    std::printf("  \"models\": {\n");
    for (std::size_t m = 0; m < results.size(); ++m) {
      const FitResult& r = results[m];
      std::printf("    \"%s\": {\n      \"parameters\": {",
                  kinds[m] == Kind::steady ? "steady" : "dynamic");
      FlightVehicle v = r.vehicle;
      for (std::size_t k = 0; k < std::size(kParameters); ++k)
        std::printf("%s\"%s\": %.9g", k ? ", " : "", kParameters[k].name, field(v, kParameters[k]));
      std::printf("},\n      \"lm_info\": %d, \"evaluations\": %ld, \"seconds\": %.3f,\n",
                  r.lm_info, r.evaluations, r.seconds);
      print_stats("train_w", stats(r.trace.z_dot, dz.dy, train), true);
      print_stats("test_w", stats(r.trace.z_dot, dz.dy, test), true);
      print_stats("test_w_inflections", stats(r.trace.z_dot, dz.dy, turn_test), true);
      print_stats("train_U", stats(r.trace.V, adcp_ok, train), true);
      print_stats("test_U", stats(r.trace.V, adcp_ok, test), true);
      print_stats("test_U_all_adcp", stats(r.trace.V, rec.adcp, test), false);
      std::printf("    }%s\n", m + 1 < results.size() ? "," : "");
    }
    if (have_cvode) {
      std::printf("  ,\"dynamic_cvode\": {\"seconds\": %.3f,\n", cvode_seconds);
      print_stats("test_w", stats(cvode_trace.z_dot, dz.dy, test), true);
      print_stats("test_w_inflections", stats(cvode_trace.z_dot, dz.dy, turn_test), true);
      print_stats("test_U", stats(cvode_trace.V, adcp_ok, test), false);
      std::printf("  }\n");
    }
    std::printf("  }\n}\n");

    if (!series.empty()) {
      std::ofstream out(series);
      if (!out) throw BadInput("--series " + series + ": cannot be written");
      out << "t,depth,theta,w_meas,U_adcp,adcp_kept,train,test,turn";
      for (Kind k : kinds)
        out << (k == Kind::steady ? ",w_steady,U_steady" : ",w_dynamic,U_dynamic");
      out << "\n";
      out.precision(7);
      for (std::size_t i = 0; i < n; ++i) {
        out << t_rel[i] << ',' << depth[i] << ',' << in[i].theta << ',' << dz.dy[i] << ','
            << rec.adcp[i] << ',' << int(std::isfinite(adcp_ok[i])) << ',' << int(train[i]) << ','
            << int(test[i]) << ',' << int(turn[i]);
        for (const auto& r : results)
          out << ',' << r.trace.z_dot[i] << ',' << r.trace.V[i];
        out << '\n';
      }
      if (!out) throw BadInput("--series " + series + ": write failed");
    }
  } catch (const BadInput& e) {
    std::cerr << "aug_calibrate: " << e.what() << "\n";
    return e.usage ? aug::apps::kExitUsage : 1;
  }
  return 0;
}
