#include "dem/spheres/sphere_contact_lists.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/cell_list.hpp"
#include "dem/wall_candidates.hpp"
#include "dem/wall_springs.hpp"

namespace hgmf::dem {

namespace {

void size_pair_results(SpherePairList& list) {
  const std::size_t m = list.partner.size();
  list.shear_N.assign(m, Vec3{});
  list.force_N.assign(m, Vec3{});
  list.normal_force_N.assign(m, 0.0);
  list.owner_torque_N_m.assign(m, Vec3{});
  list.partner_share.assign(m, SpherePairList::PartnerShare{});
}

// The transposed rows, by a counting sort of the entries by partner (stable: entry order).
void build_partner_rows(const std::size_t n, SpherePairList& list) {
  list.partner_offset.assign(n + 1, 0);
  for (const std::uint32_t j : list.partner) ++list.partner_offset[j + 1];
  for (std::size_t p = 0; p < n; ++p) list.partner_offset[p + 1] += list.partner_offset[p];
  list.partner_entries.resize(list.partner.size());
  list.partner_slot.resize(list.partner.size());
  std::vector<std::uint32_t> fill(list.partner_offset.begin(), list.partner_offset.end() - 1);
  for (std::size_t e = 0; e < list.partner.size(); ++e) {
    const std::uint32_t slot = fill[list.partner[e]]++;
    list.partner_entries[slot] = static_cast<std::uint32_t>(e);
    list.partner_slot[e] = slot;
  }
}

struct RowEntry {
  std::uint32_t partner;
  std::int8_t turns;
};
bool row_less(const RowEntry& a, const RowEntry& b) {
  return a.partner != b.partner ? a.partner < b.partner : a.turns < b.turns;
}
struct ImagePair {
  std::uint32_t owner;
  RowEntry entry;
};

// Calls visit(k) for every grid entry k in the 27 cells around a point.
template <class Visit>
void for_each_near(const SphereCellGrid& grid, const Vec3 point, const Visit& visit) {
  const std::size_t cx = grid.cell_x(point.x);
  const std::size_t cy = grid.cell_y(point.y);
  const std::size_t cz = grid.cell_z(point.z);
  for (std::size_t iz = cz > 0 ? cz - 1 : 0; iz <= std::min(cz + 1, grid.n_z - 1); ++iz) {
    for (std::size_t iy = cy > 0 ? cy - 1 : 0; iy <= std::min(cy + 1, grid.n_y - 1); ++iy) {
      for (std::size_t ix = cx > 0 ? cx - 1 : 0; ix <= std::min(cx + 1, grid.n_x - 1); ++ix) {
        const std::size_t c = grid.cell_index(ix, iy, iz);
        for (std::uint32_t k = grid.cell_start[c]; k < grid.cell_start[c + 1]; ++k) {
          visit(grid.spheres[k]);
        }
      }
    }
  }
}

// The pairs met through an image, each once, under its lower index, sorted.
std::vector<ImagePair> find_image_pairs(const SphereStore& spheres, const SphereCellGrid& grid,
                                        const double skin_m, const PeriodicSector& sector,
                                        const SectorImages& images) {
  const std::size_t n = spheres.size();
  std::vector<ImagePair> found;
  if (images.position_m.size() == n) return found;
  const double max_radius = *std::max_element(spheres.radius_m.begin(), spheres.radius_m.end());
  const double reach_all = 2.0 * max_radius + skin_m;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = spheres.position_m[i];
    if (distance_to_face_m(sector, xi, 0) >= reach_all &&
        distance_to_face_m(sector, xi, 1) >= reach_all) {
      continue;  // no image comes within reach
    }
    const double ri = spheres.radius_m[i];
    for_each_near(grid, xi, [&](const std::uint32_t k) {
      if (k < n) return;
      const std::uint32_t source = images.source[k - n];
      const int s = images.turns[k - n];
      const double reach = ri + spheres.radius_m[source] + skin_m;
      if (!(norm2(images.position_m[k] - xi) < reach * reach)) return;
      if (source == i) {
        const double rho = std::sqrt(xi.x * xi.x + xi.z * xi.z);
        throw RunError(fmt::format(
            "periodic sector of {} deg: sphere {} at rho = {} m is within reach of its own "
            "image (the sector is narrower than a bead there); close the axis with a "
            "frictionless revolved core of radius at least 2 d / Theta = {} m, or use a "
            "quadrant or half with mirror planes (docs/dem.md, \"The sector\")",
            sector.angle_rad * 180.0 / pi, spheres.id[i], rho,
            sector_core_radius_m(sector, 2.0 * max_radius)));
      }
      if (i < source) {
        found.push_back({static_cast<std::uint32_t>(i), {source, static_cast<std::int8_t>(s)}});
      } else {
        found.push_back(
            {source,
             {static_cast<std::uint32_t>(i), static_cast<std::int8_t>(sector.normalised(-s))}});
      }
    });
  }
  const auto less = [](const ImagePair& a, const ImagePair& b) {
    return a.owner != b.owner ? a.owner < b.owner : row_less(a.entry, b.entry);
  };
  const auto same = [](const ImagePair& a, const ImagePair& b) {
    return a.owner == b.owner && a.entry.partner == b.entry.partner &&
           a.entry.turns == b.entry.turns;
  };
  std::sort(found.begin(), found.end(), less);
  found.erase(std::unique(found.begin(), found.end(), same), found.end());
  return found;
}

void assign_wall_entries(const std::size_t n, const std::vector<WallCandidate>& found,
                         SphereWallList& list) {
  assign_wall_topology(found, n, list.offset, list.sphere, list.wall, list.segment);
  const std::size_t m = found.size();
  list.parameter.assign(m, 0.0);
  list.shear_N.assign(m, Vec3{});
  list.force_N.assign(m, Vec3{});
  list.normal_force_N.assign(m, 0.0);
  list.torque_N_m.assign(m, Vec3{});
}

}  // namespace

