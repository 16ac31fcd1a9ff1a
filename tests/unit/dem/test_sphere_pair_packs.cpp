// The SIMD packs of the sphere pair stage (sphere_pair_packs.hpp) give every entry the bits
// of the scalar evaluation: here the scalar one is written out from the public pieces (the
// kinematics of sphere_force_stage.cpp, rotate_shear_into_tangent_plane, linear_pfc_contact)
// and compared, entry by entry, bit for bit, on a cluster of overlapping spheres with random
// velocities, spins and springs (sticking and sliding contacts, springs that turned a
// little and a lot, spheres apart), two materials, with and without the dashpot's tension
// cut-off, and in a periodic sector (entries through its faces, partners turned).  And the same
// through SphereSystem, against its own scalar loop: a cluster of three spheres alone (three
// entries: all in the scalar remainder) and beside far-away pairs that fill a pack (the cluster's
// entries then in the first pack) moves with the same bits.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/constants.hpp"
#include "dem/contact_history.hpp"
#include "dem/contact_law.hpp"
#include "dem/random.hpp"
#include "dem/simd.hpp"
#include "dem/spheres/periodic_sector.hpp"
#include "dem/spheres/sphere_cell_grid.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_contact_parameters.hpp"
#include "dem/spheres/sphere_pair_packs.hpp"
#include "dem/spheres/sphere_store.hpp"
#include "dem/spheres/sphere_system.hpp"

namespace hgmf::dem {
namespace {

struct EntryResult {
  Vec3 shear_N, force_N, owner_torque_N_m, partner_torque_N_m;
  double normal_force_N = 0.0;
  Vec3 partner_force_N;  ///< force_N in the partner's frame (its share)
};

// The scalar force stage's arithmetic for one entry (sphere_force_stage.cpp).
// In a periodic sector the owner sees the partner turned by R(s Theta) and the partner's
// torque is turned back.  GCC 12's straight-line vectoriser turned the turn's
// (c x - s z, s x + c z) into one fused vfmsubadd here despite -ffp-contract=off (seen in
// the object code; the library's objects have no fused instruction), which rounds once
// where the force stage rounds twice: it is kept off this reference.
[[gnu::optimize("no-tree-slp-vectorize")]] EntryResult scalar_entry(
    const SphereContactTable& table, const SphereStore& s, const double dt,
    const SpherePairList& list, const std::size_t e, const PeriodicSector* const sector = nullptr) {
  const std::uint32_t i = list.owner[e];
  const std::uint32_t j = list.partner[e];
  const double ri = s.radius_m[i];
  const double rj = s.radius_m[j];
  const int turns = list.turns[e];
  const AxialTurn turn = turns == 0 ? AxialTurn{} : sector->turn(turns);
  const auto seen = [&](const Vec3 v) { return turns == 0 ? v : turn(v); };
  const Vec3 centre_to_centre = seen(s.position_m[j]) - s.position_m[i];
  const double distance2 = norm2(centre_to_centre);
  const double reach = ri + rj;
  if (!(distance2 < reach * reach) || distance2 == 0.0) {
    // The zero force, turned into the partner's frame as any force (the sign of a zero).
    EntryResult apart;
    apart.partner_force_N = turns == 0 ? Vec3{} : turn.inverse()(Vec3{});
    return apart;
  }
  const double distance = std::sqrt(distance2);
  const Vec3 normal = centre_to_centre / distance;
  const double overlap = reach - distance;
  const double arm_i = ri - 0.5 * overlap;
  const double arm_j = rj - 0.5 * overlap;
  const Vec3 relative =
      (s.velocity_m_per_s[i] - seen(s.velocity_m_per_s[j])) +
      cross(arm_i * s.angular_velocity_rad_per_s[i] + arm_j * seen(s.angular_velocity_rad_per_s[j]),
            normal);
  const double approach = dot(relative, normal);
  const SphereContactKinematics state{overlap,
                                      normal,
                                      approach,
                                      relative - approach * normal,
                                      list.sqrt_effective_mass[e],
                                      rotate_shear_into_tangent_plane(list.shear_N[e], normal),
                                      dt};
  const SphereContactResult result = linear_pfc_contact(
      table.linear_pairs[s.material[i] * table.n_materials + s.material[j]], state);
  const Vec3 moment = cross(normal, result.force_on_i_N_per_m);
  return {result.shear_force_N_per_m,
          result.force_on_i_N_per_m,
          arm_i * moment,
          turns == 0 ? arm_j * moment : turn.inverse()(arm_j * moment),
          result.normal_force_N_per_m,
          turns == 0 ? result.force_on_i_N_per_m : turn.inverse()(result.force_on_i_N_per_m)};
}

void expect_same_bits(const Vec3 a, const Vec3 b, const std::size_t e) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.x), std::bit_cast<std::uint64_t>(b.x)) << "entry " << e;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.y), std::bit_cast<std::uint64_t>(b.y)) << "entry " << e;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.z), std::bit_cast<std::uint64_t>(b.z)) << "entry " << e;
}

