#include "sphere_reference_bed.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "dem/random.hpp"
#include "dem/spheres/sphere_cell_grid.hpp"
#include "dem/spheres/sphere_contact_lists.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::bench {

double SphereReferenceBedParams::height_m() const noexcept {
  const double sphere_volume = pi / 6.0 * diameter_m * diameter_m * diameter_m;
  return static_cast<double>(n_spheres) * sphere_volume / (solid_fraction * width_m * width_m);
}

SphereReferenceBed make_sphere_reference_bed(const SphereReferenceBedParams& params) {
  dem::Random random(params.seed);
  const std::size_t n = params.n_spheres;
  const double radius = 0.5 * params.diameter_m;
  const double height = params.height_m();
  const Vec3 box{params.width_m, height, params.width_m};
  dem::SphereStore store;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 centre{random.uniform(0.0, box.x), random.uniform(0.0, box.y),
                      random.uniform(0.0, box.z)};
    store.add(centre, radius, 1.0, 0, {}, {});
  }
  dem::SphereCellGrid grid;
  dem::SpherePairList pairs;
  std::vector<Vec3> push(n);
  for (std::size_t sweep = 0; sweep < params.n_sweeps; ++sweep) {
    // The radius grows from 70 % to 100 % over the first half of the sweeps (as in 2D).
    const double growth = std::min(
        1.0, 0.7 + 0.3 * static_cast<double>(sweep) / (0.5 * static_cast<double>(params.n_sweeps)));
    const double r = growth * radius;
    std::fill(store.radius_m.begin(), store.radius_m.end(), r);
    dem::build_sphere_cell_grid(store.position_m, 2.0 * radius, grid);
    dem::build_sphere_pair_list(store, grid, 0.0, pairs);
    std::fill(push.begin(), push.end(), Vec3{});
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t e = pairs.offset[i]; e < pairs.offset[i + 1]; ++e) {
        const std::uint32_t j = pairs.partner[e];
        const Vec3 offset = store.position_m[j] - store.position_m[i];
        const double distance = norm(offset);
        const double overlap = 2.0 * r - distance;
        if (overlap <= 0.0 || distance == 0.0) continue;
        // Each sphere moves 20 % of the overlap away (a damped Jacobi sweep, as in 2D).
        const Vec3 shift = (0.2 * overlap / distance) * offset;
        push[i] -= shift;
        push[j] += shift;
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      Vec3 x = store.position_m[k] + push[k];
      x.x = std::clamp(x.x, r, box.x - r);
      x.y = std::clamp(x.y, r, box.y - r);
      x.z = std::clamp(x.z, r, box.z - r);
      store.position_m[k] = x;
    }
  }
  return {store.position_m, radius};
}

}  // namespace hgmf::bench
