// SPDX-License-Identifier: MIT
// A downstream project using the installed package: compute a trim and check it is steady.
#include <aug/aug.hpp>
#include <cstdio>
#ifdef AUG_CONSUMER_WITH_C_API
#include <aug/aug_c.h>
#endif

int main() {
  const aug::GliderParameters<double> params;
  const auto trim = aug::compute_trim(params, -0.436332, 0.3);
  if (!trim.ok()) return 1;
  const aug::GliderModel<double> model(params);
  const auto dx = model.derivative(0.0, trim.value().state(), aug::GliderInput<double>::Zero());
  const double residual = dx.head<aug::state::dynamic_size>().cwiseAbs().maxCoeff();
  std::printf("aug %s: trim residual %g\n", AUG_VERSION_STRING, residual);
  // The controllers come with the package too.
  auto controller = aug::control::CascadeController<double>::create(
      aug::control::designed_cascade<double>(aug::control::Algorithm::generalized));
  if (!controller.ok()) return 1;
#ifdef AUG_CONSUMER_WITH_C_API
  float x[AUG_STATE_SIZE];
  aug_error err;
  if (aug_trim_f(-0.436332f, 0.3f, x, &err) != AUG_OK) return 1;
  std::printf("aug_c: trim theta %g\n", double(x[0]));
#endif
  return residual < 1e-10 ? 0 : 1;
}
