#pragma once
/// Elementary functions of many arguments at once (MODEL.md W8, "Vector
/// evaluation"): SLEEF's 1-ulp vector functions (Shibata and Petrogalli
/// 2020, "SLEEF: A Portable Vectorized Library of C Standard Mathematical
/// Functions", IEEE TPDS 31(6)), 4 lanes where the processor has AVX and 2
/// lanes (SSE2, every x86-64) elsewhere, chosen at run time; SLEEF in turn
/// picks its AVX2/FMA kernels when the processor has them. No -ffast-math:
/// NaN and infinity propagate as in the C library.
///
/// The functions are chosen by measurement (docs/PERFORMANCE.md): SLEEF's
/// sincos and exp take a sixth and a third of the time of glibc's.
///
/// Every function takes n values (any n; the tail is padded internally) and
/// writes n results; an output array is either an input array itself (in
/// place) or does not overlap it. Results
/// agree with the C library's to 1 ulp (SLEEF's bound; glibc's functions
/// are correctly rounded or within 1 ulp), not bit for bit. Without
/// VectorMathAvailable() the functions must not be called.

#include <cstddef>

namespace terramob {

/// True when the library was built with SLEEF (CMake TERRAMOB_VECTOR_MATH)
/// on a processor SLEEF serves (x86-64).
bool VectorMathAvailable();

/// Lanes of the kernels chosen on this processor: 4 (AVX), 2 (SSE2), 0 without
/// SLEEF. The environment variable TERRAMOB_VECTOR_LANES=2, read at the first
/// call, selects the 2-lane kernels on a processor with AVX too (to test or
/// compare the path other processors run); any other value is ignored.
int VectorMathLanes();

/// sin_out[q] = sin(x[q]), cos_out[q] = cos(x[q]) [rad].
void VectorSinCos(const double* x, double* sin_out, double* cos_out, std::size_t n);

/// out[q] = x[q]^y for one exponent y and x[q] > 0, as exp(y log x) with
/// SLEEF's 1-ulp log and exp (SLEEF's own pow is no faster than the C
/// library's): relative error at most about (|y log x| + 2) 2^-52, i.e.
/// below 3e-15 for |y log x| <= 12 (sinkages of 0.5 mm and more at n <= 1.6).
void VectorPow(const double* x, double y, double* out, std::size_t n);

/// out[q] = exp(x[q]).
void VectorExp(const double* x, double* out, std::size_t n);

/// out[q] = acos(x[q]) [rad], x[q] in [-1, 1] (NaN outside, as the C
/// library's).
void VectorAcos(const double* x, double* out, std::size_t n);

/// The exponential saturation of a shear law (MODEL.md T3),
/// S(x, y) = copysign((a + b y) (1 - exp(-(|x| / k))), x): x the shear
/// displacement, y the normal stress, a + b y the strength, k > 0 the shear
/// modulus. A plain aggregate, without default member values, so that it
/// has no constructor code: the file compiled for AVX includes it.
struct Saturation {
  double a;  ///< strength at y = 0 (cohesion)
  double b;  ///< strength per unit y (tan of the friction angle)
  double k;  ///< modulus, same unit as x
};

/// out[q] = S(x[q], y[q]), in one pass over the values with the operations
/// of that expression in its order and VectorExp's exp: the same values,
/// bit for bit, as the expression computed value by value with VectorExp.
void VectorSaturation(const double* x, const double* y, const Saturation& law, double* out,
                      std::size_t n);

/// out[q] = w S_second(x[q], y[q]) + (1 - w) S_first(x[q], y[q]) (two laws
/// sharing a contact, MODEL.md T4), in one pass, bit for bit that
/// expression of the two VectorSaturation values.
void VectorSaturationMix(const double* x, const double* y, const Saturation& first,
                         const Saturation& second, double w, double* out, std::size_t n);

}  // namespace terramob
