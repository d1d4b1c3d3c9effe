// 4-lane SLEEF kernels (vector_math_avx.hpp). This file alone is compiled
// with -mavx (cmake: TERRAMOB_VECTOR_MATH on x86-64); it includes no C++
// library header, so no inline function compiled here for AVX can be
// picked by the linker for code that runs on a processor without it.
#if defined(TERRAMOB_HAVE_SLEEF) && defined(__AVX__)
#include "numerics/vector_math_avx.hpp"

#include <sleef.h>

namespace terramob {
namespace avx {

// SLEEF's d4 entry points dispatch at run time among its AVX, FMA4 and AVX2 kernels.
void SinCos4(const double* x, double* s, double* c, int blocks) {
  for (int b = 0; b < 4 * blocks; b += 4) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u10(_mm256_loadu_pd(x + b));
    _mm256_storeu_pd(s + b, r.x);
    _mm256_storeu_pd(c + b, r.y);
  }
}

void Pow4(const double* x, double y, double* out, int blocks) {
  const __m256d y4 = _mm256_set1_pd(y);
  for (int b = 0; b < 4 * blocks; b += 4) {
    const __m256d log_x = Sleef_logd4_u10(_mm256_loadu_pd(x + b));
    _mm256_storeu_pd(out + b, Sleef_expd4_u10(_mm256_mul_pd(y4, log_x)));
  }
}

void Exp4(const double* x, double* out, int blocks) {
  for (int b = 0; b < 4 * blocks; b += 4) {
    _mm256_storeu_pd(out + b, Sleef_expd4_u10(_mm256_loadu_pd(x + b)));
  }
}

void Acos4(const double* x, double* out, int blocks) {
  for (int b = 0; b < 4 * blocks; b += 4) {
    _mm256_storeu_pd(out + b, Sleef_acosd4_u10(_mm256_loadu_pd(x + b)));
  }
}

// The operations of the scalar expression, each exact to IEEE rounding
// (no contraction into fused multiply-adds: this file is not compiled for
// FMA): |x| and -v and copysign by the sign bit, then / k, exp, 1 - e,
// a + y b, the product.
inline __m256d Saturate(__m256d x, __m256d y, const Saturation& law) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d magnitude = _mm256_andnot_pd(sign, x);
  const __m256d e =
      Sleef_expd4_u10(_mm256_xor_pd(sign, _mm256_div_pd(magnitude, _mm256_set1_pd(law.k))));
  const __m256d strength =
      _mm256_add_pd(_mm256_set1_pd(law.a), _mm256_mul_pd(y, _mm256_set1_pd(law.b)));
  const __m256d value = _mm256_mul_pd(strength, _mm256_sub_pd(_mm256_set1_pd(1.0), e));
  return _mm256_or_pd(_mm256_andnot_pd(sign, value), _mm256_and_pd(sign, x));
}

void Saturation4(const double* x, const double* y, const Saturation& law, double* out, int blocks) {
  for (int i = 0; i < 4 * blocks; i += 4) {
    _mm256_storeu_pd(out + i, Saturate(_mm256_loadu_pd(x + i), _mm256_loadu_pd(y + i), law));
  }
}

// w S_second + (1 - w) S_first, as (w * second) + ((1 - w) * first).
void SaturationMix4(const double* x, const double* y, const Saturation& first,
                    const Saturation& second, double w, double* out, int blocks) {
  const __m256d w4 = _mm256_set1_pd(w), rest = _mm256_set1_pd(1.0 - w);
  for (int i = 0; i < 4 * blocks; i += 4) {
    const __m256d xv = _mm256_loadu_pd(x + i), yv = _mm256_loadu_pd(y + i);
    const __m256d s1 = Saturate(xv, yv, first), s2 = Saturate(xv, yv, second);
    _mm256_storeu_pd(out + i, _mm256_add_pd(_mm256_mul_pd(w4, s2), _mm256_mul_pd(rest, s1)));
  }
}

}  // namespace avx
}  // namespace terramob
#endif
