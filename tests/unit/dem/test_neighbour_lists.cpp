// Cell grid and Verlet lists against brute force; history carried across a rebuild.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "dem/cell_list.hpp"
#include "dem/neighbour_lists.hpp"
#include "dem/random.hpp"

namespace hgmf::dem {
namespace {

ParticleStore random_particles(const std::size_t n, const std::uint64_t seed) {
  ParticleStore store;
  Random random(seed);
  for (std::size_t k = 0; k < n; ++k) {
    store.add({random.uniform(0.0, 0.01), random.uniform(0.0, 0.01)}, random.uniform(1e-4, 2e-4),
              2600.0, 0, {}, 0.0);
  }
  return store;
}

TEST(NeighbourLists, PairListMatchesBruteForce) {
  const ParticleStore store = random_particles(500, 7);
  const double skin = 5e-5;
  CellGrid grid;
  build_cell_grid(store.position_m, 2 * 2e-4 + skin, grid);
  PairList list;
  build_pair_list(store, grid, skin, list);
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::uint32_t i = 0; i + 1 < list.offset.size(); ++i) {
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      listed.insert({i, list.partner[e]});
    }
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t i = 0; i < store.size(); ++i) {
    for (std::uint32_t j = i + 1; j < store.size(); ++j) {
      const double reach = store.radius_m[i] + store.radius_m[j] + skin;
      if (norm2(store.position_m[j] - store.position_m[i]) < reach * reach) expected.insert({i, j});
    }
  }
  EXPECT_EQ(listed, expected);
  EXPECT_FALSE(expected.empty());
  // Each entry knows its row, and max_index_reach is the largest partner - owner (the force
  // stage's threads rely on it to find the entries that reach into another block).
  std::uint32_t reach = 0;
  for (std::uint32_t i = 0; i + 1 < list.offset.size(); ++i) {
    for (std::uint32_t e = list.offset[i]; e < list.offset[i + 1]; ++e) {
      EXPECT_EQ(list.owner[e], i);
      reach = std::max(reach, list.partner[e] - i);
    }
  }
  EXPECT_EQ(list.max_index_reach, reach);
}

TEST(NeighbourLists, HistorySurvivesReordering) {
  ParticleStore store = random_particles(200, 3);
  const double skin = 5e-5;
  CellGrid grid;
  build_cell_grid(store.position_m, 2 * 2e-4 + skin, grid);
  PairList old_list;
  build_pair_list(store, grid, skin, old_list);
  ASSERT_GT(old_list.n_entries(), 0U);
  // Give every spring a value that names its pair: 1000 (id_i + 1) + id_j + 1 (ids = indices
  // before the reordering).
  for (std::uint32_t i = 0; i + 1 < old_list.offset.size(); ++i) {
    for (std::uint32_t e = old_list.offset[i]; e < old_list.offset[i + 1]; ++e) {
      old_list.shear_N_per_m[e] =
          1000.0 * (static_cast<double>(i) + 1.0) + static_cast<double>(old_list.partner[e]) + 1.0;
    }
  }
  const std::vector<ParticleId> old_ids = store.id;
  std::vector<std::uint32_t> reversed(store.size());
  for (std::size_t k = 0; k < store.size(); ++k) {
    reversed[k] = static_cast<std::uint32_t>(store.size() - 1 - k);
  }
  store.permute(reversed);
  build_cell_grid(store.position_m, 2 * 2e-4 + skin, grid);
  PairList new_list;
  build_pair_list(store, grid, skin, new_list);
  transfer_pair_history(old_list, old_ids, store, new_list);
  ASSERT_EQ(new_list.n_entries(), old_list.n_entries());
  for (std::uint32_t i = 0; i + 1 < new_list.offset.size(); ++i) {
    for (std::uint32_t e = new_list.offset[i]; e < new_list.offset[i + 1]; ++e) {
      const ParticleId a = store.id[i];
      const ParticleId b = store.id[new_list.partner[e]];
      // Old storage had (min id, max id) as (i, j).  The tangent component is the same seen
      // from either particle, so it comes back unchanged whichever order the pair has now.
      const double named = 1000.0 * (static_cast<double>(std::min(a, b)) + 1.0) +
                           static_cast<double>(std::max(a, b)) + 1.0;
      EXPECT_EQ(new_list.shear_N_per_m[e], named);
    }
  }
}

}  // namespace
}  // namespace hgmf::dem
