#include "dem/spheres/sphere_contact_lists.hpp"

#include <algorithm>
#include <cmath>

namespace hgmf::dem {

namespace {

void size_pair_results(SpherePairList& list) {
  const std::size_t m = list.partner.size();
  list.shear_N.assign(m, Vec3{});
  list.force_N.assign(m, Vec3{});
  list.normal_force_N.assign(m, 0.0);
  list.owner_torque_N_m.assign(m, Vec3{});
  list.partner_torque_N_m.assign(m, Vec3{});
}

// The transposed rows, by a counting sort of the entries by partner (stable: entry order).
void build_partner_rows(const std::size_t n, SpherePairList& list) {
  list.partner_offset.assign(n + 1, 0);
  for (const std::uint32_t j : list.partner) ++list.partner_offset[j + 1];
  for (std::size_t p = 0; p < n; ++p) list.partner_offset[p + 1] += list.partner_offset[p];
  list.partner_entries.resize(list.partner.size());
  std::vector<std::uint32_t> fill(list.partner_offset.begin(), list.partner_offset.end() - 1);
  for (std::size_t e = 0; e < list.partner.size(); ++e) {
    list.partner_entries[fill[list.partner[e]]++] = static_cast<std::uint32_t>(e);
  }
}

}  // namespace

void build_sphere_pair_list(const SphereStore& spheres, const SphereCellGrid& grid,
                            const double skin_m, SpherePairList& list) {
  const std::size_t n = spheres.size();
  list.offset.assign(n + 1, 0);
  list.owner.clear();
  list.partner.clear();
  list.sqrt_effective_mass.clear();
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = spheres.position_m[i];
    const double ri = spheres.radius_m[i];
    const std::size_t cx = grid.cell_x(xi.x);
    const std::size_t cy = grid.cell_y(xi.y);
    const std::size_t cz = grid.cell_z(xi.z);
    row.clear();
    for (std::size_t iz = cz > 0 ? cz - 1 : 0; iz <= std::min(cz + 1, grid.n_z - 1); ++iz) {
      for (std::size_t iy = cy > 0 ? cy - 1 : 0; iy <= std::min(cy + 1, grid.n_y - 1); ++iy) {
        for (std::size_t ix = cx > 0 ? cx - 1 : 0; ix <= std::min(cx + 1, grid.n_x - 1); ++ix) {
          const std::size_t c = grid.cell_index(ix, iy, iz);
          for (std::uint32_t k = grid.cell_start[c]; k < grid.cell_start[c + 1]; ++k) {
            const std::uint32_t j = grid.spheres[k];
            if (j <= i) continue;
            const double reach = ri + spheres.radius_m[j] + skin_m;
            if (norm2(spheres.position_m[j] - xi) < reach * reach) row.push_back(j);
          }
        }
      }
    }
    std::sort(row.begin(), row.end());  // a fixed order, whatever the cells' order
    for (const std::uint32_t j : row) {
      list.owner.push_back(static_cast<std::uint32_t>(i));
      list.partner.push_back(j);
      const double mi = spheres.mass_kg[i];
      const double mj = spheres.mass_kg[j];
      list.sqrt_effective_mass.push_back(std::sqrt(mi * mj / (mi + mj)));
    }
    list.offset[i + 1] = static_cast<std::uint32_t>(list.partner.size());
  }
  build_partner_rows(n, list);
  size_pair_results(list);
}

void build_sphere_wall_list(const SphereStore& spheres, const std::span<const PlaneWall> walls,
                            const double skin_m, SphereWallList& list) {
  const std::size_t n = spheres.size();
  list.offset.assign(n + 1, 0);
  list.sphere.clear();
  list.wall.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double gap = plane_distance_m(walls[w], spheres.position_m[i]) - spheres.radius_m[i];
      // The far side of a one-sided plane is out of reach: a sphere there is not pushed.
      if (gap < skin_m && gap > -2.0 * spheres.radius_m[i]) {
        list.sphere.push_back(static_cast<std::uint32_t>(i));
        list.wall.push_back(static_cast<std::uint32_t>(w));
      }
    }
    list.offset[i + 1] = static_cast<std::uint32_t>(list.sphere.size());
  }
  const std::size_t m = list.sphere.size();
  list.shear_N.assign(m, Vec3{});
  list.force_N.assign(m, Vec3{});
  list.normal_force_N.assign(m, 0.0);
  list.torque_N_m.assign(m, Vec3{});
}

void transfer_sphere_pair_history(const SpherePairList& old_list,
                                  const std::span<const ParticleId> old_ids,
                                  const SphereStore& spheres, SpherePairList& new_list) {
  for (std::size_t e = 0; e < old_list.n_entries(); ++e) {
    if (old_list.shear_N[e] == Vec3{}) continue;
    std::uint32_t a = spheres.index_of_id[old_ids[old_list.owner[e]]];
    std::uint32_t b = spheres.index_of_id[old_ids[old_list.partner[e]]];
    double sign = 1.0;
    if (a > b) {
      std::swap(a, b);
      sign = -1.0;
    }
    const auto first = new_list.partner.begin() + new_list.offset[a];
    const auto last = new_list.partner.begin() + new_list.offset[a + 1];
    const auto found = std::lower_bound(first, last, b);
    if (found == last || *found != b) continue;  // the pair has left the list
    const auto k = static_cast<std::size_t>(found - new_list.partner.begin());
    new_list.shear_N[k] = sign * old_list.shear_N[e];
  }
}

void transfer_sphere_wall_history(const SphereWallList& old_list,
                                  const std::span<const ParticleId> old_ids,
                                  const SphereStore& spheres, SphereWallList& new_list) {
  for (std::size_t e = 0; e < old_list.n_entries(); ++e) {
    if (old_list.shear_N[e] == Vec3{}) continue;
    const std::uint32_t p = spheres.index_of_id[old_ids[old_list.sphere[e]]];
    for (std::uint32_t k = new_list.offset[p]; k < new_list.offset[p + 1]; ++k) {
      if (new_list.wall[k] == old_list.wall[e]) {
        new_list.shear_N[k] = old_list.shear_N[e];
        break;
      }
    }
  }
}

}  // namespace hgmf::dem
