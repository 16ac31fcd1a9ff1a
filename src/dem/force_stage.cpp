#include "dem/force_stage.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem/contact_history.hpp"

namespace hgmf::dem {

namespace {

// Per-law glue between the material tables and the pure contact functions.
struct LinearKernel {
  const ContactParameterTable& table;
  ContactResult pair(const std::size_t mi, const std::size_t mj, double /*radius_i*/,
                     double /*radius_j*/, const ContactKinematics& state) const noexcept {
    return linear_pfc_contact(table.linear_pair(mi, mj), state);
  }
  ContactResult wall(const std::size_t mi, double /*radius*/, const WallMaterial& wall_material,
                     const ContactKinematics& state) const noexcept {
    return linear_pfc_contact(prepare_linear_contact(linear_wall_params(
                                  table.materials[mi], wall_material, table.damping)),
                              state);
  }
};

struct HertzKernel {
  const ContactParameterTable& table;
  ContactResult pair(const std::size_t mi, const std::size_t mj, const double radius_i,
                     const double radius_j, const ContactKinematics& state) const noexcept {
    HertzMindlinParams params = table.hertz_pair(mi, mj);
    params.effective_radius_m = radius_i * radius_j / (radius_i + radius_j);
    return hertz_mindlin_contact(params, state);
  }
  ContactResult wall(const std::size_t mi, const double radius, const WallMaterial& wall_material,
                     const ContactKinematics& state) const noexcept {
    return hertz_mindlin_contact(
        hertz_wall_params(table.materials[mi], wall_material, radius, table.damping), state);
  }
};

// Raw views of the arrays the pair loop streams through (hoisted out of the loops).
struct PairArrays {
  Vec2* position;
  Vec2* velocity;
  double* spin;
  Vec2* net_force;
  double* net_torque;
  const double* radius;
  const double* mass;
  const double* inv_mass;
  const double* inv_inertia;
  const MaterialIndex* material;
  const Vec2* at_build;
  const std::uint32_t* offset;
  const std::uint32_t* partner;
  const std::uint32_t* reverse_offset;
  const std::uint32_t* reverse_entry;
  const double* sqrt_mass;
  double* shear;
  Vec2* force;
  double* normal_force;
  double* torque_i;
  double* torque_j;
  const std::uint32_t* wall_offset;
  const Vec2* wall_force;
  const double* wall_torque;
};

// The moving particle i of a pair evaluation, loaded once per particle.
struct FirstBody {
  Vec2 position;
  Vec2 velocity;
  double spin;
  double radius;
  MaterialIndex material;
};

struct PairContribution {
  Vec2 force_on_i;
  double torque_i;
  double torque_j;
};

// Evaluates one pair entry: geometry, kinematics, the law, the history update.  Returns
// false when the disks do not touch (the entry is then cleared).
template <class Kernel>
inline bool evaluate_pair(const Kernel& kernel, const PairArrays& a, const double time_step_s,
                          const FirstBody& body, const std::uint32_t e, PairContribution& out) {
  const std::uint32_t j = a.partner[e];
  const double rj = a.radius[j];
  const Vec2 offset_ij = a.position[j] - body.position;
  const double reach = body.radius + rj;
  const double distance2 = norm2(offset_ij);
  if (distance2 >= reach * reach) {
    a.shear[e] = 0.0;  // contact lost: its history ends
    a.force[e] = Vec2{};
    a.normal_force[e] = 0.0;
    return false;
  }
  const double distance = std::sqrt(distance2);
  const Vec2 normal = offset_ij * (1.0 / distance);
  const double overlap = reach - distance;
  // Contact point in the middle of the overlap (PFC): lever arms r - delta/2.
  const double arm_i = body.radius - 0.5 * overlap;
  const double arm_j = rj - 0.5 * overlap;
  const Vec2 tangent = perp(normal);
  const Vec2 relative =
      body.velocity - a.velocity[j] + (body.spin * arm_i + a.spin[j] * arm_j) * tangent;
  const double approach = dot(relative, normal);
  const ContactKinematics state{overlap,        normal,
                                approach,       relative - approach * normal,
                                a.sqrt_mass[e], a.shear[e] * tangent,
                                time_step_s};
  const ContactResult result = kernel.pair(body.material, a.material[j], body.radius, rj, state);
  a.shear[e] = dot(result.shear_force_N_per_m, tangent);
  a.force[e] = result.force_on_i_N_per_m;
  a.normal_force[e] = result.normal_force_N_per_m;
  const double lever = cross(normal, result.force_on_i_N_per_m);
  out = {result.force_on_i_N_per_m, arm_i * lever, arm_j * lever};
  return true;
}

template <class Kernel>
double pair_loop_and_integrate(const Kernel kernel, const IntegrationParams& integration,
                               const int n_threads, ParticleStore& particles, PairList& list,
                               const WallContactList& wall_contacts) {
  const std::size_t n = particles.size();
  const PairArrays a{particles.position_m.data(),
                     particles.velocity_m_per_s.data(),
                     particles.spin_rad_per_s.data(),
                     particles.force_N_per_m.data(),
                     particles.torque_N.data(),
                     particles.radius_m.data(),
                     particles.mass_kg_per_m.data(),
                     particles.inv_mass_m_per_kg.data(),
                     particles.inv_inertia.data(),
                     particles.material.data(),
                     particles.position_at_build_m.data(),
                     list.offset.data(),
                     list.partner.data(),
                     list.reverse_offset.data(),
                     list.reverse_entry.data(),
                     list.sqrt_effective_mass.data(),
                     list.shear_N_per_m.data(),
                     list.force_N_per_m.data(),
                     list.normal_force_N_per_m.data(),
                     list.torque_i_N.data(),
                     list.torque_j_N.data(),
                     wall_contacts.offset.data(),
                     wall_contacts.force_N_per_m.data(),
                     wall_contacts.torque_N.data()};
  const double dt = integration.time_step_s;
  double max_displacement2 = 0.0;
#pragma omp parallel num_threads(n_threads) reduction(max : max_displacement2)
  {
    const auto n_blocks = static_cast<std::size_t>(omp_get_num_threads());
    const auto block = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t begin = block * n / n_blocks;
    const std::size_t end = (block + 1) * n / n_blocks;
    PairContribution contribution{};
    if (n_blocks > 1) {
      // Phase A: contacts reaching into a later block.
      for (std::size_t i = begin; i < end; ++i) {
        const FirstBody body{a.position[i], a.velocity[i], a.spin[i], a.radius[i], a.material[i]};
        for (std::uint32_t e = a.offset[i]; e < a.offset[i + 1]; ++e) {
          if (a.partner[e] < end) continue;
          if (!evaluate_pair(kernel, a, dt, body, e, contribution)) contribution = {};
          a.torque_i[e] = contribution.torque_i;
          a.torque_j[e] = contribution.torque_j;
        }
      }
#pragma omp barrier
    }
    // Phase B.  Start: gravity, then what earlier blocks sent (the first reverse entries).
    const std::uint32_t first_entry_of_block = a.offset[begin];
    for (std::size_t p = begin; p < end; ++p) {
      Vec2 force = a.mass[p] * integration.gravity_m_per_s2;
      double torque = 0.0;
      if (n_blocks > 1) {
        for (std::uint32_t k = a.reverse_offset[p]; k < a.reverse_offset[p + 1]; ++k) {
          const std::uint32_t e = a.reverse_entry[k];
          if (e >= first_entry_of_block) break;  // entries of this block come later
          force -= a.force[e];
          torque += a.torque_j[e];
        }
      }
      a.net_force[p] = force;
      a.net_torque[p] = torque;
    }
    for (std::size_t i = begin; i < end; ++i) {
      const FirstBody body{a.position[i], a.velocity[i], a.spin[i], a.radius[i], a.material[i]};
      Vec2 force_i = a.net_force[i];
      double torque_i = a.net_torque[i];
      for (std::uint32_t e = a.offset[i]; e < a.offset[i + 1]; ++e) {
        const std::uint32_t j = a.partner[e];
        if (j >= end) {  // evaluated in phase A
          force_i += a.force[e];
          torque_i += a.torque_i[e];
          continue;
        }
        if (!evaluate_pair(kernel, a, dt, body, e, contribution)) continue;
        force_i += contribution.force_on_i;
        torque_i += contribution.torque_i;
        a.net_force[j] -= contribution.force_on_i;
        a.net_torque[j] += contribution.torque_j;
      }
      for (std::uint32_t e = a.wall_offset[i]; e < a.wall_offset[i + 1]; ++e) {
        force_i += a.wall_force[e];
        torque_i += a.wall_torque[e];
      }
      a.net_force[i] = force_i;
      a.net_torque[i] = torque_i;
      // Particle i is complete and nothing later in this block reads it: integrate it.
      const ParticleMotion moved =
          advance_particle(integration, {body.position, body.velocity, body.spin}, force_i,
                           torque_i, a.inv_mass[i], a.inv_inertia[i]);
      a.position[i] = moved.position_m;
      a.velocity[i] = moved.velocity_m_per_s;
      a.spin[i] = moved.spin_rad_per_s;
      max_displacement2 = std::max(max_displacement2, norm2(moved.position_m - a.at_build[i]));
    }
  }
  return max_displacement2;
}

template <class Kernel>
void wall_loop(const Kernel kernel, const ParticleStore& particles, const double time_step_s,
               const int n_threads, const std::span<const Wall> walls, WallContactList& list) {
  const std::size_t m = list.n_entries();
  // Wall contacts are few (the boundary layer): threads only pay off for many of them.
#pragma omp parallel for schedule(static) num_threads(n_threads) if (m > 4096)
  for (std::size_t e = 0; e < m; ++e) {
    const std::uint32_t p = list.particle[e];
    const Wall& wall = walls[list.wall[e]];
    const Vec2 centre = particles.position_m[p];
    const double radius = particles.radius_m[p];
    const WallPoint closest = wall_closest_point(wall, list.segment[e], centre);
    const ContactGeometry geometry = disk_point_geometry(centre, radius, closest.point_m);
    list.contact_point_m[e] = closest.point_m;
    list.parameter[e] = closest.parameter;
    if (!wall.active || geometry.overlap_m <= 0.0 ||
        !wall_segment_owns_contact(wall, list.segment[e], centre, closest.parameter)) {
      list.shear_N_per_m[e] = Vec2{};
      list.force_N_per_m[e] = Vec2{};
      list.normal_force_N_per_m[e] = 0.0;
      list.torque_N[e] = 0.0;
      continue;
    }
    const Vec2 normal = geometry.normal;
    const double arm = radius - 0.5 * geometry.overlap_m;
    const Vec2 relative = particles.velocity_m_per_s[p] +
                          particles.spin_rad_per_s[p] * arm * perp(normal) -
                          closest.velocity_m_per_s;
    const double approach = dot(relative, normal);
    const ContactKinematics state{geometry.overlap_m,
                                  normal,
                                  approach,
                                  relative - approach * normal,
                                  std::sqrt(particles.mass_kg_per_m[p]),
                                  rotate_shear_into_tangent_plane(list.shear_N_per_m[e], normal),
                                  time_step_s};
    const ContactResult result = kernel.wall(particles.material[p], radius, wall.material, state);
    list.shear_N_per_m[e] = result.shear_force_N_per_m;
    list.force_N_per_m[e] = result.force_on_i_N_per_m;
    list.normal_force_N_per_m[e] = result.normal_force_N_per_m;
    list.torque_N[e] = arm * cross(normal, result.force_on_i_N_per_m);
  }
}

void accumulate_wall_results(const WallContactList& list, const std::span<Wall> walls) {
  for (Wall& wall : walls) {
    wall.force_N_per_m = {};
    wall.n_contacts = 0;
    wall.segment_force_N_per_m.assign(wall.n_segments(), Vec2{});
    wall.vertex_force_N_per_m.assign(wall.shape == WallShape::arc ? 2 : wall.vertices_m.size(),
                                     Vec2{});
  }
  for (std::size_t e = 0; e < list.n_entries(); ++e) {
    if (list.normal_force_N_per_m[e] <= 0.0 && list.force_N_per_m[e] == Vec2{}) continue;
    Wall& wall = walls[list.wall[e]];
    const Vec2 on_wall = -list.force_N_per_m[e];
    const std::size_t s = list.segment[e];
    const double t = list.parameter[e];
    wall.force_N_per_m += on_wall;
    ++wall.n_contacts;
    wall.segment_force_N_per_m[s] += on_wall;
    wall.vertex_force_N_per_m[s] += (1.0 - t) * on_wall;
    wall.vertex_force_N_per_m[s + 1] += t * on_wall;
  }
}

}  // namespace

double compute_pair_forces_and_integrate(const ContactModel& model,
                                         const ContactParameterTable& table,
                                         const IntegrationParams& integration, const int n_threads,
                                         ParticleStore& particles, PairList& pairs,
                                         const WallContactList& wall_contacts) {
  return std::visit(
      [&](const auto& chosen) {
        using Chosen = std::decay_t<decltype(chosen)>;
        if constexpr (std::is_same_v<Chosen, LinearModel>) {
          return pair_loop_and_integrate(LinearKernel{table}, integration, n_threads, particles,
                                         pairs, wall_contacts);
        } else {
          return pair_loop_and_integrate(HertzKernel{table}, integration, n_threads, particles,
                                         pairs, wall_contacts);
        }
      },
      model);
}

void compute_wall_forces(const ContactModel& model, const ContactParameterTable& table,
                         const ParticleStore& particles, const double time_step_s,
                         const int n_threads, const std::span<Wall> walls, WallContactList& list) {
  std::visit(
      [&](const auto& chosen) {
        using Chosen = std::decay_t<decltype(chosen)>;
        if constexpr (std::is_same_v<Chosen, LinearModel>) {
          wall_loop(LinearKernel{table}, particles, time_step_s, n_threads, walls, list);
        } else {
          wall_loop(HertzKernel{table}, particles, time_step_s, n_threads, walls, list);
        }
      },
      model);
  accumulate_wall_results(list, walls);
}

}  // namespace hgmf::dem
