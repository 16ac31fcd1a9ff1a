#pragma once
// The bulk porosity of a sector bed: the volume porosity of the part of the sector at least
// an inset away from every boundary of the packing (the floor, the chamber's cylinder, the
// core or the mirror planes, and the rough top), where the wall layer's order (porosity
// near 0.5 within a bead radius of a wall, oscillating out to some 4-5 diameters: Benenati
// & Brosilow 1962, AIChE J. 8, 359) no longer reaches.  A sphere's volume in the region is
// exact in height (the integration's limits are the slab's) and a product Gauss-Legendre
// quadrature across it where the sphere crosses the region's side (docs/dem.md, "The round
// bed"); a sphere wholly inside across counts its exact slab volume.
#include <cstddef>
#include <vector>

#include "core/vec3.hpp"
#include "dem/spheres/sphere_bed_generation.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {

/// A region of a sector container: heights y_low..y_high, radii rho_low..rho_high, and, in a
/// mirror sector, at least plane_inset_m from each mirror plane (z = 0; and x = 0 for the
/// quadrant).  A periodic sector (axis = core) has no planes: its region is the annulus'
/// sector 0 <= phi < Theta, and a sphere's whole volume in the annulus counts (its part
/// beyond a face stands for its partners' parts that come in, as measure_sphere_bed).
struct SectorRegion {
  double y_low_m{};
  double y_high_m{};
  double rho_low_m{};
  double rho_high_m{};
  double plane_inset_m{};
  double sector_angle_rad{};
  SectorAxis axis = SectorAxis::mirror;
};

/// The region's horizontal area [m^2] (closed form); 0 where it is empty.
[[nodiscard]] double sector_region_area_m2(const SectorRegion& region) noexcept;

/// Volume of the sphere (centre, radius) inside the region [m^3].
[[nodiscard]] double sphere_volume_in_region(const SectorRegion& region, Vec3 centre_m,
                                             double radius_m) noexcept;

/// The region at `inset_m` from every boundary of a bed in `container` whose measured part
/// (measure_sphere_bed) reaches from the floor to top_m: floor + inset to top_m - inset,
/// r_core + inset (the axis, with mirrors: the planes' inset) to R - inset.
[[nodiscard]] SectorRegion bulk_region(const SectorContainer& container, double top_m,
                                       double inset_m) noexcept;

/// Volume porosity of the spheres in the region; NaN where the region is empty.
[[nodiscard]] double region_porosity(const SphereStore& spheres, const SectorRegion& region);

/// The bulk porosity at insets of 0, 1, 2, ... `n_insets - 1` largest diameters (the first
/// one is the whole measured bed's, up to the spheres' overlap with the mirror planes);
/// NaN where the region is empty.
[[nodiscard]] std::vector<double> bulk_porosity_by_inset(const SphereStore& spheres,
                                                         const SectorContainer& container,
                                                         std::size_t n_insets);

}  // namespace hgmf::dem
