#pragma once
// Reordering of one per-particle array for locality (ParticleStore::permute,
// SphereStore::permute): new index k holds the value at old index new_to_old[k].
#include <cstdint>
#include <span>
#include <vector>

namespace hgmf::dem {

template <class T>
void apply_permutation(std::vector<T>& values, const std::span<const std::uint32_t> new_to_old,
                       const int n_threads = 1) {
  std::vector<T> reordered(values.size());
  const auto n = static_cast<long>(values.size());
#pragma omp parallel for schedule(static) num_threads(n_threads) if (n_threads > 1)
  for (long k = 0; k < n; ++k) {
    reordered[static_cast<std::size_t>(k)] = values[new_to_old[static_cast<std::size_t>(k)]];
  }
  values.swap(reordered);
}

}  // namespace hgmf::dem
