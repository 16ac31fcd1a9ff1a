#include "dem/force_stage.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem/contact_history.hpp"
#include "dem/planar_contact_law.hpp"
#include "dem/segment_force.hpp"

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
  const double* mass;
  const Vec2* at_build;
  const std::uint32_t* offset;
  const std::uint32_t* owner;
  const std::uint32_t* partner;
  const double* sqrt_mass;
  double* shear;
  Vec2* force;
  double* normal;
  const std::uint32_t* own_slot;
  const std::uint32_t* partner_slot;
  std::size_t slots;
  std::uint32_t ring_mask;
  BodyState* bodies;
  const std::uint32_t* wall_offset;
  const Vec2* wall_force;
  const double* wall_torque;
  /// Whether this step writes what callers read (particles' state and net forces, the
  /// entries' forces); otherwise only the bodies and the springs are kept.
  bool publish;
  /// Per chunk of net_force_chunk particles, the sum of their net forces, every step
  /// (PairList::chunk_net_force_N_per_m).
  Vec2* chunk_net_force;
};

// BodyState's lanes.
constexpr int body_x = 0, body_y = 1, body_vx = 2, body_vy = 3, body_spin = 4, body_radius = 5,
              body_inv_mass = 6, body_inv_inertia = 7;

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
// Always inlined: a pack's inputs and outputs are sixteen SIMD registers, too many to pass
// through memory.
template <class Real, class PairLaw>
[[gnu::always_inline]] inline PairOutputs<Real> pair_contact(const PairLaw& law,
                                                             const std::uint32_t i,
                                                             const std::uint32_t j,
                                                             const PairInputs<Real>& in,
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

// Where an evaluated entry's two contributions go.  The owner's is (F, torque on i), the
// partner's (-F, torque on j); the fourth lane is not summed.
//  - RingSink: into the slots of the owner and the partner in the thread's ring;
//  - EarlySink: into the thread's list of early records (two per entry, own then partner),
//    for entries evaluated before the sweep reaches them.
struct RingSink {
  double* ring;
  void store(const PairArrays& a, const std::uint32_t e, const PairOutputs<double>& out) const {
    double* const own = ring + 4 * std::size_t{a.own_slot[e]};
    double* const other = ring + 4 * std::size_t{a.partner_slot[e]};
    own[0] = out.force_x;
    own[1] = out.force_y;
    own[2] = out.torque_i;
    other[0] = -out.force_x;
    other[1] = -out.force_y;
    other[2] = out.torque_j;
  }
  void store(const PairArrays& a, const std::uint32_t e, const PairOutputs<SimdDouble>& out) const {
    scatter_records(out.force_x, out.force_y, out.torque_i, out.normal, ring, a.own_slot + e);
    scatter_records(-out.force_x, -out.force_y, out.torque_j, out.normal, ring, a.partner_slot + e);
  }
};

struct EarlySink {
  PairForce* records;
  std::uint32_t first;
  void store(const PairArrays& /*a*/, const std::uint32_t e, const PairOutputs<double>& out) const {
    PairForce* const pair = records + 2 * std::size_t{e - first};
    pair[0] = {{out.force_x, out.force_y, out.torque_i, out.normal}};
    pair[1] = {{-out.force_x, -out.force_y, out.torque_j, out.normal}};
  }
  void store(const PairArrays& a, const std::uint32_t e, const PairOutputs<SimdDouble>& out) const {
    for (std::size_t k = 0; k < SimdDouble::size(); ++k) {
      const auto lane = static_cast<std::uint32_t>(k);
      store(a, e + lane,
            PairOutputs<double>{out.shear[k], out.force_x[k], out.force_y[k], out.normal[k],
                                out.torque_i[k], out.torque_j[k]});
    }
  }
};

template <class PairLaw, class Sink>
inline void evaluate_one_entry(const PairLaw& law, const PairArrays& a, const Sink& sink,
                               const double time_step_s, const std::uint32_t e) {
  const std::uint32_t i = a.owner[e];
  const std::uint32_t j = a.partner[e];
  const double* const bi = a.bodies[i].lane;
  const double* const bj = a.bodies[j].lane;
  const PairInputs<double> in{bi[body_radius],
                              bj[body_radius],
                              bj[body_x] - bi[body_x],
                              bj[body_y] - bi[body_y],
                              bi[body_vx] - bj[body_vx],
                              bi[body_vy] - bj[body_vy],
                              bi[body_spin],
                              bj[body_spin],
                              a.sqrt_mass[e],
                              a.shear[e]};
  const PairOutputs<double> out = pair_contact(law, i, j, in, time_step_s);
  a.shear[e] = out.shear;
  if (a.publish) {
    a.force[e] = {out.force_x, out.force_y};
    a.normal[e] = out.normal;
  }
  sink.store(a, e, out);
}

// Evaluation: every pair entry in [first, last), from the positions and velocities at the
// start of the step.  The entries are independent: packs of SimdDouble::size() entries at a
// time where the law allows, the rest one by one, with the same bits either way (simd.hpp).
// Each entry keeps its new spring, force and normal force, and hands its two contributions
// to the sink.
template <class PairLaw, class Sink>
void evaluate_pair_entries(const PairLaw& law, const PairArrays& a, const Sink& sink,
                           const double time_step_s, const std::uint32_t first,
                           const std::uint32_t last) {
  std::uint32_t e = first;
  if constexpr (PairLaw::simd_capable) {
    constexpr std::uint32_t width = SimdDouble::size();
    const double* const bodies = a.bodies[0].lane;
    // In two stages of up to `batch` packs: gather the packs' kinematics (loads and
    // register transposes), then evaluate them.  Each stage's packs are independent of each
    // other, so the core overlaps them instead of waiting on one pack's chain of gathers,
    // square root, division and law.
    constexpr std::uint32_t batch = 16;
    alignas(64) double staged[batch][8][width];
    while (e + width <= last) {
      const std::uint32_t n_packs = std::min(batch, (last - e) / width);
      for (std::uint32_t k = 0; k < n_packs; ++k) {
        SimdDouble bi[6];
        SimdDouble bj[6];
        gather_six_fields(bodies, a.owner + e + k * width, bi);
        gather_six_fields(bodies, a.partner + e + k * width, bj);
        bi[body_radius].copy_to(staged[k][0], stdx::vector_aligned);
        bj[body_radius].copy_to(staged[k][1], stdx::vector_aligned);
        SimdDouble(bj[body_x] - bi[body_x]).copy_to(staged[k][2], stdx::vector_aligned);
        SimdDouble(bj[body_y] - bi[body_y]).copy_to(staged[k][3], stdx::vector_aligned);
        SimdDouble(bi[body_vx] - bj[body_vx]).copy_to(staged[k][4], stdx::vector_aligned);
        SimdDouble(bi[body_vy] - bj[body_vy]).copy_to(staged[k][5], stdx::vector_aligned);
        bi[body_spin].copy_to(staged[k][6], stdx::vector_aligned);
        bj[body_spin].copy_to(staged[k][7], stdx::vector_aligned);
      }
      for (std::uint32_t k = 0; k < n_packs; ++k, e += width) {
        const auto field = [&](const int f) {
          return SimdDouble(staged[k][f], stdx::vector_aligned);
        };
        const PairInputs<SimdDouble> in{field(0),
                                        field(1),
                                        field(2),
                                        field(3),
                                        field(4),
                                        field(5),
                                        field(6),
                                        field(7),
                                        SimdDouble(a.sqrt_mass + e, stdx::element_aligned),
                                        SimdDouble(a.shear + e, stdx::element_aligned)};
        const PairOutputs<SimdDouble> out = pair_contact(law, 0U, 0U, in, time_step_s);
        out.shear.copy_to(a.shear + e, stdx::element_aligned);
        if (a.publish) {
          store_pairs(out.force_x, out.force_y, &a.force[e].x);
          out.normal.copy_to(a.normal + e, stdx::element_aligned);
        }
        sink.store(a, e, out);
      }
    }
  }
  for (; e < last; ++e) evaluate_one_entry(law, a, sink, time_step_s, e);
}

// A particle's sums (force x, y, torque, and a lane that is not used) as one 4-wide vector:
// each lane is its own sum, added in a fixed order, so the bits are those of three scalar
// sums.
using Sums = stdx::simd<double, stdx::simd_abi::deduce_t<double, 4>>;

// Particle p's force and torque in the fixed order of force_stage.hpp: gravity, the entries
// where it is the partner, its own entries (its slots in order, the padding adding
// nothing), then its wall entries.  Frees its slots (back to -0.0) for the ring's next
// particle.
// `Slots`: the slot count as a compile-time constant (0: the run-time a.slots).
template <std::size_t Slots>
inline PairForce particle_sums(const IntegrationParams& integration, const PairArrays& a,
                               PairForce* const ring, const std::size_t p) noexcept {
  const std::size_t slots = Slots > 0 ? Slots : a.slots;
  const Vec2 weight = a.mass[p] * integration.gravity_m_per_s2;
  Sums sums([&](const auto k) { return k == 0 ? weight.x : (k == 1 ? weight.y : 0.0); });
  PairForce* const slot = ring + (p & a.ring_mask) * slots;
  const Sums padding(-0.0);
  for (std::size_t k = 0; k < slots; ++k) {
    sums += Sums(slot[k].lane, stdx::vector_aligned);
    padding.copy_to(slot[k].lane, stdx::vector_aligned);
  }
  for (std::uint32_t e = a.wall_offset[p]; e < a.wall_offset[p + 1]; ++e) {
    sums += Sums([&](const auto k) {
      return k == 0 ? a.wall_force[e].x
                    : (k == 1 ? a.wall_force[e].y : (k == 2 ? a.wall_torque[e] : 0.0));
    });
  }
  PairForce result;
  sums.copy_to(result.lane, stdx::vector_aligned);
  return result;
}

// Sums and integrates one particle and adds its net force to its chunk's sum.  Returns its
// squared displacement since the build.
template <std::size_t Slots>
inline double sum_and_integrate_one(const IntegrationParams& integration, const PairArrays& a,
                                    PairForce* const ring, const std::size_t p,
                                    Vec2& chunk_net_force) noexcept {
  const PairForce sums = particle_sums<Slots>(integration, a, ring, p);
  double* const body = a.bodies[p].lane;
  const Vec2 force{sums.lane[0], sums.lane[1]};
  const double torque = sums.lane[2];
  chunk_net_force += force;
  const ParticleMotion moved = advance_particle(
      integration, {{body[body_x], body[body_y]}, {body[body_vx], body[body_vy]}, body[body_spin]},
      force, torque, body[body_inv_mass], body[body_inv_inertia]);
  if (a.publish) {
    // Component by component: a whole-Vec2 copy made GCC 12 spill `moved` as two scalars
    // and reload it as one 16-byte vector, a failed store forwarding (perf annotate; the
    // function's samples fell by about 8 %).
    a.net_force[p].x = force.x;
    a.net_force[p].y = force.y;
    a.net_torque[p] = torque;
    a.position[p].x = moved.position_m.x;
    a.position[p].y = moved.position_m.y;
    a.velocity[p].x = moved.velocity_m_per_s.x;
    a.velocity[p].y = moved.velocity_m_per_s.y;
    a.spin[p] = moved.spin_rad_per_s;
  }
  body[body_x] = moved.position_m.x;
  body[body_y] = moved.position_m.y;
  body[body_vx] = moved.velocity_m_per_s.x;
  body[body_vy] = moved.velocity_m_per_s.y;
  body[body_spin] = moved.spin_rad_per_s;
  return norm2(moved.position_m - a.at_build[p]);
}

// Sums and integrates the particles [begin, end).  Returns the largest squared
// displacement since the build.
template <std::size_t Slots>
double sum_and_integrate_slots(const IntegrationParams& integration, const PairArrays& a,
                               PairForce* const ring, const std::size_t begin,
                               const std::size_t end) {
  double max_displacement2 = 0.0;
  // The chunk's net force, its particles in index order (sweep_block hands over whole
  // chunks), every step: read back by the caller as a few hundred sums instead of every
  // particle's force, which another thread has just written (and a step that does not
  // publish does not write).
  Vec2 chunk_net_force{};
  for (std::size_t p = begin; p < end; ++p) {
    max_displacement2 = std::max(
        max_displacement2, sum_and_integrate_one<Slots>(integration, a, ring, p, chunk_net_force));
  }
  a.chunk_net_force[begin / net_force_chunk] = chunk_net_force;
  return max_displacement2;
}

// The slot count of dense beds in 2D lies between 4 and 12 (6 to 8 in the reference bench);
// those get an unrolled loop.
double sum_and_integrate(const IntegrationParams& integration, const PairArrays& a,
                         PairForce* const ring, const std::size_t begin, const std::size_t end) {
  switch (a.slots) {
    case 4:
      return sum_and_integrate_slots<4>(integration, a, ring, begin, end);
    case 5:
      return sum_and_integrate_slots<5>(integration, a, ring, begin, end);
    case 6:
      return sum_and_integrate_slots<6>(integration, a, ring, begin, end);
    case 7:
      return sum_and_integrate_slots<7>(integration, a, ring, begin, end);
    case 8:
      return sum_and_integrate_slots<8>(integration, a, ring, begin, end);
    case 9:
      return sum_and_integrate_slots<9>(integration, a, ring, begin, end);
    case 10:
      return sum_and_integrate_slots<10>(integration, a, ring, begin, end);
    case 11:
      return sum_and_integrate_slots<11>(integration, a, ring, begin, end);
    case 12:
      return sum_and_integrate_slots<12>(integration, a, ring, begin, end);
    default:
      return sum_and_integrate_slots<0>(integration, a, ring, begin, end);
  }
}

// One block of particles [begin, end) and the thread that integrates it.  Entries from
// first_early on were evaluated before the sweep (they reach into the next block) into
// `early` (EarlySink).
struct Block {
  std::size_t begin, end;
  std::uint32_t first_early;
  PairForce* ring;
  const PairForce* early;
};

// Hands the early entries [first, last) of a block their slots: the owner's, and the
// partner's where the partner is in the block (the others got theirs before the sweep).
void place_early_records(const PairArrays& a, const Block& block, const std::uint32_t first,
                         const std::uint32_t last) {
  double* const ring = block.ring[0].lane;
  for (std::uint32_t e = first; e < last; ++e) {
    const PairForce* const pair = block.early + 2 * std::size_t{e - block.first_early};
    std::copy(pair[0].lane, pair[0].lane + 4, ring + 4 * std::size_t{a.own_slot[e]});
    if (a.partner[e] < block.end) {
      std::copy(pair[1].lane, pair[1].lane + 4, ring + 4 * std::size_t{a.partner_slot[e]});
    }
  }
}

// The sweep over a block, a few dozen particles at a time: evaluate the entries they own,
// then sum and integrate them, while the particles and their contributions are still in the
// core's cache.  Valid in this order because an entry (i, j) has j > i: when i's entries
// are evaluated neither i nor j has moved yet, and every entry where p is the partner
// belongs to an owner before p, so its contribution is in p's slot before p is integrated.
// Returns the largest squared displacement since the build.
template <class PairLaw>
double sweep_block(const PairLaw& law, const IntegrationParams& integration, const PairArrays& a,
                   const Block& block) {
  // The ring's size assumes at most 64; the chunks are those of the net-force sums.
  constexpr std::size_t chunk_particles = net_force_chunk;
  static_assert(chunk_particles <= 64);
  const double dt = integration.time_step_s;
  const RingSink sink{block.ring[0].lane};
  double max_displacement2 = 0.0;
  for (std::size_t p = block.begin; p < block.end; p += chunk_particles) {
    const std::size_t stop = std::min(p + chunk_particles, block.end);
    const std::uint32_t first = a.offset[p];
    const std::uint32_t last = a.offset[stop];
    const std::uint32_t split = std::clamp(block.first_early, first, last);
    evaluate_pair_entries(law, a, sink, dt, first, split);
    if (split < last) place_early_records(a, block, split, last);
    max_displacement2 =
        std::max(max_displacement2, sum_and_integrate(integration, a, block.ring, p, stop));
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

// The wall entries [first, last), from the start-of-step state of their particles.  The
// list is sorted by particle, so a block's particles own one run of entries: the thread
// that integrates a block evaluates its walls too, in the same parallel region, and
// reads only bodies it integrates itself.
template <class Kernel>
void evaluate_wall_entries(const Kernel& kernel, const ParticleStore& particles,
                           const BodyState* const bodies, const double time_step_s,
                           const std::span<const Wall> walls, WallContactList& list,
                           const std::uint32_t first, const std::uint32_t last) {
  for (std::uint32_t e = first; e < last; ++e) {
    const std::uint32_t p = list.particle[e];
    const Wall& wall = walls[list.wall[e]];
    const double* const body = bodies[p].lane;
    const Vec2 centre{body[body_x], body[body_y]};
    const double radius = particles.radius_m[p];
    const WallPoint closest = wall_closest_point(wall, list.segment[e], centre);
    const ContactGeometry geometry =
        wall_contact_geometry(wall, list.segment[e], centre, radius, closest);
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
    const Vec2 relative = Vec2{body[body_vx], body[body_vy]} +
                          body[body_spin] * arm * perp(normal) - closest.velocity_m_per_s;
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

template <class PairLaw, class WallKernel>
double walls_pairs_and_integrate(const PairLaw& law, const WallKernel& wall_kernel,
                                 const IntegrationParams& integration, const int n_threads,
                                 const bool publish, ParticleStore& particles, PairList& list,
                                 const std::span<const Wall> walls,
                                 WallContactList& wall_contacts) {
  const std::size_t n = particles.size();
  list.chunk_net_force_N_per_m.resize((n + net_force_chunk - 1) / net_force_chunk);
  const PairArrays a{particles.position_m.data(),
                     particles.velocity_m_per_s.data(),
                     particles.spin_rad_per_s.data(),
                     particles.force_N_per_m.data(),
                     particles.torque_N.data(),
                     particles.mass_kg_per_m.data(),
                     particles.position_at_build_m.data(),
                     list.offset.data(),
                     list.owner.data(),
                     list.partner.data(),
                     list.sqrt_effective_mass.data(),
                     list.shear_N_per_m.data(),
                     list.force_N_per_m.data(),
                     list.normal_force_N_per_m.data(),
                     list.own_slot.data(),
                     list.partner_slot.data(),
                     list.slots_per_particle,
                     list.ring_particles - 1,
                     list.bodies.data(),
                     wall_contacts.offset.data(),
                     wall_contacts.force_N_per_m.data(),
                     wall_contacts.torque_N.data(),
                     publish,
                     list.chunk_net_force_N_per_m.data()};
  // The rings start (and every step leaves them) all padding.
  const std::size_t ring_size = std::size_t{list.ring_particles} * list.slots_per_particle;
  const auto n_rings = static_cast<std::size_t>(std::max(n_threads, 1));
  if (list.rings.size() < n_rings) list.rings.resize(n_rings);
  for (std::vector<PairForce>& ring : list.rings) {
    if (ring.size() != ring_size) ring.assign(ring_size, PairForce{{-0.0, -0.0, -0.0, -0.0}});
  }
  if (list.early_records.size() < n_rings) list.early_records.resize(n_rings);
  const double dt = integration.time_step_s;
  const std::size_t reach = list.max_index_reach;
  double max_displacement2 = 0.0;
#pragma omp parallel num_threads(n_threads) reduction(max : max_displacement2)
  {
    const auto n_blocks = static_cast<std::size_t>(omp_get_num_threads());
    const auto b = static_cast<std::size_t>(omp_get_thread_num());
    // Blocks of whole net-force chunks (the last one ends at n).
    const auto block_begin = [&](const std::size_t k) {
      return k >= n_blocks ? n : k * n / n_blocks / net_force_chunk * net_force_chunk;
    };
    Block block{block_begin(b), block_begin(b + 1), 0, list.rings[b].data(), nullptr};
    // One parallel region a step: a region of their own for the wall contacts cost each
    // step a wake-up and a join of the threads (microseconds each where they sleep while
    // waiting, docs/dem.md "Threads on a busy machine").
    evaluate_wall_entries(wall_kernel, particles, list.bodies.data(), dt, walls, wall_contacts,
                          wall_contacts.offset[block.begin], wall_contacts.offset[block.end]);
    // The entries whose partner lies beyond this block (another thread integrates it) are
    // all among those of the block's last `reach` owners: evaluate these first, from the
    // start-of-step state, before any thread integrates a particle, and give the partners
    // beyond the block their contributions now.
    block.first_early =
        block.end < n ? a.offset[std::max(block.begin, block.end - std::min(reach, block.end))]
                      : a.offset[block.end];
    if (n_blocks > 1) {
      std::vector<PairForce>& early = list.early_records[b];
      const std::uint32_t last = a.offset[block.end];
      early.resize(2 * std::size_t{last - block.first_early});
      block.early = early.data();
      evaluate_pair_entries(law, a, EarlySink{early.data(), block.first_early}, dt,
                            block.first_early, last);
      for (std::uint32_t e = block.first_early; e < last; ++e) {
        const std::uint32_t j = a.partner[e];
        if (j < block.end) continue;
        std::size_t other = b + 1;
        while (j >= block_begin(other + 1)) ++other;
        const PairForce& record = early[2 * std::size_t{e - block.first_early} + 1];
        list.rings[other][a.partner_slot[e]] = record;
      }
#pragma omp barrier
    }
    max_displacement2 = sweep_block(law, integration, a, block);
  }
  return max_displacement2;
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
    add_segment_force(wall.segment_force_N_per_m, wall.vertex_force_N_per_m, s, t, on_wall);
  }
}

}  // namespace

double compute_forces_and_integrate(const ContactModel& model, const ContactParameterTable& table,
                                    const IntegrationParams& integration, const int n_threads,
                                    const bool publish, ParticleStore& particles, PairList& pairs,
                                    const std::span<Wall> walls, WallContactList& wall_contacts) {
  const auto run = [&](const auto& law, const auto& wall_kernel) {
    return walls_pairs_and_integrate(law, wall_kernel, integration, n_threads, publish, particles,
                                     pairs, walls, wall_contacts);
  };
  const bool uniform = table.n_materials == 1;
  const MaterialIndex* const material = particles.material.data();
  double max_displacement2 = 0.0;
  if (std::holds_alternative<HertzMindlinModel>(model)) {
    const HertzWallKernel wall_kernel{table};
    max_displacement2 =
        uniform ? run(UniformHertzPairs{table.hertz.front()}, wall_kernel)
                : run(TabulatedHertzPairs{table.hertz.data(), table.n_materials, material},
                      wall_kernel);
  } else {
    const LinearWallKernel wall_kernel{table};
    max_displacement2 =
        uniform ? run(UniformLinearPairs{table.linear.front()}, wall_kernel)
                : run(TabulatedLinearPairs{table.linear.data(), table.n_materials, material},
                      wall_kernel);
  }
  accumulate_wall_results(wall_contacts, walls);
  return max_displacement2;
}

void publish_particle_state(const PairList& pairs, ParticleStore& particles) noexcept {
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const double* const body = pairs.bodies[p].lane;
    particles.position_m[p] = {body[body_x], body[body_y]};
    particles.velocity_m_per_s[p] = {body[body_vx], body[body_vy]};
    particles.spin_rad_per_s[p] = body[body_spin];
  }
}

}  // namespace hgmf::dem
