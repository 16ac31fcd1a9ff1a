#include "dem/neighbour_lists.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "dem/wall_candidates.hpp"
#include "dem/wall_springs.hpp"

namespace hgmf::dem {

namespace {

// Thread `thread`'s share [begin, end) of `n` particles when `n_threads` threads split them
// into contiguous ranges: the same ranges in every loop of a build, so each thread's
// entries are a contiguous run too.
std::pair<std::size_t, std::size_t> thread_range(const std::size_t n, const int thread,
                                                 const int n_threads) noexcept {
  const auto t = static_cast<std::size_t>(thread);
  const auto nt = static_cast<std::size_t>(n_threads);
  return {n * t / nt, n * (t + 1) / nt};
}

// Gives every entry its two contribution slots (see PairList).  A particle's partner slots
// follow entry order.  With several threads each counts the partners of its own run of
// entries first; a thread's first slot of particle j is then the count of j's entries in the
// runs before it, so the slots are those of one thread's pass over all entries in order.
void assign_contribution_slots(const std::size_t n_particles, PairList& list, const int n_threads) {
  const std::size_t m = list.partner.size();
  const int threads = std::max(n_threads, 1);
  std::vector<std::vector<std::uint32_t>> seen(static_cast<std::size_t>(threads));
  std::vector<std::uint32_t> count(n_particles, 0);
  std::uint32_t slots = 1;
  // The sweep (force_stage.cpp) holds at most 64 + reach + 1 particles' slots at a time.
  list.ring_particles = std::bit_ceil(list.max_index_reach + 128U);
  const std::uint32_t ring_mask = list.ring_particles - 1;
  list.own_slot.resize(m);
  list.partner_slot.resize(m);
#pragma omp parallel num_threads(threads) if (threads > 1) reduction(max : slots)
  {
    const int thread = omp_get_thread_num();
    const int team = omp_get_num_threads();
    const auto [first_owner, end_owner] = thread_range(n_particles, thread, team);
    const std::uint32_t first = list.offset[first_owner];
    const std::uint32_t last = list.offset[end_owner];
    std::vector<std::uint32_t>& mine = seen[static_cast<std::size_t>(thread)];
    mine.assign(n_particles, 0);
    for (std::uint32_t e = first; e < last; ++e) ++mine[list.partner[e]];
#pragma omp barrier
    // count[p]: p's partner entries in all runs; mine[p] becomes those in the runs before.
    const auto [first_p, end_p] = thread_range(n_particles, thread, team);
    for (std::size_t p = first_p; p < end_p; ++p) {
      std::uint32_t before = 0;
      for (int t = 0; t < team; ++t) {
        const std::uint32_t here = seen[static_cast<std::size_t>(t)][p];
        seen[static_cast<std::size_t>(t)][p] = before;
        before += here;
      }
      count[p] = before;
      slots = std::max(slots, before + (list.offset[p + 1] - list.offset[p]));
    }
#pragma omp barrier
    for (std::uint32_t e = first; e < last; ++e) {
      const std::uint32_t j = list.partner[e];
      mine[j] += 1;
      // Stored for now as the rank among j's partner entries; made a slot below.
      list.partner_slot[e] = mine[j] - 1;
    }
  }
  list.slots_per_particle = slots;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::size_t i = 0; i < n_particles; ++i) {
    const std::uint32_t row = (static_cast<std::uint32_t>(i) & ring_mask) * slots;
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      list.own_slot[e] = row + count[i] + (e - list.offset[i]);
      list.partner_slot[e] += (list.partner[e] & ring_mask) * slots;
    }
  }
}

}  // namespace

void copy_body_state(const ParticleStore& particles, const std::size_t p,
                     BodyState& body) noexcept {
  body = {{particles.position_m[p].x, particles.position_m[p].y, particles.velocity_m_per_s[p].x,
           particles.velocity_m_per_s[p].y, particles.spin_rad_per_s[p], particles.radius_m[p],
           particles.inv_mass_m_per_kg[p], particles.inv_inertia[p]}};
}

