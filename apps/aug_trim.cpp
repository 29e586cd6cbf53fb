// SPDX-License-Identifier: MIT
// aug_trim: steady-glide trim of the glider for a glide angle and speed, printed as JSON.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "aug/core/error_message.hpp"
#include "aug/model/trim.hpp"
#include "aug/version.hpp"
#include "cli_parse.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Steady-glide trim of Graver's sample glider (docs/model.md).\n"
      "Prints one JSON object with theta, alpha, xi [rad], m_em, m_b [kg], r_p1 [m], v1, v3 "
      "[m/s].\n"
      "Exit 0 on success, 1 when no steady glide exists for the input, 2 on usage errors."};
  double glide_angle_deg = 0.0;
  double speed = 0.3;
  app.add_option("--glide-angle", glide_angle_deg,
                 "glide-path angle xi_d [deg], negative dives (|xi_d| > ~6.31 deg)")
      ->required();
  app.add_option("--speed", speed, "glide speed V_d [m/s]")->capture_default_str();
  app.set_version_flag("--version", AUG_VERSION_STRING);
  if (const auto rc = aug::apps::parse_command_line(app, argc, argv)) return *rc;

  const double deg = 3.14159265358979323846 / 180.0;
  const aug::GliderParameters<double> params{};
  const auto trim = aug::compute_trim(params, glide_angle_deg * deg, speed);
  if (!trim.ok()) {
    const aug::Error& e = trim.error();
    const std::string field = e.field;
    if (field == "xi_d") {
      std::cerr << "aug_trim: --glide-angle " << glide_angle_deg << " deg refused: " << e.reason;
      if (e.has_limit)
        std::cerr << "; the shallowest feasible glide angle is " << e.limit / deg << " deg";
      std::cerr << "\n";
    } else if (field == "V_d") {
      std::cerr << "aug_trim: --speed " << speed << " m/s refused: " << e.reason << "\n";
    } else {
      std::cerr << "aug_trim: invalid parameters: " << aug::to_message(e) << "\n";
    }
    return 1;
  }
  const auto& t = trim.value();
  std::printf(
      "{\"theta\": %.17g, \"alpha\": %.17g, \"xi\": %.17g, \"m_em\": %.17g, \"m_b\": %.17g, "
      "\"r_p1\": %.17g, \"v1\": %.17g, \"v3\": %.17g}\n",
      t.theta, t.alpha, t.xi, t.m_em, t.m_b, t.r_p1, t.v1, t.v3);
  return 0;
}
