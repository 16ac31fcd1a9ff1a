#pragma once
// The number types of the pair loop: plain double, or a SIMD pack of doubles
// (std::experimental::simd, shipped with GCC's libstdc++; the native width of the build's
// -march, 8 lanes with AVX-512).  The contact formulas are templates over the number type,
// written once with the helpers below, so a lane computes exactly what the scalar code
// computes (no contraction into fused multiply-adds in this module, see CMakeLists.txt):
// the pair loop may run any entry in either form and get the same bits.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
// GCC 12's AVX-512 intrinsics header trips -Wmaybe-uninitialized on its own
// _mm512_undefined_pd() placeholders once simd code is inlined; the header is the
// compiler's, not ours, so the warning is silenced for it alone.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <experimental/simd>
#pragma GCC diagnostic pop
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace hgmf::dem {

namespace stdx = std::experimental;
using SimdDouble = stdx::native_simd<double>;
using SimdMask = SimdDouble::mask_type;

/// a where `mask`, else b.
[[nodiscard]] inline double select(const bool mask, const double a, const double b) noexcept {
  return mask ? a : b;
}
[[nodiscard]] inline SimdDouble select(const SimdMask& mask, const SimdDouble& a,
                                       SimdDouble b) noexcept {
  stdx::where(mask, b) = a;
  return b;
}

// max and min as selects, so that both number types treat ties (0.0 against -0.0) alike.
template <class Real>
[[nodiscard]] inline Real max_of(const Real& a, const Real& b) noexcept {
  return select(a > b, a, b);
}
template <class Real>
[[nodiscard]] inline Real min_of(const Real& a, const Real& b) noexcept {
  return select(a < b, a, b);
}
[[nodiscard]] inline double abs_of(const double a) noexcept { return std::abs(a); }
[[nodiscard]] inline SimdDouble abs_of(const SimdDouble& a) noexcept { return stdx::abs(a); }
[[nodiscard]] inline double sqrt_of(const double a) noexcept { return std::sqrt(a); }
[[nodiscard]] inline SimdDouble sqrt_of(const SimdDouble& a) noexcept { return stdx::sqrt(a); }

// Data movement of a pack: gathering the first six of eight doubles from one 64-byte record
// per lane, and writing four packs as one 4-double (32-byte) record per lane to a slot per
// lane.  With AVX-512 these are register transposes of whole records (the hardware gather
// is slower); otherwise one lane at a time.  Both only move values, so they cannot change a
// bit of the results.

#if defined(__AVX512F__)
/// In place: rows of an 8 x 8 block of doubles become its columns.
inline void transpose_8x8(__m512d (&v)[8]) noexcept {
  // (r0[0] r1[0] r0[2] r1[2] ...), (r0[1] r1[1] r0[3] r1[3] ...) and so on.
  const __m512d t0 = _mm512_unpacklo_pd(v[0], v[1]);
  const __m512d t1 = _mm512_unpackhi_pd(v[0], v[1]);
  const __m512d t2 = _mm512_unpacklo_pd(v[2], v[3]);
  const __m512d t3 = _mm512_unpackhi_pd(v[2], v[3]);
  const __m512d t4 = _mm512_unpacklo_pd(v[4], v[5]);
  const __m512d t5 = _mm512_unpackhi_pd(v[4], v[5]);
  const __m512d t6 = _mm512_unpacklo_pd(v[6], v[7]);
  const __m512d t7 = _mm512_unpackhi_pd(v[6], v[7]);
  // Columns (c, c + 4) of rows 0-3, then of rows 4-7.
  const __m512i even = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i odd = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  const __m512d u0 = _mm512_permutex2var_pd(t0, even, t2);  // columns 0, 4 of rows 0-3
  const __m512d u1 = _mm512_permutex2var_pd(t1, even, t3);  // columns 1, 5
  const __m512d u2 = _mm512_permutex2var_pd(t0, odd, t2);   // columns 2, 6
  const __m512d u3 = _mm512_permutex2var_pd(t1, odd, t3);   // columns 3, 7
  const __m512d u4 = _mm512_permutex2var_pd(t4, even, t6);  // the same for rows 4-7
  const __m512d u5 = _mm512_permutex2var_pd(t5, even, t7);
  const __m512d u6 = _mm512_permutex2var_pd(t4, odd, t6);
  const __m512d u7 = _mm512_permutex2var_pd(t5, odd, t7);
  v[0] = _mm512_shuffle_f64x2(u0, u4, 0x44);
  v[4] = _mm512_shuffle_f64x2(u0, u4, 0xEE);
  v[1] = _mm512_shuffle_f64x2(u1, u5, 0x44);
  v[5] = _mm512_shuffle_f64x2(u1, u5, 0xEE);
  v[2] = _mm512_shuffle_f64x2(u2, u6, 0x44);
  v[6] = _mm512_shuffle_f64x2(u2, u6, 0xEE);
  v[3] = _mm512_shuffle_f64x2(u3, u7, 0x44);
  v[7] = _mm512_shuffle_f64x2(u3, u7, 0xEE);
}
#endif

/// fields[f][k] = records[8 index[k] + f] for f < 6 and every lane k; records 64-byte
/// aligned.
inline void gather_six_fields(const double* records, const std::uint32_t* index,
                              SimdDouble (&fields)[6]) noexcept {
#if defined(__AVX512F__)
  if constexpr (SimdDouble::size() == 8) {
    __m512d v[8];
    for (int k = 0; k < 8; ++k) v[k] = _mm512_load_pd(records + 8 * std::size_t{index[k]});
    transpose_8x8(v);  // the compiler drops the two columns not used
    for (int f = 0; f < 6; ++f) fields[f] = SimdDouble(v[f]);
    return;
  }
#endif
  for (std::size_t f = 0; f < 6; ++f) {
    fields[f] = SimdDouble([&](const auto k) { return records[8 * std::size_t{index[k]} + f]; });
  }
}

/// xy[2 k] = x[k], xy[2 k + 1] = y[k] for every lane k.
inline void store_pairs(const SimdDouble& x, const SimdDouble& y, double* xy) noexcept {
#if defined(__AVX512F__)
  if constexpr (SimdDouble::size() == 8) {
    const auto vx = static_cast<__m512d>(x);
    const auto vy = static_cast<__m512d>(y);
    _mm512_storeu_pd(xy,
                     _mm512_permutex2var_pd(vx, _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0), vy));
    _mm512_storeu_pd(xy + 8,
                     _mm512_permutex2var_pd(vx, _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4), vy));
    return;
  }