void build_pair_list(const ParticleStore& particles, const CellGrid& grid, const double skin_m,
                     PairList& list, const int n_threads) {
  const std::size_t n = particles.size();
  const int threads = std::max(n_threads, 1);
  list.offset.assign(n + 1, 0);
  // When the indices follow the grid (cells are runs of increasing indices, cell by cell in
  // row-major order, as DemSystem's reordering leaves them), the partners j > i of i are in
  // its own cell after it and in the four neighbour cells that come later: (x + 1, y) and
  // the three of row y + 1.  Visited in that order they come out sorted.  Otherwise all nine
  // neighbour cells are searched and the candidates sorted.
  bool grid_ordered = grid.particles.size() == n;
  for (std::size_t k = 0; grid_ordered && k < n; ++k) grid_ordered = grid.particles[k] == k;
  // Each thread lists the partners of its own run of particles; the runs are joined in
  // order, so the list is the same for any thread count.
  std::vector<std::vector<std::uint32_t>> found(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int thread = omp_get_thread_num();
    const auto [begin, end] = thread_range(n, thread, omp_get_num_threads());
    // The thread's own vector, handed over at the end: `found`'s elements share a cache
    // line, and growing one in place from each thread made every insert contend for it.
    std::vector<std::uint32_t> mine;
    mine.reserve(4 * (end - begin));
    std::vector<std::uint32_t> candidates;
    const auto consider = [&](const std::size_t i, const Vec2 xi, const double reach_i,
                              const std::size_t cell, const std::uint32_t from) {
      for (std::uint32_t k = std::max(grid.cell_start[cell], from); k < grid.cell_start[cell + 1];
           ++k) {
        const std::uint32_t j = grid.particles[k];
        if (j <= i) continue;
        const double reach = reach_i + particles.radius_m[j];
        if (norm2(particles.position_m[j] - xi) < reach * reach) candidates.push_back(j);
      }
    };
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 xi = particles.position_m[i];
      const double reach_i = particles.radius_m[i] + skin_m;
      const std::size_t cx = grid.cell_x(xi.x);
      const std::size_t cy = grid.cell_y(xi.y);
      candidates.clear();
      if (grid_ordered) {
        const std::size_t own = cy * grid.n_x + cx;
        consider(i, xi, reach_i, own, static_cast<std::uint32_t>(i) + 1);
        if (cx + 1 < grid.n_x) consider(i, xi, reach_i, own + 1, 0);
        if (cy + 1 < grid.n_y) {
          for (std::size_t x = (cx > 0 ? cx - 1 : 0); x <= std::min(cx + 1, grid.n_x - 1); ++x) {
            consider(i, xi, reach_i, (cy + 1) * grid.n_x + x, 0);
          }
        }
      } else {
        for (std::size_t y = (cy > 0 ? cy - 1 : 0); y <= std::min(cy + 1, grid.n_y - 1); ++y) {
          for (std::size_t x = (cx > 0 ? cx - 1 : 0); x <= std::min(cx + 1, grid.n_x - 1); ++x) {
            consider(i, xi, reach_i, y * grid.n_x + x, 0);
          }
        }
        std::sort(candidates.begin(), candidates.end());
      }
      mine.insert(mine.end(), candidates.begin(), candidates.end());
      list.offset[i + 1] = static_cast<std::uint32_t>(candidates.size());
    }
    found[static_cast<std::size_t>(thread)] = std::move(mine);
  }
  for (std::size_t i = 0; i < n; ++i) list.offset[i + 1] += list.offset[i];
  list.partner.clear();
  for (const std::vector<std::uint32_t>& run : found)
    list.partner.insert(list.partner.end(), run.begin(), run.end());
  const std::size_t m = list.partner.size();
  // Sized here, zeroed in the parallel loop below (one pass over each entry's arrays).
  list.shear_N_per_m.resize(m);
  list.force_N_per_m.resize(m);
  list.normal_force_N_per_m.resize(m);
  list.owner.resize(m);
  list.sqrt_effective_mass.resize(m);
  list.bodies.resize(n);
  std::uint32_t reach = 0;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1) reduction(max \
                                                                                          : reach)
  for (std::size_t i = 0; i < n; ++i) {
    const double mi = particles.mass_kg_per_m[i];
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      list.owner[e] = static_cast<std::uint32_t>(i);
      list.shear_N_per_m[e] = 0.0;
      list.force_N_per_m[e] = Vec2{};
      list.normal_force_N_per_m[e] = 0.0;
      const double mj = particles.mass_kg_per_m[list.partner[e]];
      list.sqrt_effective_mass[e] = std::sqrt(mi * mj / (mi + mj));
      reach = std::max(reach, list.partner[e] - static_cast<std::uint32_t>(i));
    }
    copy_body_state(particles, i, list.bodies[i]);
  }
  list.max_index_reach = reach;
  assign_contribution_slots(n, list, threads);
}

