// The sector's pure geometry: which turn brings a point back, the distance to a face, the
// images a pair search sees, and the ring loads a sector's forces stand for; and how a pair
// through a face is listed and its spring kept through a wrap and an owner swap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/spheres/periodic_sector.hpp"
#include "dem/spheres/sector_ring_loads.hpp"
#include "dem/spheres/sphere_cell_grid.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {
namespace {

Vec3 at(const double rho, const double phi, const double y = 0.0) {
  return {rho * std::cos(phi), y, rho * std::sin(phi)};
}

TEST(PeriodicSector, RefusesAnglesOutsideZeroToPi) {
  EXPECT_THROW((void)make_periodic_sector(0.0), InputError);
  EXPECT_THROW((void)make_periodic_sector(-0.1), InputError);
  EXPECT_THROW((void)make_periodic_sector(pi * 1.01), InputError);
  EXPECT_NO_THROW((void)make_periodic_sector(pi));
}

TEST(PeriodicSector, TurnsBringPointsBack) {
  const PeriodicSector sector = make_periodic_sector(pi / 3.0);
  EXPECT_EQ(turns_into_sector(sector, at(0.01, 0.2)), 0);
  EXPECT_EQ(turns_into_sector(sector, at(0.01, 0.0)), 0);  // face 0 is in
  EXPECT_EQ(turns_into_sector(sector, at(0.01, -0.01)), 1);
  EXPECT_EQ(turns_into_sector(sector, at(0.01, pi / 3.0 + 0.01)), -1);
  EXPECT_EQ(turns_into_sector(sector, {0.0, 0.3, 0.0}), 0);  // the axis is in
  // R(+Theta) moves phi to phi + Theta, keeping rho and y.
  const Vec3 turned = sector.forward(at(0.01, -0.01, 0.2));
  EXPECT_NEAR(std::atan2(turned.z, turned.x), pi / 3.0 - 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(turned.y, 0.2);
  EXPECT_NEAR(std::hypot(turned.x, turned.z), 0.01, 1e-17);
  // A half turn: the turns are counted modulo 2.
  const PeriodicSector half = make_periodic_sector(pi);
  EXPECT_EQ(half.normalised(-1), 1);
  EXPECT_EQ(half.normalised(2), 0);
  EXPECT_EQ(sector.normalised(-1), -1);
}

TEST(PeriodicSector, DistanceToTheFaces) {
  const double theta = pi / 4.0;
  const PeriodicSector sector = make_periodic_sector(theta);
  // rho sin(phi) to face 0 and rho sin(Theta - phi) to face Theta, for 0 <= phi <= Theta.
  EXPECT_NEAR(distance_to_face_m(sector, at(0.01, 0.1, 0.3), 0), 0.01 * std::sin(0.1), 1e-17);
  EXPECT_NEAR(distance_to_face_m(sector, at(0.01, 0.1, 0.3), 1), 0.01 * std::sin(theta - 0.1),
              1e-17);
  // Behind a face's edge (the axis) the distance is rho.
  EXPECT_NEAR(distance_to_face_m(sector, at(0.01, pi * 0.75), 0), 0.01, 1e-17);
}

TEST(PeriodicSector, ImagesOfSpheresNearAFace) {
  const double theta = pi / 6.0;
  const PeriodicSector sector = make_periodic_sector(theta);
  const std::vector<Vec3> positions{at(0.01, 0.01), at(0.01, theta / 2.0), at(0.01, theta - 0.01)};
  SectorImages images;
  make_sector_images(sector, positions, 2e-4, images);
  ASSERT_EQ(images.n_spheres, 3U);
  ASSERT_EQ(images.source.size(), 2U);  // the middle sphere is 2.6 mm from either face
  EXPECT_EQ(images.source[0], 0U);
  EXPECT_EQ(images.turns[0], 1);  // beyond face Theta
  EXPECT_NEAR(std::atan2(images.position_m[3].z, images.position_m[3].x), theta + 0.01, 1e-15);
  EXPECT_EQ(images.source[1], 2U);
  EXPECT_EQ(images.turns[1], -1);  // beyond face 0
  EXPECT_NEAR(std::atan2(images.position_m[4].z, images.position_m[4].x), -0.01, 1e-15);
  // A half turn makes one image of a sphere near both faces (R(pi) = R(-pi)).
  const PeriodicSector half = make_periodic_sector(pi);
  make_sector_images(half, std::vector<Vec3>{{1e-4, 0.0, 1e-5}}, 2e-4, images);
  EXPECT_EQ(images.source.size(), 1U);
}

TEST(SectorRingLoads, ScaleByTheSectorsShareOfTheRing) {
  // A sector of 30 deg holds 1/12 of the ring: its forces stand for 12 times as much.
  const std::vector<CylindricalForce> forces{{1.0, -2.0, 0.5}, {0.0, 3.0, 0.0}};
  const std::vector<RingLoad> loads = sector_ring_loads(forces, pi / 6.0);
  ASSERT_EQ(loads.size(), 2U);
  EXPECT_NEAR(loads[0].radial_N, 12.0, 1e-13);
  EXPECT_NEAR(loads[0].axial_N, -24.0, 1e-13);
  EXPECT_NEAR(loads[0].hoop_N, 6.0, 1e-13);
  EXPECT_NEAR(loads[1].axial_N, 36.0, 1e-13);
  EXPECT_EQ(sector_ring_loads(forces, 2.0 * pi)[1].axial_N, 3.0);  // the whole ring
  EXPECT_THROW((void)sector_ring_loads(forces, 0.0), InputError);
  EXPECT_THROW((void)sector_ring_loads(forces, 7.0), InputError);
}

}  // namespace
}  // namespace hgmf::dem

