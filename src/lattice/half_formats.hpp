#pragma once
// The two 16-bit number formats of Lehmann et al. 2022 (Phys. Rev. E 106:015308, Sec. II and
// Fig. 1) for the shifted populations f_i - w_i, converted to and from float:
//
//   FP16S  IEEE-754 binary16 of 2^15 x (FluidX3D's FP16S). The scale moves the shifted
//          populations, |f_i - w_i| << 1, away from binary16's subnormals (below 6.1e-5)
//          into its normal range; range +-65504 / 2^15 = +-1.999, 11 significant bits.
//   FP16C  the custom 1-4-11 format (FluidX3D's FP16C): sign, 4 exponent bits (bias 15),
//          11 mantissa bits (12 significant bits, one more than binary16), normals
//          2^-14 ... 1.99951, subnormals down to 2^-25 = 2.98e-8; no infinity.
//
// FP16C has no NaN, so this implementation reserves its largest code 0x7FFF (1.99951) for
// NaN: a value that is NaN, infinite or rounds beyond 1.99927 (code 0x7FFE) is stored as
// 0x7FFF and reads back as NaN. A diverging run then trips the non-finite scan instead of
// continuing on wrapped-around exponents. FP16S overflows to infinity by itself.
//
// Both round to nearest, ties to even. FP16C's per-value converters are branch-free (selects
// as bit masks) so that loops over them vectorise.
#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__F16C__) || defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace thermosed::half {

inline constexpr float kFp16sScale = 32768.0f;             // 2^15
inline constexpr float kFp16sInverseScale = 1.0f / 32768.0f;
inline constexpr std::uint16_t kFp16cNaN = 0x7FFF;

// ---- FP16S: binary16 of x * 2^15 -------------------------------------------------------

inline std::uint16_t fp16sFromFloat(float x) {
#ifdef __F16C__
  return static_cast<std::uint16_t>(_cvtss_sh(x * kFp16sScale, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
#else
  return std::bit_cast<std::uint16_t>(static_cast<_Float16>(x * kFp16sScale));
#endif
}

inline float fp16sToFloat(std::uint16_t h) {
#ifdef __F16C__
  return _cvtsh_ss(h) * kFp16sInverseScale;
#else
  return static_cast<float>(std::bit_cast<_Float16>(h)) * kFp16sInverseScale;
#endif
}

// ---- FP16C: 1-4-11, bias 15 -------------------------------------------------------------

inline std::uint16_t fp16cFromFloat(float x) {
  const std::uint32_t b = std::bit_cast<std::uint32_t>(x);
  const std::uint32_t sign = (b >> 16) & 0x8000u, a = b & 0x7FFFFFFFu;
  // Below 2^-14: subnormal, code = |x| 2^25 rounded to an integer (exact product; adding 2^23
  // rounds it, ties to even; the code 2048 this may round up to is the smallest normal).
  const std::uint32_t sub = std::bit_cast<std::uint32_t>(std::bit_cast<float>(a) * 33554432.0f + 8388608.0f) - 0x4B000000u;
  // Normal: drop 12 mantissa bits rounding to nearest even (the carry may step the
  // exponent), then rebias the exponent from 127 to 15 (112 << 11).
  std::uint32_t normal = ((a + 0x7FFu + ((a >> 12) & 1u)) >> 12) - (112u << 11);
  const bool out_of_range = (a > 0x7F800000u) | (normal > 0x7FFEu);  // NaN, infinity, >= 1.99951 (| keeps it branch-free)
  normal = out_of_range ? std::uint32_t{kFp16cNaN} : normal;
  return static_cast<std::uint16_t>(sign | (a < 0x38800000u ? sub : normal));
}

inline float fp16cToFloat(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16, c = h & 0x7FFFu;
  const std::uint32_t normal = (c << 12) + (112u << 23);
  const std::uint32_t sub = std::bit_cast<std::uint32_t>(static_cast<float>(static_cast<int>(c)) * 2.98023223876953125e-8f);  // c 2^-25, exact
  // Selects as bit masks: written as ?: GCC 12 keeps a branch here and the loop stays scalar.
  const std::uint32_t is_normal = 0u - static_cast<std::uint32_t>(c >= 0x0800u);
  const std::uint32_t is_nan = 0u - static_cast<std::uint32_t>(c == kFp16cNaN);
  const std::uint32_t bits = (((normal & is_normal) | (sub & ~is_normal)) & ~is_nan) | (0x7FC00000u & is_nan);
  return std::bit_cast<float>(sign | bits);
}

// ---- strips of n values ---------------------------------------------------------------
// The lattice kernel decodes strips of 128 nodes into float, collides there and encodes back,
// so these run on every population of every step: 16 lanes with AVX-512 (the width the kernel
// itself runs at), 8 with F16C / AVX2 only, scalar otherwise; all give the scalar bits.

inline void fp16sDecode(const std::uint16_t* in, float* out, int n) {
  int k = 0;
#ifdef __AVX512F__
  // The maskz forms: the plain ones pass an undefined source that GCC 12 warns about.
  const __m512 s16 = _mm512_set1_ps(kFp16sInverseScale);
  for (; k + 16 <= n; k += 16) {
    const __m256i h = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(in + k));
    _mm512_storeu_ps(out + k, _mm512_mul_ps(_mm512_maskz_cvtph_ps(0xFFFF, h), s16));
  }
#endif
#ifdef __F16C__
  const __m256 s = _mm256_set1_ps(kFp16sInverseScale);
  for (; k + 8 <= n; k += 8) {
    const __m128i h = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + k));
    _mm256_storeu_ps(out + k, _mm256_mul_ps(_mm256_cvtph_ps(h), s));
  }
#endif
  for (; k < n; ++k) out[k] = fp16sToFloat(in[k]);
}

inline void fp16sEncode(const float* in, std::uint16_t* out, int n) {
  int k = 0;
#ifdef __AVX512F__
  const __m512 s16 = _mm512_set1_ps(kFp16sScale);
  for (; k + 16 <= n; k += 16) {
    const __m256i h = _mm512_maskz_cvtps_ph(0xFFFF, _mm512_mul_ps(_mm512_loadu_ps(in + k), s16),
                                            _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + k), h);
  }
#endif
#ifdef __F16C__
  const __m256 s = _mm256_set1_ps(kFp16sScale);
  for (; k + 8 <= n; k += 8) {
    const __m128i h = _mm256_cvtps_ph(_mm256_mul_ps(_mm256_loadu_ps(in + k), s), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), h);
  }
#endif
  for (; k < n; ++k) out[k] = fp16sFromFloat(in[k]);
}

// FP16C has no instruction: the branch-free scalar converters above vectorise as they are
// (the compiler's vector integer shifts and masks, 16 lanes with AVX-512).
inline void fp16cDecode(const std::uint16_t* __restrict in, float* __restrict out, int n) {
#pragma omp simd
  for (int k = 0; k < n; ++k) out[k] = fp16cToFloat(in[k]);
}

inline void fp16cEncode(const float* __restrict in, std::uint16_t* __restrict out, int n) {
#pragma omp simd
  for (int k = 0; k < n; ++k) out[k] = fp16cFromFloat(in[k]);
}

}  // namespace thermosed::half
