// The reordering by cell copies only the indices that move (permutation.hpp): the result
// must be that of applying the whole permutation, and the stores' id lookup must follow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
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

// A permutation that is the identity except in a few scattered swaps and one rotated run,
// as a list rebuild's reordering looks when some particles changed cell.
std::vector<std::uint32_t> mostly_identity(const std::size_t n) {
  std::vector<std::uint32_t> p(n);
  std::iota(p.begin(), p.end(), 0U);
  std::swap(p[3], p[17]);
  std::swap(p[40], p[41]);
  std::rotate(p.begin() + 60, p.begin() + 61, p.begin() + 90);
  return p;
}

TEST(Permutation, MovedIndicesAreThoseThatChange) {
  const std::vector<std::uint32_t> p = mostly_identity(100);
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
  std::vector<double> values(100);
  for (double& v : values) v = random.uniform();
  for (const int threads : {1, 2}) {
    std::vector<std::uint32_t> shuffled(values.size());
    std::iota(shuffled.begin(), shuffled.end(), 0U);
    for (std::size_t k = shuffled.size(); k > 1; --k) {
      const auto other =
          std::min(static_cast<std::size_t>(random.uniform() * static_cast<double>(k)), k - 1);
      std::swap(shuffled[k - 1], shuffled[other]);
    }
    for (const std::vector<std::uint32_t>& p : {mostly_identity(values.size()), shuffled}) {
      std::vector<double> permuted = values;
      apply_permutation(permuted, p, moved_indices(p), threads);
      EXPECT_EQ(permuted, permuted_directly(values, p));
    }
  }
}

TEST(Permutation, TheStoreFindsEveryParticleByIdAfterwards) {
  ParticleStore store;
  for (int k = 0; k < 100; ++k)
    store.add(Vec2{1e-3 * k, 0.0}, 1e-4, 2600.0, MaterialIndex{0}, Vec2{}, 0.0);
  const std::vector<std::uint32_t> p = mostly_identity(store.size());
  store.permute(p);
  for (std::size_t k = 0; k < store.size(); ++k) {
    EXPECT_EQ(store.id[k], p[k]);
    EXPECT_EQ(store.index_of_id[store.id[k]], k);
    EXPECT_EQ(store.position_m[k].x, 1e-3 * p[k]);
  }
}

}  // namespace
}  // namespace hgmf::dem
