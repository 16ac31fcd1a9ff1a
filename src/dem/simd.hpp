#pragma once
// The number types of the pair loop: plain double, or a SIMD pack of doubles
// (std::experimental::simd, shipped with GCC's libstdc++; the native width of the build's
// -march, 8 lanes with AVX-512).  The contact formulas are templates over the number type,
// written once with the helpers below, so a lane computes exactly what the scalar code
// computes (no contraction into fused multiply-adds in this module, see CMakeLists.txt):
// the pair loop may run any entry in either form and get the same bits.
#include <algorithm>
#include <cmath>
// GCC 12's AVX-512 intrinsics header trips -Wmaybe-uninitialized on its own
// _mm512_undefined_pd() placeholders once simd code is inlined; the header is the
// compiler's, not ours, so the warning is silenced for it alone.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <experimental/simd>
#pragma GCC diagnostic pop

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

}  // namespace hgmf::dem