void build_wall_list(const ParticleStore& particles, const CellGrid& grid,
                     const std::span<const Wall> walls, const double skin_m,
                     WallContactList& list) {
  const std::vector<WallCandidate> found =
      find_wall_candidates(particles.position_m, particles.radius_m, grid, walls, skin_m);
  assign_wall_topology(found, particles.size(), list.offset, list.particle, list.wall,
                       list.segment);
  const std::size_t m = found.size();
  list.shear_N_per_m.assign(m, Vec2{});
  list.force_N_per_m.assign(m, Vec2{});
  list.normal_force_N_per_m.assign(m, 0.0);
  list.torque_N.assign(m, 0.0);
  list.contact_point_m.assign(m, Vec2{});
  list.parameter.assign(m, 0.0);
}

void transfer_pair_history(const PairList& old_list, const std::span<const ParticleId> old_ids,
                           const ParticleStore& particles, PairList& new_list,
                           const int n_threads) {
  // The old list's row of a pair is that of its lower old index, among whose (few, sorted)
  // partners the higher one is; the tangent component needs no re-orientation
  // (PairList::shear_N_per_m).
  const std::size_t n_old = old_list.offset.empty() ? 0 : old_list.offset.size() - 1;
  if (n_old == 0 || old_list.n_entries() == 0) return;
  constexpr std::uint32_t absent = 0xffffffffU;
  std::vector<std::uint32_t> old_index(particles.size(), absent);
  for (std::size_t k = 0; k < n_old; ++k) {
    if (old_ids[k] < old_index.size()) old_index[old_ids[k]] = static_cast<std::uint32_t>(k);
  }
  const auto n_new = static_cast<long>(new_list.offset.size()) - 1;
  // Each new row writes only its own entries.
#pragma omp parallel for schedule(static) num_threads(n_threads) if (n_threads > 1)
  for (long row = 0; row < n_new; ++row) {
    const auto i = static_cast<std::size_t>(row);
    const std::uint32_t oi = old_index[particles.id[i]];
    if (oi == absent) continue;  // added since the last build
    for (std::uint32_t e = new_list.offset[i]; e < new_list.offset[i + 1]; ++e) {
      const std::uint32_t oj = old_index[particles.id[new_list.partner[e]]];
      if (oj == absent) continue;
      const std::uint32_t low = std::min(oi, oj);
      const std::uint32_t high = std::max(oi, oj);
      for (std::uint32_t k = old_list.offset[low]; k < old_list.offset[low + 1]; ++k) {
        if (old_list.partner[k] == high) {
          // A spring of (either signed) zero is no history: the new entry keeps its +0.
          if (old_list.shear_N_per_m[k] != 0.0)
            new_list.shear_N_per_m[e] = old_list.shear_N_per_m[k];
          break;
        }
      }
    }
  }
}

void transfer_wall_history(const WallContactList& old_list,
                           const std::span<const ParticleId> old_ids,
                           const ParticleStore& particles, WallContactList& new_list) {
  carry_wall_springs<Vec2>(
      [&](const std::size_t e) {
        return WallSpringKey{old_ids[old_list.particle[e]], old_list.wall[e], old_list.segment[e]};
      },
      old_list.shear_N_per_m,
      [&](const std::size_t e) {
        return WallSpringKey{particles.id[new_list.particle[e]], new_list.wall[e],
                             new_list.segment[e]};
      },
      new_list.shear_N_per_m);
}

}  // namespace hgmf::dem
