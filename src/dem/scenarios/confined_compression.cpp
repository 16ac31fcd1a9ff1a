#include "dem/scenarios/confined_compression.hpp"

#include "dem/scenarios/compression_curve.hpp"

#include <algorithm>
#include <cmath>

namespace hgmf::dem {

namespace {

/// The slice's indenter: a segment wall across the box; stresses per metre of depth over
/// the box's width.
class SliceIndenter {
 public:
  SliceIndenter(DemSystem& system, const WallId indenter, const double width_m,
                const double solid_area_m2)
      : system_(system), indenter_(indenter), width_m_(width_m), solid_area_m2_(solid_area_m2) {}
  [[nodiscard]] double y_m() const { return system_.wall(indenter_).vertices_m[0].y; }
  void step(const std::size_t n) { system_.step(n); }
  [[nodiscard]] double time_step_s() const {
    return system_.time_step_s() > 0.0 ? system_.time_step_s()
                                       : system_.recommended_time_step_s(0.2);
  }
  [[nodiscard]] double axial_stress_Pa() const {
    return system_.wall(indenter_).pushing_force_N_per_m({0.0, -1.0}) / width_m_;
  }
  [[nodiscard]] double porosity(const double height_m) const {
    return 1.0 - solid_area_m2_ / (width_m_ * height_m);
  }

 private:
  DemSystem& system_;
  WallId indenter_;
  double width_m_;
  double solid_area_m2_;
};

}  // namespace

std::vector<CurvePoint> compress_bed(BoxBed box, const ConfinedCompressionParams& params,
                                     double& initial_height_m, const ProgressCallback& progress) {
  DemSystem& system = box.system;
  const double width = box.width_m;
  const double top = highest_particle_top_m(system);
  initial_height_m = top;  // the floor is at y = 0
  Wall indenter =
      make_segment_wall({-0.5 * width, top}, {1.5 * width, top}, system.wall(box.bottom).material);
  indenter.drive = WallDrive::velocity;
  indenter.velocity_m_per_s = {0.0, -params.indenter_speed_m_per_s};
  const WallId indenter_id = system.add_wall(indenter);
  SliceIndenter slice(system, indenter_id, width, particle_area_m2(system));
  return compression_curve(slice, top, params.indenter_speed_m_per_s, params.max_axial_strain,
                           params.max_axial_stress_Pa, params.n_points, progress);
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