// theta > 0: the spheres fill a periodic sector of that angle (rho from 0.6 to 2.8 mm, the
// faces' images in the search), so that many entries see their partner through a face.
void check_packs_against_scalar(const bool tension_cutoff, const double theta = 0.0) {
  Random random(29);
  const std::optional<PeriodicSector> sector =
      theta > 0.0 ? std::optional(make_periodic_sector(theta)) : std::nullopt;
  SphereStore spheres;
  const std::vector<SphereMaterial> materials{{1e5, 4e4, 0.3, 2600.0, 5e10, 0.25},
                                              {6e4, 3e4, 0.15, 7800.0, 2e11, 0.3}};
  // 400 spheres in a box of 2.2 mm: about 3 mm^3 of spheres in 10.6 mm^3, many overlapping.
  for (int k = 0; k < 400; ++k) {
    const double radius = random.uniform(1.3e-4, 1.6e-4);
    const auto material = static_cast<MaterialIndex>(k % 2);
    Vec3 position{random.uniform(0.0, 2.2e-3), random.uniform(0.0, 2.2e-3),
                  random.uniform(0.0, 2.2e-3)};
    if (sector) {
      // The same volume as an annular sector: rho^2 uniform, phi uniform in [0, Theta).
      const double rho = std::sqrt(random.uniform(0.6e-3 * 0.6e-3, 2.8e-3 * 2.8e-3));
      const double phi = random.uniform(0.0, theta);
      const double height =
          2.2e-3 * 2.2e-3 * 2.2e-3 / (0.5 * theta * (2.8e-3 * 2.8e-3 - 0.6e-3 * 0.6e-3));
      position = {rho * std::cos(phi), random.uniform(0.0, height), rho * std::sin(phi)};
    }
    const Vec3 velocity{random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2),
                        random.uniform(-0.2, 0.2)};
    const Vec3 spin{random.uniform(-500.0, 500.0), random.uniform(-500.0, 500.0),
                    random.uniform(-500.0, 500.0)};
    (void)spheres.add(position, radius, materials[material].density_kg_per_m3, material, velocity,
                      spin);
  }
  SphereCellGrid grid;
  SpherePairList list;
  const double reach = 2.0 * 1.6e-4 + 3e-5;
  if (sector) {
    SectorImages images;
    make_sector_images(*sector, spheres.position_m, reach, images);
    build_sphere_cell_grid(images.position_m, reach, grid);
    build_sphere_pair_list(spheres, grid, 3e-5, list, &*sector, &images);
  } else {
    build_sphere_cell_grid(spheres.position_m, reach, grid);
    build_sphere_pair_list(spheres, grid, 3e-5, list);
  }
  ASSERT_GT(list.n_entries(), 4 * SimdDouble::size());
  // Springs: none, small and tangent-ish, large (the cap slides), tilted out of the plane.
  for (std::size_t e = 0; e < list.n_entries(); ++e) {
    switch (e % 4) {
      case 0:
        list.shear_N[e] = {};
        break;
      case 1:
        list.shear_N[e] = {random.uniform(-1e-3, 1e-3), random.uniform(-1e-3, 1e-3), 0.0};
        break;
      case 2:
        list.shear_N[e] = {random.uniform(-5.0, 5.0), random.uniform(-5.0, 5.0), 1.0};
        break;
      default:
        list.shear_N[e] = {0.0, 0.0, random.uniform(-1e-2, 1e-2)};
        break;
    }
  }
  const SphereContactTable table =
      make_sphere_contact_table(materials, {}, DampingParams{0.0, 0.3, 0.2, tension_cutoff});
  const double dt = 1e-7;
  SpherePairList packed = list;
  const PeriodicSector* const faces = sector ? &*sector : nullptr;
  const std::size_t n_packed =
      evaluate_linear_sphere_pair_packs(table, spheres, dt, 2, packed, faces);
  EXPECT_EQ(n_packed, list.n_entries() - list.n_entries() % SimdDouble::size());
  std::size_t touching = 0;
  std::size_t sliding = 0;
  std::size_t through_faces = 0;
  for (std::size_t e = 0; e < n_packed; ++e) {
    const EntryResult one = scalar_entry(table, spheres, dt, list, e, faces);
    SCOPED_TRACE(::testing::Message() << "entry " << e << " turns " << int(list.turns[e]));
    {
      SCOPED_TRACE("shear");
      expect_same_bits(packed.shear_N[e], one.shear_N, e);
    }
    {
      SCOPED_TRACE("force");
      expect_same_bits(packed.force_N[e], one.force_N, e);
    }
    {
      SCOPED_TRACE("owner torque");
      expect_same_bits(packed.owner_torque_N_m[e], one.owner_torque_N_m, e);
    }
    // The partner's share sits in its partner row's slot (sphere_contact_lists.hpp).
    const SpherePairList::PartnerShare& share = packed.partner_share[packed.partner_slot[e]];
    EXPECT_EQ(packed.partner_entries[packed.partner_slot[e]], e);
    {
      SCOPED_TRACE("partner torque");
      expect_same_bits(share.torque_N_m, one.partner_torque_N_m, e);
    }
    {
      SCOPED_TRACE("partner force");
      expect_same_bits(share.force_on_owner_N, one.partner_force_N, e);
    }
    EXPECT_EQ(std::bit_cast<std::uint64_t>(packed.normal_force_N[e]),
              std::bit_cast<std::uint64_t>(one.normal_force_N))
        << "entry " << e;
    touching += one.normal_force_N > 0.0;
    sliding += one.normal_force_N > 0.0 && norm2(one.shear_N) < norm2(list.shear_N[e]) * 0.99;
    through_faces += one.normal_force_N > 0.0 && list.turns[e] != 0;
  }
  if (sector) {
    EXPECT_GE(through_faces, 10U);  // touching through a face, in the packs
  }
  // The sample covers what it should: contacts and gaps, sliding contacts.
  EXPECT_GT(touching, n_packed / 4);
  EXPECT_LT(touching, n_packed);
  EXPECT_GT(sliding, 10U);
}

