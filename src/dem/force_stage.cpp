#include "dem/force_stage.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem/contact_history.hpp"
#include "dem/planar_contact_law.hpp"

namespace hgmf::dem {

namespace {

// The pair laws, one per model, as the pair loop calls them: with one material the
// parameters are a loop constant, otherwise they are looked up per pair.  `simd_capable`
// says whether the law can evaluate a pack of contacts at once (uniform parameters).
struct UniformLinearPairs {
  static constexpr bool simd_capable = true;
  PreparedLinearContact params;
  template <class Real>
  PlanarContactResult<Real> operator()(std::uint32_t /*i*/, std::uint32_t /*j*/, const Real& /*ri*/,
                                       const Real& /*rj*/,
                                       const PlanarContactKinematics<Real>& state) const noexcept {
    return linear_pfc_contact_planar(params, state);
  }
};

struct UniformHertzPairs {
  static constexpr bool simd_capable = true;
  HertzMindlinParams params;
  template <class Real>
  PlanarContactResult<Real> operator()(std::uint32_t /*i*/, std::uint32_t /*j*/, const Real& ri,
                                       const Real& rj,
                                       const PlanarContactKinematics<Real>& state) const noexcept {
    return hertz_mindlin_contact_planar(params, Real(ri * rj / (ri + rj)), state);
  }
};

struct TabulatedLinearPairs {
  static constexpr bool simd_capable = false;
  const PreparedLinearContact* table;
  std::size_t n_materials;
  const MaterialIndex* material;
  PlanarContactResult<double> operator()(
      const std::uint32_t i, const std::uint32_t j, double /*ri*/, double /*rj*/,
      const PlanarContactKinematics<double>& state) const noexcept {
    return linear_pfc_contact_planar(table[material[i] * n_materials + material[j]], state);
  }
};

struct TabulatedHertzPairs {
  static constexpr bool simd_capable = false;
  const HertzMindlinParams* table;
  std::size_t n_materials;
  const MaterialIndex* material;
  PlanarContactResult<double> operator()(
      const std::uint32_t i, const std::uint32_t j, const double ri, const double rj,
      const PlanarContactKinematics<double>& state) const noexcept {
    return hertz_mindlin_contact_planar(table[material[i] * n_materials + material[j]],
                                        ri * rj / (ri + rj), state);
  }
};

// Raw views of the arrays the pair loops stream through (hoisted out of the loops).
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
  const Vec2* at_build;
  const std::uint32_t* offset;
  const std::uint32_t* owner;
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

// What one pair entry needs, gathered from the particles and the entry.
template <class Real>
struct PairInputs {
  Real radius_i, radius_j;
  Real dx, dy;    // x_j - x_i
  Real dvx, dvy;  // v_i - v_j
  Real spin_i, spin_j;
  Real sqrt_mass, shear;
};

// What it writes back to the entry (zeros where the disks do not touch: a lost contact's
// history ends).
template <class Real>
struct PairOutputs {
  Real shear, force_x, force_y, normal, torque_i, torque_j;
};

// One entry, or a pack of them: geometry, kinematics, the law, the new history, the force
// and both torques.  Contact point in the middle of the overlap (PFC): lever arms r - delta/2.
template <class Real, class PairLaw>
inline PairOutputs<Real> pair_contact(const PairLaw& law, const std::uint32_t i,
                                      const std::uint32_t j, const PairInputs<Real>& in,
                                      const double time_step_s) {
  const Real reach = in.radius_i + in.radius_j;
  const Real distance2 = in.dx * in.dx + in.dy * in.dy;
  const auto touching = distance2 < reach * reach;
  const Real distance = sqrt_of(distance2);
  const Real inv_distance = 1.0 / distance;
  const Real nx = in.dx * inv_distance;  // normal from i to j; tangent t = (-ny, nx)
  const Real ny = in.dy * inv_distance;
  const Real overlap = reach - distance;
  const Real arm_i = in.radius_i - 0.5 * overlap;
  const Real arm_j = in.radius_j - 0.5 * overlap;
  const Real rolling = in.spin_i * arm_i + in.spin_j * arm_j;
  const Real vx = in.dvx - rolling * ny;
  const Real vy = in.dvy + rolling * nx;
  const PlanarContactResult<Real> result =
      law(i, j, in.radius_i, in.radius_j,
          PlanarContactKinematics<Real>{overlap, vx * nx + vy * ny, vy * nx - vx * ny, in.sqrt_mass,
                                        in.shear, time_step_s});
  const Real fs = result.shear_total_N_per_m;
  const Real fn = result.normal_N_per_m;
  const Real zero(0.0);
  // Moments about the centres: cross(n, F) = Fs for F = Fs t - Fn n.
  return {select(touching, result.shear_spring_N_per_m, zero),
          select(touching, Real(-fs * ny - fn * nx), zero),
          select(touching, Real(fs * nx - fn * ny), zero),
          select(touching, max_of(fn, zero), zero),
          select(touching, Real(arm_i * fs), zero),
          select(touching, Real(arm_j * fs), zero)};
}

template <class PairLaw>
inline void evaluate_one_entry(const PairLaw& law, const PairArrays& a, const double time_step_s,
                               const std::uint32_t e) {
  const std::uint32_t i = a.owner[e];
  const std::uint32_t j = a.partner[e];
  const PairInputs<double> in{a.radius[i],
                              a.radius[j],
                              a.position[j].x - a.position[i].x,
                              a.position[j].y - a.position[i].y,
                              a.velocity[i].x - a.velocity[j].x,
                              a.velocity[i].y - a.velocity[j].y,
                              a.spin[i],
                              a.spin[j],
                              a.sqrt_mass[e],
                              a.shear[e]};
  const PairOutputs<double> out = pair_contact(law, i, j, in, time_step_s);
  a.shear[e] = out.shear;
  a.force[e] = {out.force_x, out.force_y};
  a.normal_force[e] = out.normal;
  a.torque_i[e] = out.torque_i;
  a.torque_j[e] = out.torque_j;
}

// Pass 1: every pair entry in [first, last), from the positions and velocities at the start
// of the step.  The entries are independent: packs of SimdDouble::size() entries at a time
// where the law allows, the rest one by one, with the same bits either way (simd.hpp).
template <class PairLaw>
void evaluate_pair_entries(const PairLaw& law, const PairArrays& a, const double time_step_s,
                           const std::uint32_t first, const std::uint32_t last) {
  std::uint32_t e = first;
  if constexpr (PairLaw::simd_capable) {
    constexpr std::uint32_t width = SimdDouble::size();
    for (; e + width <= last; e += width) {
      const std::uint32_t* const owner = a.owner + e;
      const std::uint32_t* const partner = a.partner + e;
      const auto of_i = [&](const auto& field) {
        return SimdDouble([&](const auto k) { return field(owner[k]); });
      };
      const auto of_j = [&](const auto& field) {
        return SimdDouble([&](const auto k) { return field(partner[k]); });
      };
      const auto radius = [&](const std::uint32_t p) { return a.radius[p]; };
      const auto x = [&](const std::uint32_t p) { return a.position[p].x; };
      const auto y = [&](const std::uint32_t p) { return a.position[p].y; };
      const auto vx = [&](const std::uint32_t p) { return a.velocity[p].x; };
      const auto vy = [&](const std::uint32_t p) { return a.velocity[p].y; };
      const auto spin = [&](const std::uint32_t p) { return a.spin[p]; };
      const PairInputs<SimdDouble> in{of_i(radius),
                                      of_j(radius),
                                      of_j(x) - of_i(x),
                                      of_j(y) - of_i(y),
                                      of_i(vx) - of_j(vx),
                                      of_i(vy) - of_j(vy),
                                      of_i(spin),
                                      of_j(spin),
                                      SimdDouble(a.sqrt_mass + e, stdx::element_aligned),
                                      SimdDouble(a.shear + e, stdx::element_aligned)};
      const PairOutputs<SimdDouble> out = pair_contact(law, 0U, 0U, in, time_step_s);
      out.shear.copy_to(a.shear + e, stdx::element_aligned);
      out.normal.copy_to(a.normal_force + e, stdx::element_aligned);
      out.torque_i.copy_to(a.torque_i + e, stdx::element_aligned);
      out.torque_j.copy_to(a.torque_j + e, stdx::element_aligned);
      for (std::uint32_t k = 0; k < width; ++k) a.force[e + k] = {out.force_x[k], out.force_y[k]};
    }
  }
  for (; e < last; ++e) evaluate_one_entry(law, a, time_step_s, e);
}

// Pass 2: each particle of [begin, end) sums its force in the fixed order of
// force_stage.hpp (gravity, the entries where it is the partner, its own entries, its wall
// entries) and is integrated.  Returns the largest squared displacement since the build.
double gather_and_integrate(const IntegrationParams& integration, const PairArrays& a,
                            const std::size_t begin, const std::size_t end) {
  double max_displacement2 = 0.0;
  for (std::size_t p = begin; p < end; ++p) {
    Vec2 force = a.mass[p] * integration.gravity_m_per_s2;
    double torque = 0.0;
    for (std::uint32_t k = a.reverse_offset[p]; k < a.reverse_offset[p + 1]; ++k) {
      const std::uint32_t e = a.reverse_entry[k];
      force -= a.force[e];
      torque += a.torque_j[e];
    }
    for (std::uint32_t e = a.offset[p]; e < a.offset[p + 1]; ++e) {
      force += a.force[e];
      torque += a.torque_i[e];
    }
    for (std::uint32_t e = a.wall_offset[p]; e < a.wall_offset[p + 1]; ++e) {
      force += a.wall_force[e];
      torque += a.wall_torque[e];
    }
    a.net_force[p] = force;
    a.net_torque[p] = torque;
    const ParticleMotion moved =
        advance_particle(integration, {a.position[p], a.velocity[p], a.spin[p]}, force, torque,
                         a.inv_mass[p], a.inv_inertia[p]);
    a.position[p] = moved.position_m;
    a.velocity[p] = moved.velocity_m_per_s;
    a.spin[p] = moved.spin_rad_per_s;
    max_displacement2 = std::max(max_displacement2, norm2(moved.position_m - a.at_build[p]));
  }
  return max_displacement2;
}

template <class PairLaw>
double pair_loop_and_integrate(const PairLaw& law, const IntegrationParams& integration,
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
                     particles.position_at_build_m.data(),
                     list.offset.data(),
                     list.owner.data(),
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
    // Pass 1 shares out the entries evenly, pass 2 the particles: the work of each pass is
    // proportional to what it cuts.
    const std::size_t m = list.n_entries();
    evaluate_pair_entries(law, a, dt, static_cast<std::uint32_t>(block * m / n_blocks),
                          static_cast<std::uint32_t>((block + 1) * m / n_blocks));
    if (n_blocks > 1) {
#pragma omp barrier
    }
    max_displacement2 =
        gather_and_integrate(integration, a, block * n / n_blocks, (block + 1) * n / n_blocks);
  }
  return max_displacement2;
}

// The wall kernels: the full (vector) laws, one wall contact at a time.
struct LinearWallKernel {
  const ContactParameterTable& table;
  ContactResult operator()(const std::size_t mi, double /*radius*/,
                           const WallMaterial& wall_material,
                           const ContactKinematics& state) const noexcept {
    return linear_pfc_contact(prepare_linear_contact(linear_wall_params(
                                  table.materials[mi], wall_material, table.damping)),
                              state);
  }
};

struct HertzWallKernel {
  const ContactParameterTable& table;
  ContactResult operator()(const std::size_t mi, const double radius,
                           const WallMaterial& wall_material,
                           const ContactKinematics& state) const noexcept {
    return hertz_mindlin_contact(
        hertz_wall_params(table.materials[mi], wall_material, radius, table.damping), state);
  }
};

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
    const ContactResult result = kernel(particles.material[p], radius, wall.material, state);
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
  const auto run = [&](const auto& law) {
    return pair_loop_and_integrate(law, integration, n_threads, particles, pairs, wall_contacts);
  };
  const bool uniform = table.n_materials == 1;
  const MaterialIndex* const material = particles.material.data();
  if (std::holds_alternative<HertzMindlinModel>(model)) {
    return uniform ? run(UniformHertzPairs{table.hertz.front()})
                   : run(TabulatedHertzPairs{table.hertz.data(), table.n_materials, material});
  }
  return uniform ? run(UniformLinearPairs{table.linear.front()})
                 : run(TabulatedLinearPairs{table.linear.data(), table.n_materials, material});
}

void compute_wall_forces(const ContactModel& model, const ContactParameterTable& table,
                         const ParticleStore& particles, const double time_step_s,
                         const int n_threads, const std::span<Wall> walls, WallContactList& list) {
  if (std::holds_alternative<HertzMindlinModel>(model)) {
    wall_loop(HertzWallKernel{table}, particles, time_step_s, n_threads, walls, list);
  } else {
    wall_loop(LinearWallKernel{table}, particles, time_step_s, n_threads, walls, list);
  }
  accumulate_wall_results(list, walls);
}

}  // namespace hgmf::dem
