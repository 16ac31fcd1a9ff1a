// The reordering by cell copies only the indices that move (permutation.hpp): the result
// must be that of applying the whole permutation, and the stores' id lookup must follow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "dem/particle_store.hpp"
#include "dem/permutation.hpp"
#include "dem/random.hpp"

namespace hgmf::dem {
namespace {

// new index k holds old index new_to_old[k], written out directly.
std::vector<double> permuted_directly(const std::vector<double>& values,
                                      const std::vector<std::uint32_t>& new_to_old) {
  std::vector<double> result(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) result[k] = values[new_to_old[k]];
  return result;
}

constexpr std::size_t n_particles = 100;

// A permutation of 0..99 that is the identity except in two swaps and one rotated run, as a
// list rebuild's reordering looks when some particles changed cell.
std::vector<std::uint32_t> mostly_identity() {
  std::vector<std::uint32_t> p(n_particles);
  std::iota(p.begin(), p.end(), 0U);
  p[3] = 17;
  p[17] = 3;
  p[40] = 41;
  p[41] = 40;
  for (std::uint32_t k = 60; k < 89; ++k) p[k] = k + 1;
  p[89] = 60;
  return p;
}

TEST(Permutation, MovedIndicesAreThoseThatChange) {
  const std::vector<std::uint32_t> p = mostly_identity();
  const std::vector<std::uint32_t> moved = moved_indices(p);
  std::vector<std::uint32_t> expected{3, 17, 40, 41};
  for (std::uint32_t k = 60; k < 90; ++k) expected.push_back(k);
  EXPECT_EQ(moved, expected);
  std::vector<std::uint32_t> identity(50);
  std::iota(identity.begin(), identity.end(), 0U);
  EXPECT_TRUE(moved_indices(identity).empty());
}

TEST(Permutation, CopyingTheMovedIndicesGivesTheWholePermutation) {
  Random random(7);
  std::vector<double> values(n_particles);
  for (double& v : values) v = random.uniform();
  for (const int threads : {1, 2}) {
    // A random permutation: the indices sorted by random keys.
    std::vector<double> keys(n_particles);
    for (double& key : keys) key = random.uniform();
    std::vector<std::uint32_t> shuffled(n_particles);
    std::iota(shuffled.begin(), shuffled.end(), 0U);
    std::sort(shuffled.begin(), shuffled.end(),
              [&](const std::uint32_t a, const std::uint32_t b) { return keys[a] < keys[b]; });
    for (const std::vector<std::uint32_t>& p : {mostly_identity(), shuffled}) {
      std::vector<double> permuted = values;
      apply_permutation(permuted, p, moved_indices(p), threads);
      EXPECT_EQ(permuted, permuted_directly(values, p));
    }
  }
}

TEST(Permutation, TheStoreFindsEveryParticleByIdAfterwards) {
  ParticleStore store;
  for (std::size_t k = 0; k < n_particles; ++k)
    store.add(Vec2{1e-3 * static_cast<double>(k), 0.0}, 1e-4, 2600.0, MaterialIndex{0}, Vec2{},
              0.0);
  const std::vector<std::uint32_t> p = mostly_identity();
  store.permute(p);
  for (std::size_t k = 0; k < store.size(); ++k) {
    EXPECT_EQ(store.id[k], p[k]);
    EXPECT_EQ(store.index_of_id[store.id[k]], k);
    EXPECT_EQ(store.position_m[k].x, 1e-3 * p[k]);
  }
}

}  // namespace
}  // namespace hgmf::dem
