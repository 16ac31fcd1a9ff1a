#include "dem/scenarios/confined_compression.hpp"

#include <algorithm>
#include <cmath>

namespace hgmf::dem {

std::vector<CurvePoint> compress_bed(BoxBed box, const ConfinedCompressionParams& params,
                                     double& initial_height_m, const ProgressCallback& progress) {
  DemSystem& system = box.system;
  const double width = box.width_m;
  const double top = highest_particle_top_m(system);
  initial_height_m = top;  // the floor is at y = 0
  const double solid_area = particle_area_m2(system);
  Wall indenter =
      make_segment_wall({-0.5 * width, top}, {1.5 * width, top}, system.wall(box.bottom).material);
  indenter.drive = WallDrive::velocity;
  indenter.velocity_m_per_s = {0.0, -params.indenter_speed_m_per_s};
  const WallId indenter_id = system.add_wall(indenter);
  std::vector<CurvePoint> curve;
  curve.push_back({0.0, 0.0, 1.0 - solid_area / (width * initial_height_m)});
  const double dt =
      system.time_step_s() > 0.0 ? system.time_step_s() : system.recommended_time_step_s(0.2);
  for (std::size_t k = 1; k <= params.n_points; ++k) {
    const double strain =
        params.max_axial_strain * static_cast<double>(k) / static_cast<double>(params.n_points);
    const double target_y = top - strain * initial_height_m;
    const double remaining = system.wall(indenter_id).vertices_m[0].y - target_y;
    const auto n_steps = static_cast<std::size_t>(
        std::max(1.0, std::round(remaining / (params.indenter_speed_m_per_s * dt))));
    system.step(n_steps);
    const double height = system.wall(indenter_id).vertices_m[0].y;
    const double stress = system.wall(indenter_id).pushing_force_N_per_m({0.0, -1.0}) / width;
    curve.push_back(
        {(top - height) / initial_height_m, stress, 1.0 - solid_area / (width * height)});
    report_progress(progress, static_cast<double>(k) / static_cast<double>(params.n_points),
                    "confined compression");
    if (stress > params.max_axial_stress_Pa) break;
  }
  return curve;
}

ConfinedCompressionResult run_confined_compression(const ConfinedCompressionParams& params,
                                                   const ProgressCallback& progress) {
  const auto stage = [&](const double offset, const double share) {
    return ProgressCallback(
        [&progress, offset, share](const double fraction, const std::string_view what) {
          report_progress(progress, offset + share * fraction, what);
        });
  };
  BoxBed box = make_box_bed(params.box, stage(0.0, 0.5));
  ConfinedCompressionResult result;
  result.bed = box.bed;
  result.n_particles = box.system.particles().size();
  result.curve = compress_bed(std::move(box), params, result.initial_height_m, stage(0.5, 0.5));
  return result;
}

}  // namespace hgmf::dem
