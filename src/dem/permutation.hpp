#pragma once
// Reordering of one per-particle array for locality (ParticleStore::permute,
// SphereStore::permute): new index k holds the value at old index new_to_old[k].
#include <cstdint>
#include <span>
#include <vector>

namespace hgmf::dem {

template <class T>
void apply_permutation(std::vector<T>& values, const std::span<const std::uint32_t> new_to_old) {
  std::vector<T> reordered(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) reordered[k] = values[new_to_old[k]];
  values.swap(reordered);
}

}  // namespace hgmf::dem
