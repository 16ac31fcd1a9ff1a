#include "dem/spheres/sphere_force_stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <variant>

#include "dem/contact_history.hpp"
#include "dem/segment_force.hpp"
#include "dem/spheres/sphere_pair_packs.hpp"
#include "dem/spheres/sphere_wall_packs.hpp"

namespace hgmf::dem {

namespace {

// The laws, one per model, as the loops call them: parameters looked up per contact.
struct LinearSphereLaw {
  const SphereContactTable& table;
  [[nodiscard]] SphereContactResult pair(const MaterialIndex a, const MaterialIndex b,
                                         double /*ri*/, double /*rj*/,
                                         const SphereContactKinematics& state) const noexcept {
    return linear_pfc_contact(table.linear_pairs[a * table.n_materials + b], state);
  }
  [[nodiscard]] SphereContactResult wall(const MaterialIndex a, const std::size_t w,
                                         double /*radius*/,
                                         const SphereContactKinematics& state) const noexcept {
    return linear_pfc_contact(table.linear_walls[a * table.n_walls + w], state);
  }
};

struct HertzSphereLaw {
  const SphereContactTable& table;
  [[nodiscard]] SphereContactResult pair(const MaterialIndex a, const MaterialIndex b,
                                         const double ri, const double rj,
                                         const SphereContactKinematics& state) const noexcept {
    HertzMindlinParams params = table.hertz_pairs[a * table.n_materials + b];
    params.effective_radius_m = ri * rj / (ri + rj);
    return hertz_mindlin_contact(params, state);
  }
  [[nodiscard]] SphereContactResult wall(const MaterialIndex a, const std::size_t w,
                                         const double radius,
                                         const SphereContactKinematics& state) const noexcept {
    HertzMindlinParams params = table.hertz_walls[a * table.n_walls + w];
    params.effective_radius_m = radius;  // a sphere against a plane: R* = r
    return hertz_mindlin_contact(params, state);
  }
};

template <class Law>
void evaluate_pairs(const Law& law, const SphereStore& s, const PeriodicSector* const sector,
                    const double dt, const int n_threads, SpherePairList& list) {
  const auto m = static_cast<std::int64_t>(list.n_entries());
  // The linear law takes the whole packs SIMD-wide, with the same bits (sphere_pair_packs.hpp);
  // this loop does the rest (fewer than a pack's width of entries: no threads for them).  A
  // change to this loop's arithmetic must be made there too: test_sphere_pair_packs.cpp
  // compares a contact's motion in a pack and here, bit for bit.  The packs turn a partner's
  // periodic image as this loop does.
  std::int64_t first = 0;
  if constexpr (std::is_same_v<Law, LinearSphereLaw>) {
    first = static_cast<std::int64_t>(
        evaluate_linear_sphere_pair_packs(law.table, s, dt, n_threads, list, sector));
  }
#pragma omp parallel for schedule(static) num_threads(n_threads) if (m - first > 4096)
  for (std::int64_t k = first; k < m; ++k) {
    const auto e = static_cast<std::size_t>(k);
    const std::uint32_t i = list.owner[e];
    const std::uint32_t j = list.partner[e];
    const double ri = s.radius_m[i];
    const double rj = s.radius_m[j];
    // The partner as the owner sees it: itself, or its image turned by R(s Theta).
    const int turns = list.turns[e];
    const AxialTurn turn = turns == 0 ? AxialTurn{} : sector->turn(turns);
    const Vec3 position_j = turns == 0 ? s.position_m[j] : turn(s.position_m[j]);
    const Vec3 velocity_j = turns == 0 ? s.velocity_m_per_s[j] : turn(s.velocity_m_per_s[j]);
    const Vec3 spin_j =
        turns == 0 ? s.angular_velocity_rad_per_s[j] : turn(s.angular_velocity_rad_per_s[j]);
    const Vec3 centre_to_centre = position_j - s.position_m[i];
    const double distance2 = norm2(centre_to_centre);
    const double reach = ri + rj;
    if (!(distance2 < reach * reach) || distance2 == 0.0) {
      // Apart (a lost contact's history ends), or coincident centres (no normal).
      list.shear_N[e] = Vec3{};
      list.force_N[e] = Vec3{};
      list.normal_force_N[e] = 0.0;
      list.owner_torque_N_m[e] = Vec3{};
      // What the gather subtracted before the shares: the stored zero, turned (style R6).
      list.partner_share[list.partner_slot[e]] = {turns == 0 ? Vec3{} : turn.inverse()(Vec3{}),
                                                  Vec3{}};
      continue;
    }
    const double distance = std::sqrt(distance2);
    const Vec3 normal = centre_to_centre / distance;
    const double overlap = reach - distance;
    // Contact point in the middle of the overlap (PFC): lever arms r - delta/2.
    const double arm_i = ri - 0.5 * overlap;
    const double arm_j = rj - 0.5 * overlap;
    // Contact-point velocity of i minus j's: v_i + w_i x (a_i n) - (v_j + w_j x (-a_j n)).
    const Vec3 relative = (s.velocity_m_per_s[i] - velocity_j) +
                          cross(arm_i * s.angular_velocity_rad_per_s[i] + arm_j * spin_j, normal);
    const double approach = dot(relative, normal);
    const SphereContactKinematics state{overlap,
                                        normal,
                                        approach,
                                        relative - approach * normal,
                                        list.sqrt_effective_mass[e],
                                        rotate_shear_into_tangent_plane(list.shear_N[e], normal),
                                        dt};
    const SphereContactResult result = law.pair(s.material[i], s.material[j], ri, rj, state);
    list.shear_N[e] = result.shear_force_N_per_m;
    list.force_N[e] = result.force_on_i_N_per_m;
    list.normal_force_N[e] = result.normal_force_N_per_m;
    // i's lever arm is a_i n, j's is -a_j n and j takes -F: both torques are a n x F.
    const Vec3 moment = cross(normal, result.force_on_i_N_per_m);
    list.owner_torque_N_m[e] = arm_i * moment;
    // The partner's share in its own frame: R(-s Theta) of the owner's vectors.
    list.partner_share[list.partner_slot[e]] = {
        turns == 0 ? result.force_on_i_N_per_m : turn.inverse()(result.force_on_i_N_per_m),
        turns == 0 ? arm_j * moment : turn.inverse()(arm_j * moment)};
  }
}

// The geometry of a wall entry: the one question a wall answers (style R3).
struct WallTouch {
  Vec3 normal;  ///< from the sphere towards the wall
  double overlap_m;
  Vec3 wall_velocity_m_per_s;
  double parameter;
  bool counts;  ///< touching, and this entry's segment owns the contact
};

struct PlaneGeometry {
  std::span<const PlaneWall> walls;
  [[nodiscard]] WallTouch operator()(const SphereWallList& list, const std::size_t e,
                                     const Vec3 centre, const double radius) const noexcept {
    const PlaneWall& wall = walls[list.wall[e]];
    const double overlap = radius - plane_distance_m(wall, centre);
    return {-wall.unit_normal, overlap, wall.velocity_m_per_s, 0.0, overlap > 0.0};
  }
  [[nodiscard]] std::size_t table_wall(const std::size_t w) const noexcept { return w; }
};

struct RevolvedGeometry {
  std::span<const RevolvedWall> walls;
  std::size_t first_table_wall;  ///< the revolved walls follow the planes in the table
  [[nodiscard]] WallTouch operator()(const SphereWallList& list, const std::size_t e,
                                     const Vec3 centre, const double radius) const {
    const RevolvedWall& wall = walls[list.wall[e]];
    const Wall& profile = wall.profile;
    const RevolvedWallContact c = revolved_wall_contact(profile, list.segment[e], centre, radius);
    return {c.normal, c.overlap_m, c.wall_velocity_m_per_s, c.parameter,
            profile.active && c.overlap_m > 0.0 && c.owned};
  }
  [[nodiscard]] std::size_t table_wall(const std::size_t w) const noexcept {
    return first_table_wall + w;
  }
};

template <class Law, class Geometry>
void evaluate_walls(const Law& law, const SphereStore& s, const Geometry& geometry, const double dt,
                    const int n_threads, SphereWallList& list) {
  const auto m = static_cast<std::int64_t>(list.n_entries());
  // The linear law on planes takes the whole packs SIMD-wide, with the same bits
  // (sphere_wall_packs.hpp); a change to this loop's arithmetic must be made there too
  // (test_sphere_wall_packs.cpp compares them bit for bit).
  std::int64_t first = 0;
  if constexpr (std::is_same_v<Law, LinearSphereLaw> && std::is_same_v<Geometry, PlaneGeometry>) {
    first = static_cast<std::int64_t>(
        evaluate_linear_plane_wall_packs(law.table, s, geometry.walls, dt, n_threads, list));
  }
  // Wall contacts are few (the boundary layer): threads pay off only for many of them.
#pragma omp parallel for schedule(static) num_threads(n_threads) if (m - first > 4096)
  for (std::int64_t k = first; k < m; ++k) {
    const auto e = static_cast<std::size_t>(k);
    const std::uint32_t p = list.sphere[e];
    const double radius = s.radius_m[p];
    const WallTouch touch = geometry(list, e, s.position_m[p], radius);
    list.parameter[e] = touch.parameter;
    if (!touch.counts) {
      list.shear_N[e] = Vec3{};
      list.force_N[e] = Vec3{};
      list.normal_force_N[e] = 0.0;
      list.torque_N_m[e] = Vec3{};
      continue;
    }
    const Vec3 normal = touch.normal;
    const double overlap = touch.overlap_m;
    const double arm = radius - 0.5 * overlap;
    const Vec3 relative = s.velocity_m_per_s[p] +
                          cross(arm * s.angular_velocity_rad_per_s[p], normal) -
                          touch.wall_velocity_m_per_s;
    const double approach = dot(relative, normal);
    const SphereContactKinematics state{overlap,
                                        normal,
                                        approach,
                                        relative - approach * normal,
                                        std::sqrt(s.mass_kg[p]),
                                        rotate_shear_into_tangent_plane(list.shear_N[e], normal),
                                        dt};
    const SphereContactResult result =
        law.wall(s.material[p], geometry.table_wall(list.wall[e]), radius, state);
    list.shear_N[e] = result.shear_force_N_per_m;
    list.force_N[e] = result.force_on_i_N_per_m;
    list.normal_force_N[e] = result.normal_force_N_per_m;
    list.torque_N_m[e] = arm * cross(normal, result.force_on_i_N_per_m);
  }
}

// Gathers each sphere's force in the fixed order and integrates it.
double gather_and_integrate(const IntegrationParamsOf<Vec3>& integration,
                            const LocalDampingFrame damping_frame, const int n_threads,
                            const SpherePairList& pairs, const SphereWallList& plane_contacts,
                            const SphereWallList& revolved_contacts, SphereStore& s) {
  const auto n = static_cast<std::int64_t>(s.size());
  // The lists' arrays as pointers, read once: through the lists (and a loop over the two wall
  // lists) GCC reloaded them for every sphere, a seventh of this loop's time (perf).
  const std::uint32_t* const partner_offset = pairs.partner_offset.data();
  const SpherePairList::PartnerShare* const share = pairs.partner_share.data();
  const std::uint32_t* const offset = pairs.offset.data();
  const Vec3* const pair_force = pairs.force_N.data();
  const Vec3* const pair_torque = pairs.owner_torque_N_m.data();
  const std::uint32_t* const plane_offset = plane_contacts.offset.data();
  const Vec3* const plane_force = plane_contacts.force_N.data();
  const Vec3* const plane_torque = plane_contacts.torque_N_m.data();
  const std::uint32_t* const revolved_offset = revolved_contacts.offset.data();
  const Vec3* const revolved_force = revolved_contacts.force_N.data();
  const Vec3* const revolved_torque = revolved_contacts.torque_N_m.data();
  double max_displacement2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(n_threads) reduction(max : max_displacement2)
  for (std::int64_t k = 0; k < n; ++k) {
    const auto p = static_cast<std::size_t>(k);
    Vec3 force = s.mass_kg[p] * integration.gravity_m_per_s2;
    Vec3 torque{};
    // The entries where p is the partner, in entry order, their shares in one sweep.
    for (std::uint32_t t = partner_offset[p]; t < partner_offset[p + 1]; ++t) {
      force -= share[t].force_on_owner_N;
      torque += share[t].torque_N_m;
    }
    for (std::uint32_t e = offset[p]; e < offset[p + 1]; ++e) {
      force += pair_force[e];
      torque += pair_torque[e];
    }
    for (std::uint32_t e = plane_offset[p]; e < plane_offset[p + 1]; ++e) {
      force += plane_force[e];
      torque += plane_torque[e];
    }
    for (std::uint32_t e = revolved_offset[p]; e < revolved_offset[p + 1]; ++e) {
      force += revolved_force[e];
      torque += revolved_torque[e];
    }
    const ParticleMotionOf<Vec3, Vec3> moved =
        advance_sphere(integration, damping_frame,
                       ParticleMotionOf<Vec3, Vec3>{s.position_m[p], s.velocity_m_per_s[p],
                                                    s.angular_velocity_rad_per_s[p]},
                       force, torque, s.inv_mass_per_kg[p], s.inv_inertia_per_kg_m2[p]);
    s.force_N[p] = force;
    s.torque_N_m[p] = torque;
    s.position_m[p] = moved.position_m;
    s.velocity_m_per_s[p] = moved.velocity_m_per_s;
    s.angular_velocity_rad_per_s[p] = moved.spin_rad_per_s;
    max_displacement2 =
        std::max(max_displacement2, norm2(moved.position_m - s.position_at_build_m[p]));
  }
  return max_displacement2;
}

void sum_plane_forces(const SphereWallList& list, const std::span<PlaneWall> walls) {
  for (PlaneWall& wall : walls) {
    wall.force_N = {};
    wall.n_contacts = 0;
  }
  for (std::size_t e = 0; e < list.n_entries(); ++e) {
    if (list.normal_force_N[e] <= 0.0 && list.force_N[e] == Vec3{}) continue;
    PlaneWall& wall = walls[list.wall[e]];
    wall.force_N -= list.force_N[e];
    ++wall.n_contacts;
  }
}

// Each contact's force on the wall in its own cylindrical frame, split (1 - t, t) between
// its segment's vertices (an arc's: its two ends), as the 2D walls do.
void sum_revolved_forces(const SphereWallList& list, const SphereStore& s,
                         const std::span<RevolvedWall> walls) {
  for (RevolvedWall& wall : walls) {
    wall.force = {};
    wall.n_contacts = 0;
    wall.segment_force.assign(wall.profile.n_segments(), {});
    wall.vertex_force.assign(n_profile_vertices(wall.profile), {});
  }
  for (std::size_t e = 0; e < list.n_entries(); ++e) {
    if (list.normal_force_N[e] <= 0.0 && list.force_N[e] == Vec3{}) continue;
    RevolvedWall& wall = walls[list.wall[e]];
    const CylindricalForce on_wall =
        cylindrical_components(meridian_point(s.position_m[list.sphere[e]]), -list.force_N[e]);
    wall.force += on_wall;
    ++wall.n_contacts;
    add_segment_force(wall.segment_force, wall.vertex_force, list.segment[e], list.parameter[e],
                      on_wall);
  }
}

}  // namespace

double step_sphere_forces_and_motion(const ContactModel& model, const SphereContactTable& table,
                                     const IntegrationParamsOf<Vec3>& integration,
                                     const LocalDampingFrame damping_frame, const int n_threads,
                                     const PeriodicSector* const sector, const SphereWalls& walls,
                                     SphereStore& spheres, const SphereContacts& contacts) {
  const double dt = integration.time_step_s;
  const PlaneGeometry planes{walls.planes};
  const RevolvedGeometry revolved{walls.revolved, walls.planes.size()};
  const auto evaluate = [&](const auto& law) {
    evaluate_pairs(law, spheres, sector, dt, n_threads, contacts.pairs);
    evaluate_walls(law, spheres, planes, dt, n_threads, contacts.planes);
    evaluate_walls(law, spheres, revolved, dt, n_threads, contacts.revolved);
  };
  std::visit(
      [&](const auto& chosen) {
        using Chosen = std::decay_t<decltype(chosen)>;
        if constexpr (std::is_same_v<Chosen, HertzMindlinModel>) {
          evaluate(HertzSphereLaw{table});
        } else {
          evaluate(LinearSphereLaw{table});
        }
      },
      model);
  sum_plane_forces(contacts.planes, walls.planes);
  sum_revolved_forces(contacts.revolved, spheres, walls.revolved);
  return gather_and_integrate(integration, damping_frame, n_threads, contacts.pairs,
                              contacts.planes, contacts.revolved, spheres);
}

}  // namespace hgmf::dem
