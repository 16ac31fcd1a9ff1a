#include "dem/neighbour_lists.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "dem/wall_candidates.hpp"
#include "dem/wall_springs.hpp"

namespace hgmf::dem {

namespace {

// Gives every entry its two contribution slots (see PairList).
void assign_contribution_slots(const std::size_t n_particles, PairList& list) {
  const std::size_t m = list.partner.size();
  std::vector<std::uint32_t> count(n_particles, 0);
  for (std::size_t e = 0; e < m; ++e) ++count[list.partner[e]];
  std::uint32_t slots = 1;
  for (std::size_t p = 0; p < n_particles; ++p) {
    slots = std::max(slots, count[p] + (list.offset[p + 1] - list.offset[p]));
  }
  list.slots_per_particle = slots;
  // The sweep (force_stage.cpp) holds at most 64 + reach + 1 particles' slots at a time.
  list.ring_particles = std::bit_ceil(list.max_index_reach + 128U);
  const std::uint32_t ring_mask = list.ring_particles - 1;
  list.own_slot.resize(m);
  list.partner_slot.resize(m);
  std::fill(count.begin(), count.end(), 0);
  // Entries visited in increasing order, so each particle's partner slots follow entry order.
  for (std::size_t e = 0; e < m; ++e) {
    const std::uint32_t j = list.partner[e];
    list.partner_slot[e] = (j & ring_mask) * slots + count[j]++;
  }
  for (std::size_t i = 0; i < n_particles; ++i) {
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      list.own_slot[e] =
          (static_cast<std::uint32_t>(i) & ring_mask) * slots + count[i] + (e - list.offset[i]);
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
                     PairList& list) {
  const std::size_t n = particles.size();
  list.offset.assign(n + 1, 0);
  list.partner.clear();
  // When the indices follow the grid (cells are runs of increasing indices, cell by cell in
  // row-major order, as DemSystem's reordering leaves them), the partners j > i of i are in
  // its own cell after it and in the four neighbour cells that come later: (x + 1, y) and
  // the three of row y + 1.  Visited in that order they come out sorted.  Otherwise all nine
  // neighbour cells are searched and the candidates sorted.
  bool grid_ordered = grid.particles.size() == n;
  for (std::size_t k = 0; grid_ordered && k < n; ++k) grid_ordered = grid.particles[k] == k;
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
  for (std::size_t i = 0; i < n; ++i) {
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
    list.partner.insert(list.partner.end(), candidates.begin(), candidates.end());
    list.offset[i + 1] = static_cast<std::uint32_t>(list.partner.size());
  }
  list.shear_N_per_m.assign(list.partner.size(), 0.0);
  list.force_N_per_m.assign(list.partner.size(), Vec2{});
  list.normal_force_N_per_m.assign(list.partner.size(), 0.0);
  list.owner.resize(list.partner.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(list.owner.begin() + list.offset[i], list.owner.begin() + list.offset[i + 1],
              static_cast<std::uint32_t>(i));
  }
  list.sqrt_effective_mass.resize(list.partner.size());
  list.max_index_reach = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double mi = particles.mass_kg_per_m[i];
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      const double mj = particles.mass_kg_per_m[list.partner[e]];
      list.sqrt_effective_mass[e] = std::sqrt(mi * mj / (mi + mj));
      list.max_index_reach =
          std::max(list.max_index_reach, list.partner[e] - static_cast<std::uint32_t>(i));
    }
  }
  assign_contribution_slots(n, list);
  list.bodies.resize(n);
  for (std::size_t p = 0; p < n; ++p) copy_body_state(particles, p, list.bodies[p]);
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
                           const ParticleStore& particles, PairList& new_list) {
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
  for (std::size_t i = 0; i + 1 < new_list.offset.size(); ++i) {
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