void build_sphere_pair_list(const SphereStore& spheres, const SphereCellGrid& grid,
                            const double skin_m, SpherePairList& list,
                            const PeriodicSector* const sector, const SectorImages* const images) {
  const std::size_t n = spheres.size();
  const std::span<const Vec3> binned =
      images != nullptr ? std::span<const Vec3>(images->position_m) : spheres.position_m;
  const std::vector<ImagePair> image_pairs =
      sector != nullptr && images != nullptr
          ? find_image_pairs(spheres, grid, skin_m, *sector, *images)
          : std::vector<ImagePair>{};
  auto next_image_pair = image_pairs.begin();
  list.offset.assign(n + 1, 0);
  list.owner.clear();
  list.partner.clear();
  list.turns.clear();
  list.sqrt_effective_mass.clear();
  std::vector<RowEntry> row;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = spheres.position_m[i];
    const double ri = spheres.radius_m[i];
    row.clear();
    for_each_near(grid, xi, [&](const std::uint32_t j) {
      if (j <= i || j >= n) return;  // each pair once; images are found above
      const double reach = ri + spheres.radius_m[j] + skin_m;
      if (norm2(binned[j] - xi) < reach * reach) row.push_back({j, 0});
    });
    for (; next_image_pair != image_pairs.end() && next_image_pair->owner == i; ++next_image_pair) {
      row.push_back(next_image_pair->entry);
    }
    std::sort(row.begin(), row.end(), row_less);  // a fixed order, whatever the cells' order
    for (const RowEntry& entry : row) {
      list.owner.push_back(static_cast<std::uint32_t>(i));
      list.partner.push_back(entry.partner);
      list.turns.push_back(entry.turns);
      const double mi = spheres.mass_kg[i];
      const double mj = spheres.mass_kg[entry.partner];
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
  std::vector<WallCandidate> found;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double gap = plane_distance_m(walls[w], spheres.position_m[i]) - spheres.radius_m[i];
      // The far side of a one-sided plane is out of reach: a sphere there is not pushed.
      if (gap < skin_m && gap > -2.0 * spheres.radius_m[i]) {
        found.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w), 0});
      }
    }
  }
  assign_wall_entries(n, found, list);
}