namespace hgmf::dem {
namespace {

// Two spheres touching through face Theta: sphere 0 just inside it, sphere 1 just inside
// face 0; the owner (0) sees its partner's image R(+Theta) x_1.
struct TwoAcrossAFace {
  PeriodicSector sector = make_periodic_sector(pi / 3.0);
  SphereStore spheres;
  SpherePairList pairs;
  TwoAcrossAFace() {
    const double r = 1.5e-4;
    const double rho = 0.01;
    const double half_gap_angle = 0.99 * r / rho;  // touching, 1 % overlap
    spheres.add(at(rho, sector.angle_rad - half_gap_angle), r, 2500.0, 0, {}, {});
    spheres.add(at(rho, half_gap_angle), r, 2500.0, 0, {}, {});
    build(pairs);
  }
  void build(SpherePairList& list) const {
    SectorImages images;
    make_sector_images(sector, spheres.position_m, 3.2e-4, images);
    SphereCellGrid grid;
    build_sphere_cell_grid(images.position_m, 3.2e-4, grid);
    build_sphere_pair_list(spheres, grid, 2e-5, list, &sector, &images);
  }
};

TEST(PeriodicSectorHistory, APairThroughAFaceIsOneEntryWithItsTurns) {
  const TwoAcrossAFace two;
  ASSERT_EQ(two.pairs.n_entries(), 1U);
  EXPECT_EQ(two.pairs.owner[0], 0U);
  EXPECT_EQ(two.pairs.partner[0], 1U);
  EXPECT_EQ(two.pairs.turns[0], 1);
}

TEST(PeriodicSectorHistory, AWrapTurnsTheOwnersSpring) {
  // Sphere 0 leaves through face Theta and comes back turned by R(-Theta): the pair becomes
  // direct (turns 1 + w_0 - w_1 = 0) and the spring, in sphere 0's frame, turns with it.
  TwoAcrossAFace two;
  const Vec3 spring{1e-3, 2e-3, -4e-3};
  two.pairs.shear_N[0] = spring;
  const std::int8_t wraps[] = {-1, 0};
  two.spheres.position_m[0] = two.sector.turn(-1)(two.spheres.position_m[0]);
  SphereWallList no_walls;
  SphereWallList* const wall_lists[] = {&no_walls};
  turn_history_with_wraps(two.sector, wraps, two.pairs, wall_lists);
  EXPECT_EQ(two.pairs.turns[0], 0);
  const Vec3 turned = two.sector.turn(-1)(spring);
  EXPECT_EQ(two.pairs.shear_N[0], turned);
  SpherePairList rebuilt;
  two.build(rebuilt);
  const std::vector<ParticleId> ids = two.spheres.id;
  transfer_sphere_pair_history(two.pairs, ids, two.spheres, rebuilt, &two.sector);
  ASSERT_EQ(rebuilt.n_entries(), 1U);
  EXPECT_EQ(rebuilt.turns[0], 0);
  EXPECT_EQ(rebuilt.shear_N[0], turned);
}

TEST(PeriodicSectorHistory, ASwapFindsThePairThroughTheOtherImage) {
  // The spheres trade indices (a reorder): the new owner is the old partner, which sees the
  // old owner's image R(-Theta) x_0; the spring is the force on it in its frame,
  // -R(-Theta) of the old one.
  TwoAcrossAFace two;
  const Vec3 spring{1e-3, 2e-3, -4e-3};
  two.pairs.shear_N[0] = spring;
  const std::vector<ParticleId> old_ids = two.spheres.id;
  const std::uint32_t swap[] = {1, 0};
  two.spheres.permute(swap);
  SpherePairList rebuilt;
  two.build(rebuilt);
  ASSERT_EQ(rebuilt.n_entries(), 1U);
  EXPECT_EQ(rebuilt.turns[0], -1);
  transfer_sphere_pair_history(two.pairs, old_ids, two.spheres, rebuilt, &two.sector);
  EXPECT_EQ(rebuilt.shear_N[0], -two.sector.turn(-1)(spring));
}

}  // namespace
}  // namespace hgmf::dem
