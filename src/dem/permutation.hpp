#pragma once
// Reordering of the per-particle arrays for locality (ParticleStore::permute,
// SphereStore::permute): new index k holds the value at old index new_to_old[k].
//
// A list rebuild reorders by cell, and between two rebuilds few particles change cell: on
// average a fifth of the indices move (the default bed's generation, where the top layer
// is being pressed), and in a settled bed almost none.  So only the moved indices are
// copied; the others already hold their values.  The result is that of the whole
// permutation.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hgmf::dem {

/// The indices k with new_to_old[k] != k, in increasing order.
[[nodiscard]] inline std::vector<std::uint32_t> moved_indices(
    const std::span<const std::uint32_t> new_to_old) {
  std::vector<std::uint32_t> moved;
  for (std::size_t k = 0; k < new_to_old.size(); ++k) {
    if (new_to_old[k] != k) moved.push_back(static_cast<std::uint32_t>(k));
  }
  return moved;
}

/// Applies the permutation to `values`, given its moved indices (moved_indices): their new
/// values are all read before any is written, since a moved index's old value goes to
/// another moved index.
template <class T>
void apply_permutation(std::vector<T>& values, const std::span<const std::uint32_t> new_to_old,
                       const std::span<const std::uint32_t> moved, const int n_threads = 1) {
  std::vector<T> moved_values(moved.size());
  const auto n = static_cast<long>(moved.size());
#pragma omp parallel num_threads(n_threads) if (n_threads > 1)
  {
#pragma omp for schedule(static)
    for (long k = 0; k < n; ++k) {
      moved_values[static_cast<std::size_t>(k)] =
          values[new_to_old[moved[static_cast<std::size_t>(k)]]];
    }
#pragma omp for schedule(static)
    for (long k = 0; k < n; ++k) {
      values[moved[static_cast<std::size_t>(k)]] = moved_values[static_cast<std::size_t>(k)];
    }
  }
}

/// Applies the permutation to every one of `arrays` (one per-particle array each); returns
/// its moved indices, for what the caller keeps beside them (an id lookup).
template <class... Arrays>
std::vector<std::uint32_t> apply_permutation_to_all(const std::span<const std::uint32_t> new_to_old,
                                                    const int n_threads, Arrays&... arrays) {
  std::vector<std::uint32_t> moved = moved_indices(new_to_old);
  (apply_permutation(arrays, new_to_old, moved, n_threads), ...);
  return moved;
}

}  // namespace hgmf::dem
