#pragma once
// The pieces of the SIMD contact packs (sphere_pair_packs.cpp, sphere_wall_packs.cpp), for
// those two files only: packs of SimdDouble::size() lanes (8 with AVX-512; simd.hpp), Vec3
// arrays moved in and out of them, and the spring's turn and the linear law lane by lane in
// the scalar code's order of operations (contact_history.hpp, contact_law.hpp), the branches
// as selects, so that a lane gets the scalar bits (the dem library has no fused multiply-add).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "dem/contact_law.hpp"
#include "dem/simd.hpp"

// GCC 12's AVX-512 square root intrinsic passes _mm512_undefined_pd() as its unused merge
// operand, which -Wuninitialized reports once it is inlined into this file's functions (the
// header is the compiler's; simd.hpp silences the same for -Wmaybe-uninitialized).
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace hgmf::dem::packs {

constexpr std::size_t width = SimdDouble::size();

// The helpers are small and called per pack; GCC left some as calls, which cost a fifth of
// the stage's time (perf), so they are forced inline.
#define HGMF_INLINE [[gnu::always_inline]] inline  // undefined at the end of the including file

/// Three packs: the x, y and z of one vector in each lane.
struct Vec3Pack {
  SimdDouble x, y, z;
};

// Vec3's operations (core/vec3.hpp) on packs, in the same order of operations.
HGMF_INLINE Vec3Pack operator-(const Vec3Pack& a, const Vec3Pack& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
HGMF_INLINE Vec3Pack operator+(const Vec3Pack& a, const Vec3Pack& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
/// Vec3 * double multiplies each component by the scalar (a.x * s).
HGMF_INLINE Vec3Pack scaled(const Vec3Pack& a, const SimdDouble& s) {
  return {a.x * s, a.y * s, a.z * s};
}
HGMF_INLINE SimdDouble dot(const Vec3Pack& a, const Vec3Pack& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
HGMF_INLINE Vec3Pack cross(const Vec3Pack& a, const Vec3Pack& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
HGMF_INLINE Vec3Pack select(const SimdMask& mask, const Vec3Pack& a, const Vec3Pack& b) {
  return {dem::select(mask, a.x, b.x), dem::select(mask, a.y, b.y), dem::select(mask, a.z, b.z)};
}
/// std::max(value, 0.0): value < 0 ? 0 : value (so -0.0 stays -0.0, as in the scalar law).
HGMF_INLINE SimdDouble max_with_zero(const SimdDouble& value) {
  return dem::select(value < 0.0, SimdDouble(0.0), value);
}

template <class Field>
HGMF_INLINE SimdDouble gather(const std::uint32_t* index, const Field& field) {
  return SimdDouble([&](const auto k) { return field(index[k]); });
}
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is three doubles, packed");

// The data movement: from and to Vec3 arrays.  With AVX-512 (8 lanes) these are register
// shuffles of whole vectors (AVX-512 F and VL); otherwise one lane at a time.  They only
// move values, so they cannot change a bit of the results.
#if defined(__AVX512F__) && defined(__AVX512VL__)
constexpr bool shuffles = width == 8;
HGMF_INLINE __m512i lanes(const std::int64_t (&index)[8]) {
  return _mm512_loadu_si512(static_cast<const void*>(index));
}
#else
constexpr bool shuffles = false;
#endif

/// The vectors values[index[k]] of the lanes k.
HGMF_INLINE Vec3Pack gather(const std::uint32_t* index, const std::vector<Vec3>& values) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (shuffles) {
    // Lane k's (x, y, z) by a masked 4-double load (nothing read past the vector), lanes k
    // and k + 4 in one register: r_k = (x_k y_k z_k 0 x_k+4 y_k+4 z_k+4 0).
    const auto row = [&](const int k) {
      const __m256d low = _mm256_maskz_loadu_pd(0x7, &values[index[k]].x);
      const __m256d high = _mm256_maskz_loadu_pd(0x7, &values[index[k + 4]].x);
      return _mm512_insertf64x4(_mm512_castpd256_pd512(low), high, 1);
    };
    const __m512d r0 = row(0);
    const __m512d r1 = row(1);
    const __m512d r2 = row(2);
    const __m512d r3 = row(3);
    // (x0 x1 z0 z1 x4 x5 z4 z5), (y0 y1 0 0 y4 y5 0 0), the same for lanes 2, 3, 6, 7.
    const __m512d xz01 = _mm512_unpacklo_pd(r0, r1);
    const __m512d y01 = _mm512_unpackhi_pd(r0, r1);
    const __m512d xz23 = _mm512_unpacklo_pd(r2, r3);
    const __m512d y23 = _mm512_unpackhi_pd(r2, r3);
    constexpr std::int64_t first[8] = {0, 1, 8, 9, 4, 5, 12, 13};
    constexpr std::int64_t second[8] = {2, 3, 10, 11, 6, 7, 14, 15};
    return {SimdDouble(_mm512_permutex2var_pd(xz01, lanes(first), xz23)),
            SimdDouble(_mm512_permutex2var_pd(y01, lanes(first), y23)),
            SimdDouble(_mm512_permutex2var_pd(xz01, lanes(second), xz23))};
  }
#endif
  return {gather(index, [&](const std::uint32_t p) { return values[p].x; }),
          gather(index, [&](const std::uint32_t p) { return values[p].y; }),
          gather(index, [&](const std::uint32_t p) { return values[p].z; })};
}

/// Lanes whose indices all lie in one window [base, base + width) of the arrays: a pack's
/// owners, in the rows' order, nearly always do (about five entries a row).  Then their
/// values are one contiguous load and a permutation, not a gather: `valid` says whether the
/// window holds (and AVX-512 is there); otherwise the caller gathers.
struct IndexWindow {
  bool valid = false;
  std::uint32_t base = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  __m512i place{};  ///< index[k] - base, lane by lane
#endif
};
HGMF_INLINE IndexWindow index_window(const std::uint32_t* index, const std::size_t n_values) {
  IndexWindow window;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (shuffles) {
    window.base = index[0];
    window.valid = index[width - 1] - index[0] < width && std::size_t{index[0]} + width <= n_values;
    window.place = _mm512_sub_epi64(
        _mm512_cvtepu32_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(index))),
        _mm512_set1_epi64(index[0]));
  }
#else
  (void)index;
  (void)n_values;
#endif
  return window;
}

/// The vectors in[0 .. width) (entries in a row).
HGMF_INLINE Vec3Pack load(const Vec3* in) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (shuffles) {
    // d_n = component n % 3 of vector n / 3, in three registers of eight.
    const double* const d = &in[0].x;
    const __m512d a0 = _mm512_loadu_pd(d);
    const __m512d a1 = _mm512_loadu_pd(d + 8);
    const __m512d a2 = _mm512_loadu_pd(d + 16);
    constexpr std::int64_t x01[8] = {0, 3, 6, 9, 12, 15, 0, 0};
    constexpr std::int64_t x2[8] = {0, 1, 2, 3, 4, 5, 10, 13};
    constexpr std::int64_t y01[8] = {1, 4, 7, 10, 13, 0, 0, 0};
    constexpr std::int64_t y2[8] = {0, 1, 2, 3, 4, 8, 11, 14};
    constexpr std::int64_t z01[8] = {2, 5, 8, 11, 14, 0, 0, 0};
    constexpr std::int64_t z2[8] = {0, 1, 2, 3, 4, 9, 12, 15};
    const auto pick = [&](const std::int64_t(&from01)[8], const std::int64_t(&from2)[8]) {
      return SimdDouble(
          _mm512_permutex2var_pd(_mm512_permutex2var_pd(a0, lanes(from01), a1), lanes(from2), a2));
    };
    return {pick(x01, x2), pick(y01, y2), pick(z01, z2)};
  }
#endif
  return {SimdDouble([&](const auto k) { return in[k].x; }),
          SimdDouble([&](const auto k) { return in[k].y; }),
          SimdDouble([&](const auto k) { return in[k].z; })};
}

/// out[k] = lane k's vector, for k in [0, width).
HGMF_INLINE void store(const Vec3Pack& pack, Vec3* out) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (shuffles) {
    const auto x = static_cast<__m512d>(pack.x);
    const auto y = static_cast<__m512d>(pack.y);
    const auto z = static_cast<__m512d>(pack.z);
    // (x0 y0 z0 x1 y1 z1 x2 y2), (z2 x3 y3 z3 x4 y4 z4 x5), (y5 z5 x6 y6 z6 x7 y7 z7): first x
    // and y into place, then z.
    constexpr std::int64_t xy0[8] = {0, 8, 0, 1, 9, 0, 2, 10};
    constexpr std::int64_t z0[8] = {0, 1, 8, 3, 4, 9, 6, 7};
    constexpr std::int64_t xy1[8] = {0, 3, 11, 0, 4, 12, 0, 5};
    constexpr std::int64_t z1[8] = {10, 1, 2, 11, 4, 5, 12, 7};
    constexpr std::int64_t xy2[8] = {13, 0, 6, 14, 0, 7, 15, 0};
    constexpr std::int64_t z2[8] = {0, 13, 2, 3, 14, 5, 6, 15};
    const auto put = [&](const std::int64_t(&from_xy)[8], const std::int64_t(&from_z)[8]) {
      return _mm512_permutex2var_pd(_mm512_permutex2var_pd(x, lanes(from_xy), y), lanes(from_z), z);
    };
    double* const d = &out[0].x;
    _mm512_storeu_pd(d, put(xy0, z0));
    _mm512_storeu_pd(d + 8, put(xy1, z1));
    _mm512_storeu_pd(d + 16, put(xy2, z2));
    return;
  }
#endif
  alignas(64) double x[width];
  alignas(64) double y[width];
  alignas(64) double z[width];
  pack.x.copy_to(x, stdx::vector_aligned);
  pack.y.copy_to(y, stdx::vector_aligned);
  pack.z.copy_to(z, stdx::vector_aligned);
  for (std::size_t k = 0; k < width; ++k) out[k] = {x[k], y[k], z[k]};
}