#endif
  for (std::size_t k = 0; k < SimdDouble::size(); ++k) {
    xy[2 * k] = x[k];
    xy[2 * k + 1] = y[k];
  }
}

/// records[4 slot[k] + (0, 1, 2, 3)] = (a[k], b[k], c[k], d[k]) for every lane k; records
/// 32-byte aligned.
inline void scatter_records(const SimdDouble& a, const SimdDouble& b, const SimdDouble& c,
                            const SimdDouble& d, double* records,
                            const std::uint32_t* slot) noexcept {
#if defined(__AVX512F__)
  if constexpr (SimdDouble::size() == 8) {
    const auto va = static_cast<__m512d>(a);
    const auto vb = static_cast<__m512d>(b);
    const auto vc = static_cast<__m512d>(c);
    const auto vd = static_cast<__m512d>(d);
    // (a0 b0 a1 b1 a2 b2 a3 b3), (a4 b4 ... a7 b7), the same for c and d.
    const __m512i low = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0);
    const __m512i high = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
    const __m512d ab_low = _mm512_permutex2var_pd(va, low, vb);
    const __m512d ab_high = _mm512_permutex2var_pd(va, high, vb);
    const __m512d cd_low = _mm512_permutex2var_pd(vc, low, vd);
    const __m512d cd_high = _mm512_permutex2var_pd(vc, high, vd);
    // Records (k, k + 1): (a_k b_k c_k d_k a_k+1 b_k+1 c_k+1 d_k+1).
    const __m512i first = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0);
    const __m512i second = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
    const __m512d r01 = _mm512_permutex2var_pd(ab_low, first, cd_low);
    const __m512d r23 = _mm512_permutex2var_pd(ab_low, second, cd_low);
    const __m512d r45 = _mm512_permutex2var_pd(ab_high, first, cd_high);
    const __m512d r67 = _mm512_permutex2var_pd(ab_high, second, cd_high);
    const auto put = [&](const int k, const __m256d record) {
      _mm256_store_pd(records + 4 * std::size_t{slot[k]}, record);
    };
    put(0, _mm512_castpd512_pd256(r01));
    put(1, _mm512_extractf64x4_pd(r01, 1));
    put(2, _mm512_castpd512_pd256(r23));
    put(3, _mm512_extractf64x4_pd(r23, 1));
    put(4, _mm512_castpd512_pd256(r45));
    put(5, _mm512_extractf64x4_pd(r45, 1));
    put(6, _mm512_castpd512_pd256(r67));
    put(7, _mm512_extractf64x4_pd(r67, 1));
    return;
  }
#endif
  for (std::size_t k = 0; k < SimdDouble::size(); ++k) {
    double* const record = records + 4 * std::size_t{slot[k]};
    record[0] = a[k];
    record[1] = b[k];
    record[2] = c[k];
    record[3] = d[k];
  }
}

}  // namespace hgmf::dem
