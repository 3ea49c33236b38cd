#pragma once
/// \file
/// PierwiastkiDokladne: square roots of a run of numbers, each correctly rounded as IEEE 754
/// requires of sqrt, in the widest vectors the build targets. The determinism mode's sqrt
/// (docs/determinism.md): Eigen's packet sqrt and rsqrt are, under its default EIGEN_FAST_MATH,
/// approximations refined by a Newton step for float (SSE, AVX) and for double on AVX-512, so
/// their bits depend on the instruction set; a correctly rounded result has one value only, so
/// every branch below gives the same bits. The plain loop at the end is the twin the tests hold
/// the vector branches to (std::sqrt is correctly rounded too; it is scalar here because its
/// errno path keeps compilers from vectorising it).

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <cmath>
#include <cstddef>
#include <type_traits>

#if defined(__SSE2__) || defined(__AVX__) || defined(__AVX512F__)
#include <immintrin.h>
#elif defined(__aarch64__) && defined(__ARM_NEON)
#include <arm_neon.h>
#endif

namespace pointmass::detail {

// One vector of the widest kind the build targets: its bytes, and its square roots in place.
#if defined(__AVX512F__)
constexpr std::size_t kBajtyWektora = 64;
inline void PierwiastekWektora(double* x) {
  _mm512_storeu_pd(x, _mm512_sqrt_pd(_mm512_loadu_pd(x)));
}
inline void PierwiastekWektora(float* x) {
  _mm512_storeu_ps(x, _mm512_sqrt_ps(_mm512_loadu_ps(x)));
}
#elif defined(__AVX__)
constexpr std::size_t kBajtyWektora = 32;
inline void PierwiastekWektora(double* x) {
  _mm256_storeu_pd(x, _mm256_sqrt_pd(_mm256_loadu_pd(x)));
}
inline void PierwiastekWektora(float* x) {
  _mm256_storeu_ps(x, _mm256_sqrt_ps(_mm256_loadu_ps(x)));
}
#elif defined(__SSE2__)
constexpr std::size_t kBajtyWektora = 16;
inline void PierwiastekWektora(double* x) { _mm_storeu_pd(x, _mm_sqrt_pd(_mm_loadu_pd(x))); }
inline void PierwiastekWektora(float* x) { _mm_storeu_ps(x, _mm_sqrt_ps(_mm_loadu_ps(x))); }
#elif defined(__aarch64__) && defined(__ARM_NEON)
constexpr std::size_t kBajtyWektora = 16;
inline void PierwiastekWektora(double* x) { vst1q_f64(x, vsqrtq_f64(vld1q_f64(x))); }
inline void PierwiastekWektora(float* x) { vst1q_f32(x, vsqrtq_f32(vld1q_f32(x))); }
#else
constexpr std::size_t kBajtyWektora = 0;  // no vectors: the plain loop does it all
template <typename T>
void PierwiastekWektora(T*) {}
#endif

/// x[i] = sqrt(x[i]) for i < N, correctly rounded (NaN for x < 0, as std::sqrt).
template <std::size_t N, typename T>
void PierwiastkiDokladne(T* x) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double");
  constexpr std::size_t kNaWektor = kBajtyWektora / sizeof(T),
                        kWektorami = kNaWektor ? N / kNaWektor * kNaWektor : 0;
  for (std::size_t i = 0; i < kWektorami; i += kNaWektor) PierwiastekWektora(x + i);
  for (std::size_t i = kWektorami; i < N; ++i) x[i] = std::sqrt(x[i]);
}

/// The square roots of an Eigen array of fixed size: correctly rounded (PierwiastkiDokladne)
/// under POINTMASS_DETERMINISTIC, Eigen's packet sqrt otherwise.
template <typename A>
A Pierwiastki(A a) {
#ifdef POINTMASS_DETERMINISTIC
  PierwiastkiDokladne<std::size_t(A::SizeAtCompileTime)>(a.data());
  return a;
#else
  return a.sqrt();
#endif
}

}  // namespace pointmass::detail