/// values[index[k]] of the lanes k, through the window where it holds.
HGMF_INLINE SimdDouble gather(const std::uint32_t* index, const IndexWindow& window,
                              const std::vector<double>& values) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (shuffles) {
    if (window.valid) {
      return SimdDouble(
          _mm512_permutexvar_pd(window.place, _mm512_loadu_pd(values.data() + window.base)));
    }
  }
#else
  (void)window;
#endif
  return gather(index, [&](const std::uint32_t p) { return values[p]; });
}
HGMF_INLINE Vec3Pack gather(const std::uint32_t* index, const IndexWindow& window,
                            const std::vector<Vec3>& values) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (shuffles) {
    if (window.valid) {
      const Vec3Pack in_window = load(values.data() + window.base);
      const auto pick = [&](const SimdDouble& v) {
        return SimdDouble(_mm512_permutexvar_pd(window.place, static_cast<__m512d>(v)));
      };
      return {pick(in_window.x), pick(in_window.y), pick(in_window.z)};
    }
  }
#else
  (void)window;
#endif
  return gather(index, values);
}

/// rotate_shear_into_tangent_plane (contact_history.hpp), lane by lane.
HGMF_INLINE Vec3Pack rotate_shear(const Vec3Pack& shear, const Vec3Pack& normal) {
  const SimdDouble old_length2 = dot(shear, shear);
  const SimdDouble normal_part = dot(shear, normal);
  const Vec3Pack projected = shear - scaled(normal, normal_part);
  const SimdDouble q = normal_part * normal_part / old_length2;
  const Vec3Pack series = scaled(projected, 1.0 + q * (0.5 + q * (0.375 + q * 0.3125)));
  const SimdMask small_turn = q < 1e-4;
  Vec3Pack turned = series;
  // The exact rescaling (a division and a square root) only where a lane needs it: springs
  // turn by far less than 1e-2 rad a step, so nearly every pack takes the series alone.
  if (stdx::any_of(!small_turn && old_length2 != 0.0)) {
    const SimdDouble new_length2 = dot(projected, projected);
    const Vec3Pack rescaled = scaled(projected, sqrt_of(old_length2 / new_length2));
    turned = select(small_turn, series, rescaled);
    turned = select(!small_turn && new_length2 == 0.0, Vec3Pack{}, turned);
  }
  return select(old_length2 == 0.0, shear, turned);
}

