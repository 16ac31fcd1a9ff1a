#include "reference_bed.hpp"

#include <algorithm>
#include <cmath>

#include "dem/cell_list.hpp"
#include "dem/neighbour_lists.hpp"
#include "dem/particle_store.hpp"
#include "dem/random.hpp"

namespace hgmf::bench {

ReferenceBed make_reference_bed(const ReferenceBedParams& params) {
  dem::Random random(params.seed);
  ReferenceBed bed;
  const std::size_t n = params.n_particles;
  // Sizes in the ratio 1:2:1, in a seeded random order.
  constexpr int pattern[4] = {0, 1, 1, 2};
  for (std::size_t k = 0; k < n; ++k) {
    bed.radii_m.push_back(0.5 * params.diameters_m[pattern[k % 4]]);
  }
  for (std::size_t k = n; k > 1; --k) {
    const auto other = static_cast<std::size_t>(random.uniform() * static_cast<double>(k));
    std::swap(bed.radii_m[k - 1], bed.radii_m[std::min(other, k - 1)]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    bed.centres_m.push_back(
        {random.uniform(0.0, params.width_m), random.uniform(0.0, params.height_m)});
  }
  dem::ParticleStore store;
  for (std::size_t k = 0; k < n; ++k) {
    store.add(bed.centres_m[k], bed.radii_m[k], 1.0, 0, {}, 0.0);
  }
  const double max_radius = *std::max_element(bed.radii_m.begin(), bed.radii_m.end());
  dem::CellGrid grid;
  dem::PairList pairs;
  std::vector<Vec2> push(n);
  for (std::size_t sweep = 0; sweep < params.n_sweeps; ++sweep) {
    // Radii grow from 70 % to 100 % over the first half of the sweeps.
    const double growth = std::min(
        1.0, 0.7 + 0.3 * static_cast<double>(sweep) / (0.5 * static_cast<double>(params.n_sweeps)));
    for (std::size_t k = 0; k < n; ++k) store.radius_m[k] = growth * bed.radii_m[k];
    dem::build_cell_grid(store.position_m, 2.0 * max_radius, grid);
    dem::build_pair_list(store, grid, 0.0, pairs);
    std::fill(push.begin(), push.end(), Vec2{});
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t e = pairs.offset[i]; e < pairs.offset[i + 1]; ++e) {
        const std::uint32_t j = pairs.partner[e];
        const Vec2 offset = store.position_m[j] - store.position_m[i];
        const double distance = norm(offset);
        const double overlap = store.radius_m[i] + store.radius_m[j] - distance;
        if (overlap <= 0.0 || distance == 0.0) continue;
        // Each disk moves 40 % of the overlap away (a damped Jacobi sweep).
        const Vec2 shift = (0.2 * overlap / distance) * offset;
        push[i] -= shift;
        push[j] += shift;
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double r = store.radius_m[k];
      Vec2 x = store.position_m[k] + push[k];
      x.x = std::clamp(x.x, r, params.width_m - r);
      x.y = std::clamp(x.y, r, params.height_m - r);
      store.position_m[k] = x;
    }
  }
  bed.centres_m = store.position_m;
  return bed;
}

}  // namespace hgmf::bench
