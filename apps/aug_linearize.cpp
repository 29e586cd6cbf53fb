// SPDX-License-Identifier: MIT
// aug_linearize: eigenvalues of the glider linearised at a steady glide: the mass-locked glider
// and the zero dynamics of the paper's pitch law (theta held by the mass acceleration).
#include <Eigen/Eigenvalues>
#include <cstdio>
#include <iostream>
#include <string>

#include "aug/core/error_message.hpp"
#include "aug/model/linearize.hpp"
#include "aug/version.hpp"
#include "cli_parse.hpp"

namespace {
void print_eigenvalues(const char* name, const Eigen::Matrix4d& J, const char* states, bool last) {
  const Eigen::Vector4cd ev = J.eigenvalues();
  double max_re = -1e300;
  std::printf("  \"%s\": {\"states\": \"%s\", \"eigenvalues\": [", name, states);
  for (int i = 0; i < 4; ++i) {
    std::printf("%s{\"re\": %.10g, \"im\": %.10g}", i ? ", " : "", ev[i].real(), ev[i].imag());
    max_re = std::max(max_re, ev[i].real());
  }
  std::printf("], \"max_real_part\": %.10g, \"stable\": %s}%s\n", max_re,
              max_re < 0 ? "true" : "false", last ? "" : ",");
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Eigenvalues [1/s] of the glider linearised at the steady glide (xi_d, V_d), as JSON:\n"
      "  locked_mass:   w1 = 0, mass fixed; states theta, omega2, v1, v3\n"
      "  zero_dynamics: the paper's pitch law holding theta (w1 = f1/g1); states v1, v3, r_p1,\n"
      "                 r_p1_dot. A positive real part means the law is non-minimum phase there.\n"
      "Exit 0 on success, 1 when no steady glide exists, 2 on usage errors."};
  double glide_angle_deg = 0.0;
  double speed = 0.3;
  app.add_option("--glide-angle", glide_angle_deg, "glide-path angle xi_d [deg], negative dives")
      ->required();
  app.add_option("--speed", speed, "glide speed V_d [m/s]")->capture_default_str();
  app.set_version_flag("--version", AUG_VERSION_STRING);
  if (const auto rc = aug::apps::parse_command_line(app, argc, argv)) return *rc;

  const double deg = 3.14159265358979323846 / 180.0;
  const aug::GliderModel<double> model;
  const auto trim = aug::compute_trim(model.parameters(), glide_angle_deg * deg, speed);
  if (!trim.ok()) {
    const aug::Error& e = trim.error();
    const std::string field = e.field;
    std::cerr << "aug_linearize: no steady glide: ";
    if (field == "V_d")
      std::cerr << "--speed " << speed << " m/s refused: " << e.reason << "\n";
    else if (field == "xi_d")
      std::cerr << "--glide-angle " << glide_angle_deg << " deg refused: " << e.reason << "\n";
    else
      std::cerr << aug::to_message(e) << "\n";
    return 1;
  }
  const auto x = trim.value().state();
  const Eigen::Matrix4d locked = aug::locked_mass_jacobian(model, x);
  const Eigen::Matrix4d zero = aug::pitch_zero_dynamics_jacobian(model, x);
  if (!locked.allFinite() || !zero.allFinite() || !locked.eigenvalues().allFinite() ||
      !zero.eigenvalues().allFinite()) {
    std::cerr << "aug_linearize: the linearisation at --glide-angle " << glide_angle_deg
              << " deg, --speed " << speed << " m/s is not finite\n";
    return 1;
  }
  std::printf("{\n  \"glide_angle_deg\": %.10g, \"speed\": %.10g,\n", glide_angle_deg, speed);
  print_eigenvalues("locked_mass", locked, "theta,omega2,v1,v3", false);
  print_eigenvalues("zero_dynamics", zero, "v1,v3,r_p1,r_p1_dot", true);
  std::printf("}\n");
  return 0;
}