/// The parameters of linear_pfc_contact (contact_law.hpp), lane by lane.
struct LinearLawPack {
  SimdDouble kn, ks, friction, normal_dashpot, shear_dashpot;
  SimdMask tension_cutoff;
};
/// Each lane's PreparedLinearContact: parameters[row[k]], or parameters[0] in every lane
/// (one_row: no gather).
HGMF_INLINE LinearLawPack linear_law_pack(const std::vector<PreparedLinearContact>& parameters,
                                          const std::uint32_t* row, const bool one_row) {
  const auto parameter = [&](auto member) {
    if (one_row) return SimdDouble(static_cast<double>(parameters[0].*member));
    return gather(
        row, [&](const std::uint32_t r) { return static_cast<double>(parameters[r].*member); });
  };
  return {parameter(&PreparedLinearContact::normal_stiffness_N_per_m2),
          parameter(&PreparedLinearContact::shear_stiffness_N_per_m2),
          parameter(&PreparedLinearContact::friction),
          parameter(&PreparedLinearContact::normal_dashpot_factor),
          parameter(&PreparedLinearContact::shear_dashpot_factor),
          parameter(&PreparedLinearContact::dashpot_tension_cutoff) > 0.5};
}

/// What linear_pfc_contact returns, lane by lane.
struct LinearResultPack {
  Vec3Pack spring;          ///< the new shear spring
  Vec3Pack force;           ///< on the sphere (the owner)
  SimdDouble normal_force;  ///< before max(., 0)
};
/// linear_pfc_contact (contact_law.hpp) in the same order of operations.  `touching`: the
/// lanes whose results are kept (the others are zeroed by the caller), which lets a pack
/// skip the Coulomb cap's division and square root when none of them slides.
HGMF_INLINE LinearResultPack linear_pfc_pack(const LinearLawPack& law, const SimdDouble& overlap,
                                             const Vec3Pack& normal, const SimdDouble& approach,
                                             const Vec3Pack& tangential,
                                             const SimdDouble& sqrt_mass, const Vec3Pack& shear,
                                             const double dt, const SimdMask& touching) {
  const SimdDouble spring_normal = law.kn * overlap;
  SimdDouble damped = spring_normal + law.normal_dashpot * sqrt_mass * approach;
  damped = dem::select(law.tension_cutoff, max_with_zero(damped), damped);
  const SimdDouble normal_force = dem::select(law.normal_dashpot > 0.0, damped, spring_normal);
  const Vec3Pack trial = shear - scaled(tangential, law.ks * dt);
  const SimdDouble limit = law.friction * spring_normal;
  const SimdDouble magnitude2 = dot(trial, trial);
  const SimdMask within = magnitude2 <= limit * limit;
  Vec3Pack spring = trial;
  if (stdx::any_of(touching && !within)) {
    const SimdDouble scale =
        dem::select(magnitude2 > 0.0, limit / sqrt_of(magnitude2), SimdDouble(0.0));
    spring = select(within, trial, scaled(trial, scale));
  }
  const Vec3Pack shear_total =
      select(law.shear_dashpot > 0.0 && within,
             spring - scaled(tangential, law.shear_dashpot * sqrt_mass), spring);
  return {spring, shear_total - scaled(normal, normal_force), normal_force};
}

}  // namespace hgmf::dem::packs
