#pragma once
/// The 4-lane (AVX) kernels of vector_math.cpp, compiled with -mavx in
/// vector_math_avx.cpp alone and called only on a processor with AVX.
/// Plain functions of double arrays: no inline code shared with the rest of
/// the library is compiled for AVX.

#include "terramob/numerics/vector_math.hpp"  // Saturation: an aggregate, no inline code

namespace terramob {
namespace avx {

/// `blocks` blocks of four values each: s, c = sin, cos of x[0 .. 4 blocks);
/// out = exp(y log x) / exp(x) / acos(x). One call serves a whole segment
/// of points.
void SinCos4(const double* x, double* s, double* c, int blocks);
void Pow4(const double* x, double y, double* out, int blocks);
void Exp4(const double* x, double* out, int blocks);
void Acos4(const double* x, double* out, int blocks);
/// out = S(x, y) and w S_second + (1 - w) S_first (VectorSaturation, VectorSaturationMix).
void Saturation4(const double* x, const double* y, const Saturation& law, double* out, int blocks);
void SaturationMix4(const double* x, const double* y, const Saturation& first,
                    const Saturation& second, double w, double* out, int blocks);

}  // namespace avx
}  // namespace terramob
