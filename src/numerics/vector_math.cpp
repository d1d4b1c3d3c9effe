#include "terramob/numerics/vector_math.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#if defined(TERRAMOB_HAVE_SLEEF) && defined(__x86_64__)
#define TERRAMOB_VECTOR_MATH_X86 1
#include <sleef.h>

#include "numerics/vector_math_avx.hpp"
#endif

namespace terramob {
namespace {

#if TERRAMOB_VECTOR_MATH_X86
// 2-lane kernels: SLEEF's d2 entry points, which dispatch among its SSE2,
// SSE4.1 and AVX2-128 kernels.
// Each kernel takes `blocks` blocks of its lanes (vector_math_avx.hpp).
void SinCos2(const double* x, double* s, double* c, int blocks) {
  for (int b = 0; b < 2 * blocks; b += 2) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_loadu_pd(x + b));
    _mm_storeu_pd(s + b, r.x);
    _mm_storeu_pd(c + b, r.y);
  }
}
void Pow2(const double* x, double y, double* out, int blocks) {
  for (int b = 0; b < 2 * blocks; b += 2) {
    const __m128d log_x = Sleef_logd2_u10(_mm_loadu_pd(x + b));
    _mm_storeu_pd(out + b, Sleef_expd2_u10(_mm_mul_pd(_mm_set1_pd(y), log_x)));
  }
}
void Exp2(const double* x, double* out, int blocks) {
  for (int b = 0; b < 2 * blocks; b += 2) {
    _mm_storeu_pd(out + b, Sleef_expd2_u10(_mm_loadu_pd(x + b)));
  }
}
void Acos2(const double* x, double* out, int blocks) {
  for (int b = 0; b < 2 * blocks; b += 2) {
    _mm_storeu_pd(out + b, Sleef_acosd2_u10(_mm_loadu_pd(x + b)));
  }
}
// As avx::Saturate (vector_math_avx.cpp), 2 lanes.
inline __m128d Saturate(__m128d x, __m128d y, const Saturation& law) {
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d magnitude = _mm_andnot_pd(sign, x);
  const __m128d e = Sleef_expd2_u10(_mm_xor_pd(sign, _mm_div_pd(magnitude, _mm_set1_pd(law.k))));
  const __m128d strength = _mm_add_pd(_mm_set1_pd(law.a), _mm_mul_pd(y, _mm_set1_pd(law.b)));
  const __m128d value = _mm_mul_pd(strength, _mm_sub_pd(_mm_set1_pd(1.0), e));
  return _mm_or_pd(_mm_andnot_pd(sign, value), _mm_and_pd(sign, x));
}
void Saturation2(const double* x, const double* y, const Saturation& law, double* out, int blocks) {
  for (int i = 0; i < 2 * blocks; i += 2) {
    _mm_storeu_pd(out + i, Saturate(_mm_loadu_pd(x + i), _mm_loadu_pd(y + i), law));
  }
}
void SaturationMix2(const double* x, const double* y, const Saturation& first,
                    const Saturation& second, double w, double* out, int blocks) {
  const __m128d w2 = _mm_set1_pd(w), rest = _mm_set1_pd(1.0 - w);
  for (int i = 0; i < 2 * blocks; i += 2) {
    const __m128d xv = _mm_loadu_pd(x + i), yv = _mm_loadu_pd(y + i);
    const __m128d s1 = Saturate(xv, yv, first), s2 = Saturate(xv, yv, second);
    _mm_storeu_pd(out + i, _mm_add_pd(_mm_mul_pd(w2, s2), _mm_mul_pd(rest, s1)));
  }
}

struct Kernels {
  std::size_t lanes;
  void (*sincos)(const double*, double*, double*, int);
  void (*pow)(const double*, double, double*, int);
  void (*exp)(const double*, double*, int);
  void (*acos)(const double*, double*, int);
  void (*saturation)(const double*, const double*, const Saturation&, double*, int);
  void (*saturation_mix)(const double*, const double*, const Saturation&, const Saturation&, double,
                         double*, int);
};

// True when TERRAMOB_VECTOR_LANES asks for the 2-lane kernels ("2"), so
// that the SSE2 path every x86-64 runs can be tested on a processor with
// AVX (tests/CMakeLists.txt, vector_math_two_lanes); read once.
bool TwoLanesRequested() {
  const char* text = std::getenv("TERRAMOB_VECTOR_LANES");
  return text != nullptr && std::strcmp(text, "2") == 0;
}

const Kernels& Active() {
  static const Kernels kernels = [] {
#ifdef TERRAMOB_HAVE_AVX_KERNELS
    __builtin_cpu_init();
    if (!TwoLanesRequested() && __builtin_cpu_supports("avx")) {
      return Kernels{4,          avx::SinCos4,     avx::Pow4,          avx::Exp4,
                     avx::Acos4, avx::Saturation4, avx::SaturationMix4};
    }
#endif
    return Kernels{2, SinCos2, Pow2, Exp2, Acos2, Saturation2, SaturationMix2};
  }();
  return kernels;
}

constexpr std::size_t kMaxLanes = 4;

