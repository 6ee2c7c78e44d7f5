#include "rl/fast_tanh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace sb::rl {

namespace {

// Cephes' exp: ln 2 in two parts (exact product with k), then the Pade coefficients
constexpr double kLog2e = 1.4426950408889634073599;
constexpr double kLn2Hi = 0.693145751953125;
constexpr double kLn2Lo = 1.42860682030941723212e-6;
constexpr double kP0 = 1.26177193074810590878e-4, kP1 = 3.02994407707441961300e-2,
                 kP2 = 9.99999999999999999910e-1;
constexpr double kQ0 = 3.00198505138664455042e-6, kQ1 = 2.52448340349684104192e-3,
                 kQ2 = 2.27265548208155028766e-1, kQ3 = 2.00000000000000000009e0;
constexpr double kMinY = -44.0;  // -2 |x| below this: tanh rounds to +-1
// 1.5 * 2^52: adding it rounds to an integer (to nearest even)
constexpr double kRoundMagic = 6755399441055744.0;

}  // namespace

double TanhScalar(double x) {
  if (std::isnan(x)) return x;
  const double y = std::max(kMinY, -2.0 * std::fabs(x));
  // the SIMD path's rounding, operation for operation (also its +0 for k = 0)
  const double k = (y * kLog2e + kRoundMagic) - kRoundMagic;
  double r = y - k * kLn2Hi;
  r = r - k * kLn2Lo;
  const double r2 = r * r;
  const double p = ((kP0 * r2 + kP1) * r2 + kP2) * r;
  const double q = ((kQ0 * r2 + kQ1) * r2 + kQ2) * r2 + kQ3;
  const double s = std::ldexp(1.0, static_cast<int>(k));
  const double one_minus_s = 1.0 - s, one_plus_s = 1.0 + s;
  const double t = (q * one_minus_s - p * one_plus_s) / (q * one_plus_s - p * one_minus_s);
  return std::copysign(t, x);
}

// the Vec8 helpers are always inlined, so no Vec8 crosses a call boundary whose ABI could differ
#pragma GCC diagnostic ignored "-Wpsabi"

namespace {

// 8 doubles, lowered lane by lane to each target's registers (as rl/small_gemm.cc)
typedef double Vec8 __attribute__((vector_size(64)));
typedef long long Vec8i __attribute__((vector_size(64)));

inline __attribute__((always_inline)) Vec8 TanhPacket(Vec8 x) {
  const Vec8i sign_bit = Vec8i{} + std::numeric_limits<long long>::min();  // -0.0's bits
  const Vec8 ax = (Vec8)((Vec8i)x & ~sign_bit);
  const Vec8 y0 = -2.0 * ax;
  const Vec8 min_y = Vec8{} + kMinY;
  // kMinY where it is larger, else y0: NaN stays NaN, as the scalar path's max
  const Vec8 y = min_y > y0 ? min_y : y0;
  const Vec8 magic = Vec8{} + kRoundMagic;
  const Vec8 rounded = y * kLog2e + magic;
  const Vec8 k = rounded - magic;
  Vec8 r = y - k * kLn2Hi;
  r = r - k * kLn2Lo;
  const Vec8 r2 = r * r;
  const Vec8 p = ((kP0 * r2 + kP1) * r2 + kP2) * r;
  const Vec8 q = ((kQ0 * r2 + kQ1) * r2 + kQ2) * r2 + kQ3;
  // s = 2^k: `rounded` is magic + k exactly, so its bits minus magic's are k
  const Vec8i k_int = (Vec8i)rounded - (Vec8i)magic;
  const Vec8 s = (Vec8)((k_int + 1023) << 52);
  const Vec8 one_minus_s = 1.0 - s, one_plus_s = 1.0 + s;
  const Vec8 num = q * one_minus_s - p * one_plus_s;
  const Vec8 den = q * one_plus_s - p * one_minus_s;
  return (Vec8)((Vec8i)(num / den) | ((Vec8i)x & sign_bit));
}

inline __attribute__((always_inline)) void TanhBody(double* data, std::ptrdiff_t n) {
  std::ptrdiff_t i = 0;
  for (; i + 8 <= n; i += 8) {
    Vec8 v;
    std::memcpy(&v, data + i, sizeof(v));
    v = TanhPacket(v);
    std::memcpy(data + i, &v, sizeof(v));
  }
  for (; i < n; ++i) data[i] = TanhScalar(data[i]);
}

void TanhBaseline(double* data, std::ptrdiff_t n) { TanhBody(data, n); }
#if defined(__x86_64__)
__attribute__((target("avx2"))) void TanhAvx2(double* data, std::ptrdiff_t n) { TanhBody(data, n); }
__attribute__((target("avx512f"))) void TanhAvx512(double* data, std::ptrdiff_t n) {
  TanhBody(data, n);
}
#endif

void Dispatch(SimdLevel level, double* data, std::ptrdiff_t n) {
  switch (level) {
#if defined(__x86_64__)
    case SimdLevel::kAvx512:
      TanhAvx512(data, n);
      return;
    case SimdLevel::kAvx2:
      TanhAvx2(data, n);
      return;
#endif
    default:
      TanhBaseline(data, n);
      return;
  }
}

}  // namespace

void TanhInPlaceAt(SimdLevel level, double* data, std::ptrdiff_t n) {
  RequireSimdLevel(level);
  Dispatch(level, data, n);
}

void TanhInPlace(double* data, std::ptrdiff_t n) { Dispatch(ActiveSimdLevel(), data, n); }

}  // namespace sb::rl