TEST(SpherePairPacks, GiveTheScalarBitsWithTensionCutoff) { check_packs_against_scalar(true); }

TEST(SpherePairPacks, GiveTheScalarBitsWithoutTensionCutoff) { check_packs_against_scalar(false); }

TEST(SpherePairPacks, GiveTheScalarBitsThroughPeriodicFaces) {
  check_packs_against_scalar(true, pi / 3.0);
  check_packs_against_scalar(false, pi / 3.0);
  check_packs_against_scalar(true, pi);  // R(Theta) = R(-Theta): the turns modulo 2
}

// Three spheres pressed together and spinning, with friction, under no gravity; with
// `far_pairs`, that many more touching pairs 10 mm away along z (the grid orders the spheres
// by z first, so the cluster's spheres keep the lowest indices and its entries come first).
std::vector<double> cluster_after_steps(const int far_pairs) {
  SphereSettings settings;
  settings.damping = {0.0, 0.2, 0.1, false};
  settings.time_step_s = 5e-8;
  settings.neighbour_skin_m = 2e-5;
  settings.n_threads = 1;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material({1e5, 4e4, 0.3, 2600.0, 5e10, 0.25});
  system.add_sphere({0.0, 0.0, 0.0}, 1.5e-4, m, {0.05, 0.0, 0.01}, {0.0, 300.0, -200.0});
  system.add_sphere({2.9e-4, 0.3e-4, 0.0}, 1.5e-4, m, {-0.05, 0.02, 0.0}, {100.0, 0.0, 50.0});
  system.add_sphere({1.4e-4, 2.6e-4, 0.2e-4}, 1.5e-4, m, {0.0, -0.04, 0.0}, {0.0, -80.0, 0.0});
  for (int k = 0; k < far_pairs; ++k) {
    const Vec3 centre{1e-3 * k, 0.0, 1e-2};
    system.add_sphere(centre, 1.5e-4, m, {0.01, 0.0, 0.0});
    system.add_sphere(centre + Vec3{2.95e-4, 0.0, 0.0}, 1.5e-4, m, {-0.01, 0.0, 0.0});
  }
  system.step(3000);
  std::vector<double> state;
  const SphereStore& s = system.spheres();
  for (ParticleId id = 0; id < 3; ++id) {
    const std::size_t k = s.index_of_id[id];
    for (const Vec3 v : {s.position_m[k], s.velocity_m_per_s[k], s.angular_velocity_rad_per_s[k]}) {
      state.insert(state.end(), {v.x, v.y, v.z});
    }
  }
  return state;
}

TEST(SpherePairPacks, TheSystemGivesAContactTheSameBitsInAPackAsInTheScalarLoop) {
  const std::vector<double> alone = cluster_after_steps(0);
  const std::vector<double> in_a_pack = cluster_after_steps(static_cast<int>(SimdDouble::size()));
  ASSERT_EQ(alone.size(), in_a_pack.size());
  for (std::size_t k = 0; k < alone.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(alone[k]), std::bit_cast<std::uint64_t>(in_a_pack[k]))
        << "value " << k;
  }
  // The cluster did move (so the comparison is not of two unchanged states).
  EXPECT_NE(alone[0], 0.0);
}

}  // namespace
}  // namespace hgmf::dem