// Applies a kernel of `lanes` values to n values: the whole blocks in one
// call, in place, then the tail through a block padded with `pad` (a
// harmless argument). block(in, first value, blocks, tail).
template <typename Block>
void ForBlocks(std::size_t n, std::size_t lanes, double pad, const double* x, Block block) {
  const std::size_t whole = n / lanes, q = whole * lanes;
  if (whole > 0) block(x, 0, static_cast<int>(whole), false);
  if (q == n) return;
  double padded[kMaxLanes];
  std::fill(padded, padded + kMaxLanes, pad);
  std::copy(x + q, x + n, padded);
  block(padded, q, 1, true);
}

// out[q] = f(x[q]) by a kernel of one argument (exp, acos) of `lanes`
// lanes, the tail padded with 0 (a harmless argument of each).
void ApplyUnary(std::size_t lanes, void (*kernel)(const double*, double*, int), const double* x,
                double* out, std::size_t n) {
  ForBlocks(n, lanes, 0.0, x, [&](const double* in, std::size_t q, int blocks, bool tail) {
    if (!tail) return kernel(in, out + q, blocks);
    double r[kMaxLanes];
    kernel(in, r, 1);
    std::copy(r, r + (n - q), out + q);
  });
}
#endif

#if !TERRAMOB_VECTOR_MATH_X86
[[noreturn]] void Unavailable() {
  throw std::logic_error("vector math called in a build without it (VectorMathAvailable)");
}
#endif

}  // namespace

bool VectorMathAvailable() {
#if TERRAMOB_VECTOR_MATH_X86
  return true;
#else
  return false;
#endif
}

int VectorMathLanes() {
#if TERRAMOB_VECTOR_MATH_X86
  return static_cast<int>(Active().lanes);
#else
  return 0;
#endif
}

void VectorSinCos(const double* x, double* sin_out, double* cos_out, std::size_t n) {
#if TERRAMOB_VECTOR_MATH_X86
  const Kernels& k = Active();
  ForBlocks(n, k.lanes, 0.0, x, [&](const double* in, std::size_t q, int blocks, bool tail) {
    if (!tail) return k.sincos(in, sin_out + q, cos_out + q, blocks);
    double s[kMaxLanes], c[kMaxLanes];
    k.sincos(in, s, c, 1);
    std::copy(s, s + (n - q), sin_out + q);
    std::copy(c, c + (n - q), cos_out + q);
  });
#else
  (void)x, (void)sin_out, (void)cos_out, (void)n;
  Unavailable();
#endif
}

void VectorPow(const double* x, double y, double* out, std::size_t n) {
#if TERRAMOB_VECTOR_MATH_X86
  const Kernels& k = Active();
  ForBlocks(n, k.lanes, 1.0, x, [&](const double* in, std::size_t q, int blocks, bool tail) {
    if (!tail) return k.pow(in, y, out + q, blocks);
    double r[kMaxLanes];
    k.pow(in, y, r, 1);
    std::copy(r, r + (n - q), out + q);
  });
#else
  (void)x, (void)y, (void)out, (void)n;
  Unavailable();
#endif
}

void VectorExp(const double* x, double* out, std::size_t n) {
#if TERRAMOB_VECTOR_MATH_X86
  const Kernels& k = Active();
  ApplyUnary(k.lanes, k.exp, x, out, n);
#else
  (void)x, (void)out, (void)n;
  Unavailable();
#endif
}

void VectorAcos(const double* x, double* out, std::size_t n) {
#if TERRAMOB_VECTOR_MATH_X86
  const Kernels& k = Active();
  ApplyUnary(k.lanes, k.acos, x, out, n);
#else
  (void)x, (void)out, (void)n;
  Unavailable();
#endif
}

#if TERRAMOB_VECTOR_MATH_X86
namespace {

// Runs kernel(x, y, out, blocks) of `lanes` lanes over n values: the whole
// blocks in place, then the tail through blocks padded with 0 (S(0, 0) = 0).
template <typename Kernel>
void ForPairBlocks(std::size_t lanes, const double* x, const double* y, double* out, std::size_t n,
                   Kernel kernel) {
  const std::size_t whole = n / lanes, q = whole * lanes;
  if (whole > 0) kernel(x, y, out, static_cast<int>(whole));
  if (q == n) return;
  double xp[kMaxLanes] = {}, yp[kMaxLanes] = {}, r[kMaxLanes];
  std::copy(x + q, x + n, xp);
  std::copy(y + q, y + n, yp);
  kernel(xp, yp, r, 1);
  std::copy(r, r + (n - q), out + q);
}

}  // namespace
#endif

void VectorSaturation(const double* x, const double* y, const Saturation& law, double* out,
                      std::size_t n) {
#if TERRAMOB_VECTOR_MATH_X86
  const Kernels& k = Active();
  ForPairBlocks(k.lanes, x, y, out, n,
                [&](const double* xs, const double* ys, double* o, int blocks) {
                  k.saturation(xs, ys, law, o, blocks);
                });
#else
  (void)x, (void)y, (void)law, (void)out, (void)n;
  Unavailable();
#endif
}

void VectorSaturationMix(const double* x, const double* y, const Saturation& first,
                         const Saturation& second, double w, double* out, std::size_t n) {
#if TERRAMOB_VECTOR_MATH_X86
  const Kernels& k = Active();
  ForPairBlocks(k.lanes, x, y, out, n,
                [&](const double* xs, const double* ys, double* o, int blocks) {
                  k.saturation_mix(xs, ys, first, second, w, o, blocks);
                });
#else
  (void)x, (void)y, (void)first, (void)second, (void)w, (void)out, (void)n;
  Unavailable();
#endif
}

}  // namespace terramob
