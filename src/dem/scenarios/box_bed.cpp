#include "dem/scenarios/box_bed.hpp"

#include <algorithm>

#include "core/constants.hpp"

namespace hgmf::dem {

double highest_particle_top_m(const DemSystem& system) {
  const ParticleStore& p = system.particles();
  double top = -1e300;
  for (std::size_t k = 0; k < p.size(); ++k) top = std::max(top, p.position_m[k].y + p.radius_m[k]);
  return top;
}

double particle_area_m2(const DemSystem& system) {
  double area = 0.0;
  for (const double r : system.particles().radius_m) area += pi * r * r;
  return area;
}

BoxBed make_box_bed(const BoxBedParams& params, const ProgressCallback& progress) {
  BoxBed box{DemSystem(params.dem), 0, 0, 0, 0, params.width_m, {}};
  box.material = box.system.add_material(params.material);
  BedGenerationParams bed = params.bed;
  bed.x_min_m = 0.0;
  bed.x_max_m = params.width_m;
  bed.floor_y_m = 0.0;
  // Side walls tall enough for the loose placement zone of the last layer (solid
  // fraction 0.35) on top of the bed (about 0.8), with room to spare.
  double mean_area = 0.0;
  for (std::size_t c = 0; c < bed.real_diameters_m.size(); ++c) {
    const double d = bed.size_amplification * bed.real_diameters_m[c];
    mean_area += bed.number_ratio[c] * 0.25 * pi * d * d;
  }
  double ratio_sum = 0.0;
  for (const double r : bed.number_ratio) ratio_sum += r;
  mean_area /= ratio_sum;
  const double solid = mean_area * static_cast<double>(bed.n_particles);
  const double wall_height =
      3.0 * (solid / (0.8 * params.width_m) +
             solid / (0.35 * params.width_m * static_cast<double>(bed.n_layers)));
  box.bottom =
      box.system.add_wall(make_segment_wall({0.0, 0.0}, {params.width_m, 0.0}, params.wall));
  box.left = box.system.add_wall(make_segment_wall({0.0, 0.0}, {0.0, wall_height}, params.wall));
  box.right = box.system.add_wall(
      make_segment_wall({params.width_m, 0.0}, {params.width_m, wall_height}, params.wall));
  box.bed = generate_bed(box.system, box.material, bed, progress);
  return box;
}

}  // namespace hgmf::dem
