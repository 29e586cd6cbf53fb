// A downstream project using the installed package: compute a trim and check it is steady.
#include <aug/aug.hpp>
#include <cstdio>

int main() {
  const aug::GliderParameters<double> params;
  const auto trim = aug::compute_trim(params, -0.436332, 0.3);
  if (!trim.ok()) return 1;
  const aug::GliderModel<double> model(params);
  const auto dx = model.derivative(0.0, trim.value().state(), aug::GliderInput<double>::Zero());
  const double residual = dx.head<aug::state::dynamic_size>().cwiseAbs().maxCoeff();
  std::printf("aug %s: trim residual %g\n", AUG_VERSION_STRING, residual);
  return residual < 1e-10 ? 0 : 1;
}
