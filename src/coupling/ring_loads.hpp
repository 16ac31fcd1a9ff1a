#pragma once
// The one place where the planar DEM slice meets the axisymmetric sheet (spec section 5).
// The slice carries forces per metre of depth; a contact at radius r stands for a ring of
// circumference 2 pi r around the axis, so a force f [N/m] at r is the ring load f 2 pi r
// [N] on the axisymmetric model.  The FE sheet's nodal loads, the punch force of the whole
// part and the reactions of the chamber wall all go through ring_force_N (docs/coupling.md).
#include <cstddef>
#include <span>

#include "core/constants.hpp"
#include "core/vec2.hpp"

namespace hgmf::coupling {

/// Ring load [N] of a planar force f [N/m] acting at radius r [m] (r >= 0): f 2 pi r.
[[nodiscard]] constexpr Vec2 ring_force_N(const Vec2 force_N_per_m,
                                          const double radius_m) noexcept {
  return (2.0 * pi * radius_m) * force_N_per_m;
}

/// Sum of the ring loads of forces applied at points (the vertex forces of a DEM polyline
/// wall at its vertices): sum_k f_k 2 pi r_k [N].  Sizes must match.
[[nodiscard]] inline Vec2 total_ring_force_N(const std::span<const Vec2> forces_N_per_m,
                                             const std::span<const Vec2> points_m) noexcept {
  Vec2 total{};
  const std::size_t n =
      forces_N_per_m.size() < points_m.size() ? forces_N_per_m.size() : points_m.size();
  for (std::size_t k = 0; k < n; ++k) total += ring_force_N(forces_N_per_m[k], points_m[k].x);
  return total;
}

}  // namespace hgmf::coupling
