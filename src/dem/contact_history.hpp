#pragma once
// The shear spring of a contact is history: it lives as long as the contact and must turn
// with it.  This header holds the one rule that turns it (Luding 2008, "Cohesive, frictional
// powders", eq. 17 and the text around it; PFC likewise):
// project the stored shear force onto the current tangent plane and rescale it to its old
// length, so a contact that rolls rigidly keeps its force.  In 2D the tangent plane is a
// line; the same formula holds in 3D.  The storage (per pair of particle ids and per
// particle-wall-segment key) is owned by the neighbour lists (neighbour_lists.hpp), updated
// at one point (force_stage.cpp) and carried across list rebuilds.  Wall contacts store the
// spring as a vector and turn it with this function.  Pair contacts, the hot loop, store it
// as its component along the contact's own tangent t = perp(n): in 2D that is this same
// rotation done exactly (a vector kept in the tangent line and rescaled to its length is
// s t), without the projection and the rescale.  The sphere engine (dem/spheres/) stores the
// vector for pairs and walls alike and turns it with this same function on Vec3.
//
// What the turn does not do, in 3D: it turns the spring only by the tilt of the normal
// (the smallest rotation taking the old normal to the new one, to first order per step).
// It does not add the twist about the normal that the pair's mean spin (w_i + w_j)/2 . n
// gives the contact frame in the step, the second part of Luding's rotation.  LAMMPS
// pair gran/hooke/history (src/GRANULAR/pair_gran_hooke_history.cpp, "rotate shear
// displacements") does not either: it subtracts the normal part of the stored shear
// displacement, and does not even rescale it to its old length (only the Coulomb cap
// rescales it there).  The twist turns the spring within the tangent plane at the rate
// of the spin about the normal; its effect on the force's magnitude is nil, on its direction
// of order (spin about n) x dt per step.
#include <cmath>

#include "core/vec2.hpp"
#include "core/vec3.hpp"

namespace hgmf::dem {

/// Turns a stored shear force into the plane normal to `unit_normal`, keeping its magnitude.
/// Vec: Vec2 (disks, [N/m]) or Vec3 (spheres, [N]).
template <class Vec>
[[nodiscard]] inline Vec rotate_shear_into_tangent_plane(const Vec shear_N_per_m,
                                                         const Vec unit_normal) noexcept {
  const double old_length2 = norm2(shear_N_per_m);
  if (old_length2 == 0.0) return shear_N_per_m;
  const double normal_part = dot(shear_N_per_m, unit_normal);
  const Vec projected = shear_N_per_m - normal_part * unit_normal;
  // The rescale factor is 1 / sqrt(1 - q) with q = sin^2 of the angle the contact turned.
  // Per time step q is tiny (1e-12 in quasi-static runs), and the series
  // 1 + q/2 + 3q^2/8 + 5q^3/16 is exact to rounding for q < 1e-4 (the next term,
  // 35q^4/128 < 3e-17); it saves a square root in the hottest loop.
  const double q = normal_part * normal_part / old_length2;
  if (q < 1e-4) return projected * (1.0 + q * (0.5 + q * (0.375 + q * 0.3125)));
  const double new_length2 = norm2(projected);
  if (new_length2 == 0.0) return {};
  return projected * std::sqrt(old_length2 / new_length2);
}

/// The 2D form by name, so that a call with braced vectors ({sx, sy}) still finds it.
[[nodiscard]] inline Vec2 rotate_shear_into_tangent_plane(const Vec2 shear_N_per_m,
                                                          const Vec2 unit_normal) noexcept {
  return rotate_shear_into_tangent_plane<Vec2>(shear_N_per_m, unit_normal);
}

}  // namespace hgmf::dem
