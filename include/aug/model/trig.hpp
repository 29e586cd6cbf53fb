#pragma once
// sin/cos and atan2 of the model's per-sample path (GliderModel::flow), in double without libm:
// every evaluation of the plant needs one sincos(theta) and one atan2 (the angle of attack), and
// glibc's spend ~110 instructions each (half of an RK4 stage's cost; docs/benchmarks.md). These
// are the Cephes kernels (S. L. Moshier, "Methods and Programs for Mathematical Functions",
// 1989: sin.c, atan.c; coefficients as published), written with + - * / only, so they give the
// same bits on every IEEE-754 platform and libc: within 2 ulp of the correctly rounded values
// (tests/model/test_trig.cpp measures it). Outside the range where the reduction is exact
// (|x| > 1e5, non-finite, atan2 with x <= 0) and for float they defer to <cmath>.

#include <cmath>
#include <type_traits>

namespace aug::detail {

/// sin(x) and cos(x) in one reduction.
template <class Scalar>
void sincos(Scalar x, Scalar& s, Scalar& c) noexcept {
  if constexpr (!std::is_same_v<Scalar, double>) {
    s = std::sin(x);
    c = std::cos(x);
  } else {
    if (x == 0) {  // +-0: sin keeps the sign
      s = x;
      c = 1.0;
      return;
    }
    const double ax = x < 0 ? -x : x;
    if (!(ax <= 1e5)) {  // large or not finite: the 3-part pi/4 below would lose bits
      s = std::sin(x);
      c = std::cos(x);
      return;
    }
    // Octant j of |x| (even, so the remainder is within [-pi/4, pi/4]); pi/4 in three parts.
    long j = static_cast<long>(ax * 1.27323954473516268615);  // 4 / pi
    double y = static_cast<double>(j);
    if (j & 1) {
      ++j;
      y += 1.0;
    }
    j &= 7;
    double sign_s = x < 0 ? -1.0 : 1.0, sign_c = 1.0;
    if (j > 3) {
      sign_s = -sign_s;
      sign_c = -sign_c;
      j -= 4;
    }
    if (j > 1) sign_c = -sign_c;
    const double z = ((ax - y * 7.85398125648498535156e-1) - y * 3.77489470793079817668e-8) -
                     y * 2.69515142907905952645e-15;
    const double zz = z * z;
    const double ps = ((((1.58962301576546568060e-10 * zz - 2.50507477628578072866e-8) * zz +
                         2.75573136213857245213e-6) *
                            zz -
                        1.98412698295895385996e-4) *
                           zz +
                       8.33333333332211858878e-3) *
                          zz -
                      1.66666666666666307295e-1;
    const double pc = ((((-1.13585365213876817300e-11 * zz + 2.08757008419747316778e-9) * zz -
                         2.75573141792967388112e-7) *
                            zz +
                        2.48015872888517045348e-5) *
                           zz -
                       1.38888888888730564116e-3) *
                          zz +
                      4.16666666666665929218e-2;
    const double sin_z = z + z * zz * ps;
    const double cos_z = 1.0 - 0.5 * zz + zz * zz * pc;
    const bool swap = j == 1 || j == 2;
    s = sign_s * (swap ? cos_z : sin_z);
    c = sign_c * (swap ? sin_z : cos_z);
  }
}

/// atan2(y, x); the kernel for x > 0 (the glider's forward flow), <cmath> otherwise.
template <class Scalar>
Scalar atan2(Scalar y, Scalar x) noexcept {
  if constexpr (!std::is_same_v<Scalar, double>) {
    return std::atan2(y, x);
  } else {
    const double t = y / x;
    if (!(x > 0) || !(t == t) || t - t != 0.0) return std::atan2(y, x);  // x <= 0, NaN, inf
    const double at = t < 0 ? -t : t;
    // Reduce to |u| <= 0.66: atan(t) = pi/2 + atan(-1/t) beyond tan(3 pi/8), pi/4 +
    // atan((t-1)/(t+1)) above 0.66; pi/2 and pi/4 carry their low bits (MOREBITS) separately.
    double base = 0, low = 0, u = at;
    if (at > 2.41421356237309504880) {
      base = 1.57079632679489661923;
      low = 6.123233995736765886130e-17;
      u = -1.0 / at;
    } else if (at > 0.66) {
      base = 7.85398163397448309616e-1;
      low = 0.5 * 6.123233995736765886130e-17;
      u = (at - 1.0) / (at + 1.0);
    }
    const double z = u * u;
    const double p = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z -
                       7.500855792314704667340e1) *
                          z -
                      1.228866684490136173410e2) *
                         z -
                     6.485021904942025371773e1;
    const double q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z +
                       4.328810604912902668951e2) *
                          z +
                      4.853903996359136964868e2) *
                         z +
                     1.945506571482613964425e2;
    const double r = base + ((u * (z * p / q) + u) + low);
    return t < 0 ? -r : r;
  }
}

}  // namespace aug::detail