void build_sphere_revolved_wall_list(const SphereStore& spheres,
                                     const std::span<const RevolvedWall> walls, const double skin_m,
                                     SphereWallList& list) {
  const std::size_t n = spheres.size();
  if (walls.empty() || n == 0) {
    assign_wall_entries(n, {}, list);
    return;
  }
  std::vector<Vec2> meridian(n);
  for (std::size_t p = 0; p < n; ++p)
    meridian[p] = meridian_point(spheres.position_m[p]).meridian_m;
  std::vector<Wall> profiles;
  profiles.reserve(walls.size());
  for (const RevolvedWall& wall : walls) profiles.push_back(wall.profile);
  const double max_radius = *std::max_element(spheres.radius_m.begin(), spheres.radius_m.end());
  CellGrid grid;
  build_cell_grid(meridian, 2.0 * max_radius + skin_m, grid);
  assign_wall_entries(n, find_wall_candidates(meridian, spheres.radius_m, grid, profiles, skin_m),
                      list);
}

void transfer_sphere_pair_history(const SpherePairList& old_list,
                                  const std::span<const ParticleId> old_ids,
                                  const SphereStore& spheres, SpherePairList& new_list,
                                  const PeriodicSector* const sector) {
  for (std::size_t e = 0; e < old_list.n_entries(); ++e) {
    if (old_list.shear_N[e] == Vec3{}) continue;
    std::uint32_t a = spheres.index_of_id[old_ids[old_list.owner[e]]];
    std::uint32_t b = spheres.index_of_id[old_ids[old_list.partner[e]]];
    int s = old_list.turns[e];
    Vec3 spring = old_list.shear_N[e];
    if (a > b) {
      // The spring is the force on the owner in its frame: the partner takes minus it, in
      // its own frame turned by R(-s Theta).
      std::swap(a, b);
      if (s != 0 && sector != nullptr) spring = sector->turn(-s)(spring);
      spring = -spring;
      s = sector != nullptr ? sector->normalised(-s) : -s;
    }
    if (s < -1 || s > 1) continue;  // not an image the lists hold
    const auto first = new_list.partner.begin() + new_list.offset[a];
    const auto last = new_list.partner.begin() + new_list.offset[a + 1];
    for (auto found = std::lower_bound(first, last, b); found != last && *found == b; ++found) {
      const auto k = static_cast<std::size_t>(found - new_list.partner.begin());
      if (new_list.turns[k] == s) {
        new_list.shear_N[k] = spring;
        break;
      }
    }
  }
}

void transfer_sphere_wall_history(const SphereWallList& old_list,
                                  const std::span<const ParticleId> old_ids,
                                  const SphereStore& spheres, SphereWallList& new_list) {
  carry_wall_springs<Vec3>(
      [&](const std::size_t e) {
        return WallSpringKey{old_ids[old_list.sphere[e]], old_list.wall[e], old_list.segment[e]};
      },
      old_list.shear_N,
      [&](const std::size_t e) {
        return WallSpringKey{spheres.id[new_list.sphere[e]], new_list.wall[e], new_list.segment[e]};
      },
      new_list.shear_N);
}

void turn_history_with_wraps(const PeriodicSector& sector, const std::span<const std::int8_t> wraps,
                             SpherePairList& pairs,
                             const std::span<SphereWallList* const> wall_lists) {
  for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
    const int wi = wraps[pairs.owner[e]];
    const int wk = wraps[pairs.partner[e]];
    if (wi == 0 && wk == 0) continue;
    if (wi != 0) pairs.shear_N[e] = sector.turn(wi)(pairs.shear_N[e]);
    pairs.turns[e] = static_cast<std::int8_t>(sector.normalised(pairs.turns[e] + wi - wk));
  }
  for (SphereWallList* const list : wall_lists) {
    for (std::size_t e = 0; e < list->n_entries(); ++e) {
      const int w = wraps[list->sphere[e]];
      if (w != 0) list->shear_N[e] = sector.turn(w)(list->shear_N[e]);
    }
  }
}

}  // namespace hgmf::dem
