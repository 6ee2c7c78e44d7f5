#include "rl/fast_tanh.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#if defined(__SSE2__)

namespace {

inline __m128d TanhPacket(__m128d x) {
  const __m128d sign_bit = _mm_set1_pd(-0.0);
  const __m128d one = _mm_set1_pd(1.0);
  // maxpd returns its second operand when either is NaN: NaN stays NaN
  const __m128d y =
      _mm_max_pd(_mm_set1_pd(kMinY), _mm_mul_pd(_mm_set1_pd(-2.0), _mm_andnot_pd(sign_bit, x)));
  const __m128d magic = _mm_set1_pd(kRoundMagic);
  const __m128d rounded = _mm_add_pd(_mm_mul_pd(y, _mm_set1_pd(kLog2e)), magic);
  const __m128d k = _mm_sub_pd(rounded, magic);
  __m128d r = _mm_sub_pd(y, _mm_mul_pd(k, _mm_set1_pd(kLn2Hi)));
  r = _mm_sub_pd(r, _mm_mul_pd(k, _mm_set1_pd(kLn2Lo)));
  const __m128d r2 = _mm_mul_pd(r, r);
  __m128d p = _mm_add_pd(_mm_mul_pd(_mm_set1_pd(kP0), r2), _mm_set1_pd(kP1));
  p = _mm_mul_pd(_mm_add_pd(_mm_mul_pd(p, r2), _mm_set1_pd(kP2)), r);
  __m128d q = _mm_add_pd(_mm_mul_pd(_mm_set1_pd(kQ0), r2), _mm_set1_pd(kQ1));
  q = _mm_add_pd(_mm_mul_pd(q, r2), _mm_set1_pd(kQ2));
  q = _mm_add_pd(_mm_mul_pd(q, r2), _mm_set1_pd(kQ3));
  // s = 2^k: `rounded` is magic + k exactly, so its bits minus magic's are k
  const __m128i k_int = _mm_sub_epi64(_mm_castpd_si128(rounded), _mm_castpd_si128(magic));
  const __m128d s =
      _mm_castsi128_pd(_mm_slli_epi64(_mm_add_epi64(k_int, _mm_set1_epi64x(1023)), 52));
  const __m128d one_minus_s = _mm_sub_pd(one, s), one_plus_s = _mm_add_pd(one, s);
  const __m128d num = _mm_sub_pd(_mm_mul_pd(q, one_minus_s), _mm_mul_pd(p, one_plus_s));
  const __m128d den = _mm_sub_pd(_mm_mul_pd(q, one_plus_s), _mm_mul_pd(p, one_minus_s));
  return _mm_or_pd(_mm_div_pd(num, den), _mm_and_pd(x, sign_bit));
}

}  // namespace

void TanhInPlace(double* data, std::ptrdiff_t n) {
  std::ptrdiff_t i = 0;
  for (; i + 2 <= n; i += 2) _mm_storeu_pd(data + i, TanhPacket(_mm_loadu_pd(data + i)));
  if (i < n) data[i] = TanhScalar(data[i]);
}

#else

void TanhInPlace(double* data, std::ptrdiff_t n) {
  for (std::ptrdiff_t i = 0; i < n; ++i) data[i] = TanhScalar(data[i]);
}

#endif

}  // namespace sb::rl
