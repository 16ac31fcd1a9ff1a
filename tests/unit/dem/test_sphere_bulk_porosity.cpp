// The bulk porosity's region of a sector: its area in closed form, a sphere's volume in it
// (exact slabs, quadrature across the sides) against caps and a grid count, and the porosity
// of a simple cubic lattice (1 - pi/6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

#include "core/constants.hpp"
#include "dem/spheres/sphere_bulk_porosity.hpp"

namespace hgmf::dem {
namespace {

double sphere_volume(const double r) { return 4.0 / 3.0 * pi * r * r * r; }

/// The part of a sphere beyond a plane at distance e from its centre (0 <= e <= r): a cap of
/// height h = r - e, pi h^2 (3 r - h) / 3.
double cap_volume(const double r, const double e) {
  const double h = r - e;
  return pi * h * h * (3.0 * r - h) / 3.0;
}

SectorRegion quadrant(const double rho_high, const double inset) {
  return {0.0, 1.0, 0.0, rho_high, inset, 0.5 * pi, SectorAxis::mirror};
}

TEST(SphereBulkPorosity, RegionAreasInClosedForm) {
  // A periodic sector's annulus: Theta / 2 (b^2 - a^2).
  const SectorRegion core{0.0, 1.0, 0.2, 1.0, 0.0, 0.3, SectorAxis::core};
  EXPECT_NEAR(sector_region_area_m2(core), 0.15 * (1.0 - 0.04), 1e-15);
  // Mirrors with no inset: a quarter and a half of the annulus.
  EXPECT_NEAR(sector_region_area_m2(quadrant(1.0, 0.0)), 0.25 * pi, 1e-15);
  const SectorRegion half{0.0, 1.0, 0.5, 1.0, 0.0, pi, SectorAxis::mirror};
  EXPECT_NEAR(sector_region_area_m2(half), 0.5 * pi * 0.75, 1e-15);
  // With an inset from the planes: against a count of the points of a fine grid.
  for (const double inset : {0.1, 0.3}) {
    for (const bool is_half : {false, true}) {
      const SectorRegion region{
          0.0, 1.0, 0.4, 1.0, inset, is_half ? pi : 0.5 * pi, SectorAxis::mirror};
      constexpr int n = 2000;
      std::size_t inside = 0;
      for (int i = 0; i < 2 * n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double x = -1.0 + (i + 0.5) / n;
          const double z = (j + 0.5) / n;
          const double rho2 = x * x + z * z;
          if (rho2 >= 0.16 && rho2 <= 1.0 && z >= inset && (is_half || x >= inset)) ++inside;
        }
      }
      const double counted = static_cast<double>(inside) / (static_cast<double>(n) * n);
      EXPECT_NEAR(sector_region_area_m2(region), counted, 2e-3) << inset << " " << is_half;
    }
  }
  // A region narrower than nothing is empty.
  EXPECT_EQ(sector_region_area_m2(quadrant(0.1, 0.2)), 0.0);
}

TEST(SphereBulkPorosity, SphereVolumeInsideCutAndOutside) {
  const SectorRegion region = quadrant(10.0, 1.0);
  const double r = 0.5;
  // Wholly inside: the sphere's volume; across the slab's top y = 1, its centre 0.2 above:
  // the cap below (exact).
  EXPECT_NEAR(sphere_volume_in_region(region, {5.0, 0.5, 5.0}, r), sphere_volume(r), 1e-15);
  EXPECT_NEAR(sphere_volume_in_region(region, {5.0, 1.2, 5.0}, r), cap_volume(r, 0.2), 1e-15);
  // Wholly outside: beyond a plane's inset, beyond the cylinder, above the slab.
  EXPECT_EQ(sphere_volume_in_region(region, {5.0, 0.5, 0.4}, r), 0.0);
  EXPECT_EQ(sphere_volume_in_region(region, {8.0, 0.5, 7.0}, r), 0.0);
  EXPECT_EQ(sphere_volume_in_region(region, {5.0, 1.6, 5.0}, r), 0.0);
  // Cut by a plane's inset z = 1 at e = 0.3 from the centre, inside or outside, and by both
  // planes through its centre: caps and a quarter, by quadrature (1e-4 of the sphere).
  const double tolerance = 1e-4 * sphere_volume(r);
  EXPECT_NEAR(sphere_volume_in_region(region, {5.0, 0.5, 1.3}, r),
              sphere_volume(r) - cap_volume(r, 0.3), tolerance);
  EXPECT_NEAR(sphere_volume_in_region(region, {5.0, 0.5, 0.7}, r), cap_volume(r, 0.3), tolerance);
  EXPECT_NEAR(sphere_volume_in_region(region, {1.0, 0.5, 1.0}, r), 0.25 * sphere_volume(r),
              tolerance);
  // Cut by the slab and the plane at once: the cap's half by symmetry (a vertical plane
  // through the centre halves the cap).
  EXPECT_NEAR(sphere_volume_in_region(region, {5.0, 1.2, 1.0}, r), 0.5 * cap_volume(r, 0.2),
              tolerance);
}

TEST(SphereBulkPorosity, SphereAcrossTheCylinderAsAcrossItsTangentPlane) {
  // Against a cylinder a thousand radii wide the sphere sees nearly its tangent plane: the
  // part inside is the cap's complement up to the curvature, O(r / R) = 1e-3.
  const double r = 1.0;
  const double radius = 1000.0;
  for (const SectorAxis axis : {SectorAxis::core, SectorAxis::mirror}) {
    const SectorRegion region{-5.0, 5.0, 0.0, radius, 0.0, 0.5 * pi, axis};
    const double rho = radius - 0.3;
    const Vec3 centre{rho * std::cos(0.7), 0.0, rho * std::sin(0.7)};
    EXPECT_NEAR(sphere_volume_in_region(region, centre, r), sphere_volume(r) - cap_volume(r, 0.3),
                2e-3 * sphere_volume(r));
  }
  // The inner circle of a periodic sector: inside it is outside the region.
  const SectorRegion annulus{-5.0, 5.0, 1000.0, 2000.0, 0.0, 0.1, SectorAxis::core};
  EXPECT_NEAR(sphere_volume_in_region(annulus, {999.7, 0.0, 0.0}, r), cap_volume(r, 0.3),
              2e-3 * sphere_volume(r));
}

TEST(SphereBulkPorosity, SimpleCubicLatticeIsOneMinusPiOverSix) {
  // Touching spheres of diameter d on a simple cubic lattice fill pi/6 of any region large
  // against d; a quadrant of 20 d with planes inset by 1.3 d, a slab of 7.4 d.
  const double d = 1e-3;
  SphereStore store;
  for (int i = 0; i < 24; ++i) {
    for (int j = 0; j < 12; ++j) {
      for (int k = 0; k < 24; ++k) {
        store.add({(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d}, 0.5 * d, 2500.0, 0, {}, {});
      }
    }
  }
  const SectorRegion region{1.7 * d, 9.1 * d, 0.0, 20.0 * d, 1.3 * d, 0.5 * pi, SectorAxis::mirror};
  EXPECT_NEAR(region_porosity(store, region), 1.0 - pi / 6.0, 5e-3);
  // An empty region has no porosity.
  EXPECT_TRUE(std::isnan(region_porosity(store, quadrant(1.0 * d, 2.0 * d))));
}

}  // namespace
}  // namespace hgmf::dem
