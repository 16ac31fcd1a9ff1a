#include "coupling/process_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/check.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "coupling/ring_loads.hpp"
#include "dem/bed_generation.hpp"
#include "dem/random.hpp"
#include "fe/sheet_mesh.hpp"

namespace hgmf::coupling {

namespace {

double largest(const std::vector<double>& values) {
  return *std::max_element(values.begin(), values.end());
}

/// The granule side of the tools in the planar slice (x = r in the half section, x from -R
/// to R in the full one; y = z).
struct SliceGeometry {
  double chamber_radius_m;
  double x_min_m;      ///< the slice's left edge: the axis (half) or the mirrored wall (full)
  double sheet_top_m;  ///< the sheet's upper face at the start (z = t0)
  double bed_top_m;    ///< sheet_top + bed height
  double wall_top_m;   ///< how far the chamber and the axis walls reach up
  double bottom_m;     ///< how far the axis wall reaches down (below the cone)
};

SliceGeometry slice_geometry(const CoupledSpec& spec) {
  SliceGeometry slice{};
  slice.chamber_radius_m = spec.tooling.holder_inner_radius_m;
  slice.x_min_m = spec.bed.section == SliceSection::full ? -slice.chamber_radius_m : 0.0;
  slice.sheet_top_m = spec.tooling.sheet_thickness_m;
  slice.bed_top_m = slice.sheet_top_m + spec.bed.height_m;
  slice.wall_top_m = slice.bed_top_m + 0.5 * spec.bed.height_m;
  slice.bottom_m = -spec.tooling.cone_depth_m - 0.01;
  return slice;
}

/// Chamber wall down to the holder's round, the round in 8 chords, the holder face out to
/// beyond the blank: the particles meet one polyline.
std::vector<Vec2> chamber_polyline(const CoupledSpec& spec, const SliceGeometry& slice) {
  const double radius = slice.chamber_radius_m;
  const double gap = spec.tooling.holder_gap_m;
  const double round = spec.tooling.holder_round_radius_m;
  std::vector<Vec2> vertices{{radius, slice.wall_top_m}};
  const Vec2 centre{radius + round, gap + round};
  constexpr int n_chords = 8;
  for (int k = 0; k <= n_chords; ++k) {
    const double angle = pi + 0.5 * pi * k / n_chords;  // from the inner face to the flat face
    vertices.push_back(centre + round * Vec2{std::cos(angle), std::sin(angle)});
  }
  vertices.push_back({0.5 * spec.tooling.blank_diameter_m + 0.02, gap});
  return vertices;
}

/// The walls' stiffness with another friction (the sheet, the punch, the symmetry wall).
dem::WallMaterial wall_material(const BedParameters& bed, const double friction) {
  dem::WallMaterial material = bed.chamber_wall;
  material.friction = friction;
  return material;
}

std::unique_ptr<ProcessModel> assemble(const CoupledSpec& spec) {
  dem::DemSettings settings = spec.bed.dem;
  settings.n_threads = spec.n_threads;
  auto model = std::make_unique<ProcessModel>();
  model->dem = dem::DemSystem(settings);
  const SliceGeometry slice = slice_geometry(spec);
  model->chamber_radius_m = slice.chamber_radius_m;
  model->section = spec.bed.section;
  model->bed_material = model->dem.add_material(spec.bed.particle);

  // The axis: a frictionless symmetry wall in the half section; the full section has the
  // chamber wall's mirror image instead.
  if (model->section == SliceSection::half) {
    model->axis_wall = model->dem.add_wall(dem::make_segment_wall(
        {0.0, slice.bottom_m}, {0.0, slice.wall_top_m}, wall_material(spec.bed, 0.0)));
  }
  std::vector<Vec2> chamber = chamber_polyline(spec, slice);
  const dem::WallMaterial& chamber_material = spec.bed.chamber_wall;
  model->chamber_walls.push_back(
      model->dem.add_wall(dem::make_polyline_wall(chamber, chamber_material)));
  if (model->section == SliceSection::full) {
    std::transform(chamber.begin(), chamber.end(), chamber.begin(), mirror_through_axis);
    model->chamber_walls.push_back(
        model->dem.add_wall(dem::make_polyline_wall(chamber, chamber_material)));
  }

  // The sheet's upper face at the start: flat at z = t0 over the mesh's nodes.
  const fe::SheetMesh mesh =
      fe::flat_sheet_mesh(0.5 * spec.tooling.blank_diameter_m, spec.sheet.n_elements,
                          0.5 * spec.tooling.sheet_thickness_m);
  std::vector<Vec2> face;
  for (int node = 0; node < mesh.n_nodes(); ++node) {
    face.push_back({mesh.r_m[static_cast<std::size_t>(node)], spec.tooling.sheet_thickness_m});
  }
  model->sheet_axis_vertex =
      model->section == SliceSection::full ? static_cast<std::size_t>(mesh.n_nodes() - 1) : 0;
  std::vector<Vec2> face_across;
  across_section(model->section, face, face_across);
  dem::Wall sheet_wall =
      dem::make_polyline_wall(face_across, wall_material(spec.bed, spec.bed.sheet_friction));
  sheet_wall.drive = dem::WallDrive::external;
  model->sheet_wall = model->dem.add_wall(std::move(sheet_wall));
  return model;
}

/// The bed generation's container: the chamber's side walls (the symmetry wall on the axis
/// in the half section) straight down to a flat floor at the sheet's upper face, which
/// reaches one largest diameter past them.  It leaves out what lies below the chamber (the
/// holder's round and gap, the sheet's mesh, the die), so that the bed is the same for
/// every value of those: a sweep over them shares one bed (bed_state.hpp).  In the run,
/// the holder's round opens the chamber's bottom corner by less than a particle diameter
/// outwards, into which the corner's particles move in the first steps.
std::unique_ptr<ProcessModel> generation_box(const CoupledSpec& spec) {
  dem::DemSettings settings = spec.bed.dem;
  settings.n_threads = spec.n_threads;
  auto box = std::make_unique<ProcessModel>();
  box->dem = dem::DemSystem(settings);
  const SliceGeometry slice = slice_geometry(spec);
  box->chamber_radius_m = slice.chamber_radius_m;
  box->section = spec.bed.section;
  box->bed_material = box->dem.add_material(spec.bed.particle);
  const double radius = slice.chamber_radius_m;
  const double floor = slice.sheet_top_m;
  const double top = slice.wall_top_m;
  if (box->section == SliceSection::half) {
    box->axis_wall = box->dem.add_wall(
        dem::make_segment_wall({0.0, floor}, {0.0, top}, wall_material(spec.bed, 0.0)));
  }
  box->chamber_walls.push_back(box->dem.add_wall(
      dem::make_segment_wall({radius, top}, {radius, floor}, spec.bed.chamber_wall)));
  if (box->section == SliceSection::full) {
    box->chamber_walls.push_back(box->dem.add_wall(
        dem::make_segment_wall({-radius, top}, {-radius, floor}, spec.bed.chamber_wall)));
  }
  const double past = largest(spec.bed.diameters_m());
  const double x_left = box->section == SliceSection::full ? -radius - past : 0.0;
  box->sheet_wall = box->dem.add_wall(dem::make_segment_wall(
      {x_left, floor}, {radius + past, floor}, wall_material(spec.bed, spec.bed.sheet_friction)));
  return box;
}

/// The FE sheet, once the DEM step is known: mass scaling brings the sheet's stable step to
/// the DEM's (one shared step in the concurrent scheme; docs/coupling.md).
void add_sheet(ProcessModel& model, const CoupledSpec& spec) {
  const fe::SheetMesh mesh =
      fe::flat_sheet_mesh(0.5 * spec.tooling.blank_diameter_m, spec.sheet.n_elements,
                          0.5 * spec.tooling.sheet_thickness_m);
  fe::SheetSolverSettings fe_settings = spec.sheet.solver;
  // stable_time_step_s = safety x critical; 2 % margin over the DEM step.
  fe_settings.mass_scaling_target_step_s =
      1.02 * model.dem.time_step_s() / fe_settings.stable_step_safety;
  model.sheet = std::make_unique<fe::SheetSolver>(mesh, spec.sheet.material, fe_settings);
  model.die_tool = model.sheet->add_tool(
      fe::RigidTool{fe::die_profile(spec.tooling), spec.tooling.friction_coefficient});
  model.holder_tool = model.sheet->add_tool(
      fe::RigidTool{fe::holder_profile(spec.tooling), spec.tooling.friction_coefficient});
  // Mass-proportional damping, a fraction of the lowest membrane frequency of the free
  // span (radius d0/2) with the scaled density: omega_1 = 2.405 / a sqrt(sigma_y / rho).
  const double density_scale = model.sheet->total_mass_kg() / model.sheet->physical_mass_kg();
  const double yield_Pa = spec.sheet.material.flow_stress_Pa(0.0, 1e-3, spec.process.temperature_C);
  const double omega_1 =
      2.405 / (0.5 * spec.tooling.die_opening_diameter_m) *
      std::sqrt(yield_Pa / (spec.sheet.material.density_kg_per_m3 * density_scale));
  model.sheet->set_damping_per_s(spec.coupling.sheet_damping_fraction * omega_1);
  model.sheet->face_polyline(+1, model.face);
}

void add_punch(ProcessModel& model, const CoupledSpec& spec, const double punch_y_m) {
  model.punch_start_y_m = punch_y_m;
  // A vertex on the axis in the full section too: the linear split of a contact force
  // between the vertices keeps its ring radius |x| only within a segment on one side.
  const std::vector<Vec2> half{{0.0, punch_y_m}, {model.chamber_radius_m, punch_y_m}};
  std::vector<Vec2> punch;
  across_section(model.section, half, punch);
  dem::Wall wall =
      dem::make_polyline_wall(punch, wall_material(spec.bed, spec.bed.particle.friction));
  wall.drive = dem::WallDrive::velocity;
  model.punch_wall = model.dem.add_wall(std::move(wall));
}

/// Porosity of the bed between the sheet top and the highest particle, in total and in
/// five height bands (their standard deviation is the spread over height).
void measure_porosity(ProcessModel& model, const SliceGeometry& slice) {
  const auto& particles = model.dem.particles();
  double top = slice.sheet_top_m;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    top = std::max(top, particles.position_m[k].y + particles.radius_m[k]);
  }
  constexpr int n_bands = 5;
  std::vector<double> solid(n_bands, 0.0);
  double total_solid = 0.0;
  const double band = (top - slice.sheet_top_m) / n_bands;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const double area = pi * particles.radius_m[k] * particles.radius_m[k];
    total_solid += area;
    const int b = std::clamp(
        static_cast<int>((particles.position_m[k].y - slice.sheet_top_m) / band), 0, n_bands - 1);
    solid[static_cast<std::size_t>(b)] += area;
  }
  model.porosity = 1.0 - total_solid / (model.slice_width_m() * (top - slice.sheet_top_m));
  double mean = 0.0;
  std::vector<double> band_porosity(n_bands);
  for (int b = 0; b < n_bands; ++b) {
    band_porosity[static_cast<std::size_t>(b)] =
        1.0 - solid[static_cast<std::size_t>(b)] / (model.slice_width_m() * band);
    mean += band_porosity[static_cast<std::size_t>(b)] / n_bands;
  }
  double variance = 0.0;
  for (const double p : band_porosity) variance += (p - mean) * (p - mean) / n_bands;
  model.porosity_spread = std::sqrt(variance);
}

}  // namespace

std::vector<double> BedParameters::diameters_m() const {
  std::vector<double> diameters;
  for (const double d : bed_generation.real_diameters_m)
    diameters.push_back(d * bed_generation.size_amplification);
  return diameters;
}

namespace {

/// The slice's width: the chamber's radius (half section) or diameter (full) [m].
double slice_width_m(const CoupledSpec& spec) {
  return (spec.bed.section == SliceSection::full ? 2.0 : 1.0) * spec.tooling.holder_inner_radius_m;
}

/// Number-weighted mean particle area [m^2].
double mean_particle_area_m2(const BedParameters& bed) {
  const std::vector<double> diameters = bed.diameters_m();
  const std::vector<double>& ratio = bed.bed_generation.number_ratio;
  const double ratio_sum = std::accumulate(ratio.begin(), ratio.end(), 0.0);
  double mean_area_m2 = 0.0;
  for (std::size_t k = 0; k < diameters.size(); ++k)
    mean_area_m2 += ratio[k] / ratio_sum * 0.25 * pi * diameters[k] * diameters[k];
  return mean_area_m2;
}

/// The lattice of generate_lattice: rows of the largest diameter (plus 0.1 %) spaced
/// sqrt(3)/2 of it apart, alternate rows shifted by half a spacing.
struct LatticeShape {
  double spacing_m;
  double row_height_m;
  double radius_m;
};

LatticeShape lattice_shape(const BedParameters& bed) {
  const double d_max = largest(bed.diameters_m());
  const double spacing = d_max * 1.001;
  return {spacing, spacing * std::sqrt(3.0) / 2.0, 0.5 * d_max};
}

}  // namespace

BedEstimate estimate_bed(const CoupledSpec& spec) {
  BedEstimate estimate;
  const BedParameters& bed = spec.bed;
  double count = 0.0;
  const double width = slice_width_m(spec);
  if (bed.generation == BedParameters::Generation::under_compaction) {
    // As many particles as fill the bed height at the target porosity.
    count = (1.0 - bed.bed_generation.target_porosity) * width * bed.height_m /
            mean_particle_area_m2(bed);
  } else {
    const LatticeShape lattice = lattice_shape(bed);
    const double rows =
        std::floor((bed.height_m - 2.0 * lattice.radius_m) / lattice.row_height_m) + 1.0;
    count = std::max(rows, 0.0) * std::max(std::floor(width / lattice.spacing_m), 0.0);
  }
  // Beyond any count that fits an index: report it as it is (a double), capped for the
  // size_t only.
  estimate.n_particles = count < 1e18 ? static_cast<std::size_t>(count) : std::size_t{1} << 60;
  estimate.memory_bytes = count * dem::estimated_bytes_per_particle();
  return estimate;
}

void validate(const CoupledSpec& spec) {
  using Field = CoupledField;
  const auto require = [](const bool ok, std::vector<Field> fields, const std::string& what) {
    if (!ok) throw ParameterError<Field>(std::move(fields), what);
  };
  const BedParameters& bed = spec.bed;
  const std::vector<double> diameters = bed.diameters_m();
  const double d_max = largest(diameters);
  const double d_min = *std::min_element(diameters.begin(), diameters.end());
  const double chamber_radius = spec.tooling.holder_inner_radius_m;
  require(bed.height_m >= 5.0 * d_max, {Field::bed_height, Field::particle_sizes},
          fmt::format("the bed ({:.3g} mm) is lower than 5 particle diameters ({:.3g} mm)",
                      bed.height_m * 1e3, 5e3 * d_max));
  require(chamber_radius >= 5.0 * d_max, {Field::particle_sizes, Field::chamber},
          fmt::format("particles of {:.3g} mm do not fit 5 across the half chamber of {:.3g} mm",
                      d_max * 1e3, chamber_radius * 1e3));
  require(bed.height_m <= spec.tooling.cone_depth_m + 0.2, {Field::bed_height, Field::cone_depth},
          fmt::format("the bed ({:.4g} mm) is implausibly high for the chamber (more than the "
                      "cone's depth {:.4g} mm + 200 mm)",
                      bed.height_m * 1e3, spec.tooling.cone_depth_m * 1e3));
  const double clearance = spec.tooling.holder_gap_m - spec.tooling.sheet_thickness_m;
  require(clearance < d_min, {Field::holder_gap, Field::sheet_thickness, Field::particle_sizes},
          fmt::format("the gap between sheet and holder ({:.3g} mm) would let particles of "
                      "{:.3g} mm under the holder",
                      clearance * 1e3, d_min * 1e3));
  const BedEstimate estimate = estimate_bed(spec);
  require(static_cast<double>(estimate.n_particles) <= static_cast<double>(bed.max_particles),
          {Field::particle_sizes, Field::bed_height, Field::chamber, Field::slice,
           Field::max_particles},
          fmt::format("the bed would hold about {:.4g} particles (about {:.3g} GB of memory), "
                      "more than the limit of {}",
                      static_cast<double>(estimate.n_particles), estimate.memory_bytes * 1e-9,
                      bed.max_particles));
  require(spec.sheet.n_elements >= 4, {Field::n_elements},
          fmt::format("{} elements: at least 4 are needed", spec.sheet.n_elements));
  require(spec.process.press_punch_speed_m_per_s > 0.0, {Field::press_punch_speed},
          "the press's punch speed must be positive");
  require(spec.process.simulated_punch_speed_m_per_s >= spec.process.press_punch_speed_m_per_s,
          {Field::simulated_punch_speed, Field::press_punch_speed},
          fmt::format("the simulated punch ({:.4g} m/s) is slower than the press ({:.4g} m/s): "
                      "nothing to gain",
                      spec.process.simulated_punch_speed_m_per_s,
                      spec.process.press_punch_speed_m_per_s));
  require(spec.coupling.stroke_increment_m > 0.0, {Field::stroke_increment},
          "the stroke increment must be positive");
  require(spec.coupling.record_interval_m > 0.0, {Field::record_interval},
          "the record interval must be positive");
  require(spec.coupling.stage_interval_m > 0.0, {Field::stage_interval},
          "the stage interval must be positive");
  require(spec.coupling.max_settle_steps > 0, {Field::max_settle_steps},
          "the settling bound must be at least one step");
  require(spec.coupling.max_fe_steps > 0, {Field::max_fe_steps},
          "the sheet's equilibrium bound must be at least one step");
  require(spec.process.limits.max_stroke_m > 0.0, {Field::max_stroke},
          "the largest stroke must be positive");
  require(spec.process.limits.target_forming_height_m <= spec.tooling.cone_depth_m,
          {Field::target_forming_height, Field::cone_depth},
          fmt::format("the target forming height ({:.4g} mm) is deeper than the die cone "
                      "({:.4g} mm)",
                      spec.process.limits.target_forming_height_m * 1e3,
                      spec.tooling.cone_depth_m * 1e3));
}

namespace {

/// The multi-layer under-compaction method (Jiang, Konrad and Leroueil 2003) in the
/// chamber: as many particles as fill the bed height at the target porosity, placed and
/// compacted layer by layer on the sheet (dem/bed_generation.hpp).
void generate_under_compaction(ProcessModel& model, const CoupledSpec& spec,
                               const SliceGeometry& slice, const dem::ProgressCallback& progress,
                               const dem::InterruptCheck& interrupted) {
  dem::BedGenerationParams params = spec.bed.bed_generation;
  params.x_min_m = slice.x_min_m;
  params.x_max_m = slice.chamber_radius_m;
  params.floor_y_m = slice.sheet_top_m;
  params.n_particles = estimate_bed(spec).n_particles;
  const dem::BedReport report =
      dem::generate_bed(model.dem, model.bed_material, params, progress, interrupted);
  model.settling_steps += static_cast<long>(report.n_steps);
  model.bed_report = report;
  model.dem.set_time_step(model.dem.recommended_time_step_s(spec.bed.dem.time_step_safety));
}

/// A triangular lattice of the largest diameter settled under raised, then normal gravity.
void generate_lattice(ProcessModel& model, const CoupledSpec& spec, const SliceGeometry& slice,
                      const dem::ProgressCallback& progress,
                      const dem::InterruptCheck& interrupted) {
  const BedParameters& bed = spec.bed;
  const std::vector<double> diameters = bed.diameters_m();
  const std::vector<double>& number_ratio = bed.bed_generation.number_ratio;
  const double gravity = bed.gravity_m_per_s2();
  // Sizes by number ratio, seeded.
  const double ratio_sum = std::accumulate(number_ratio.begin(), number_ratio.end(), 0.0);
  dem::Random random(bed.bed_generation.seed);
  const auto draw_radius = [&]() {
    double pick = random.uniform() * ratio_sum;
    for (std::size_t k = 0; k < diameters.size(); ++k) {
      if (pick < number_ratio[k]) return 0.5 * diameters[k];
      pick -= number_ratio[k];
    }
    return 0.5 * diameters.back();
  };
  // A triangular lattice of the largest diameter (plus 0.1 %: no initial overlap).
  const LatticeShape lattice = lattice_shape(bed);
  const double spacing = lattice.spacing_m;
  const double r_max = lattice.radius_m;
  const double row_height = lattice.row_height_m;
  for (int row = 0;; ++row) {
    const double y = slice.sheet_top_m + r_max + row * row_height;
    if (y + r_max > slice.bed_top_m) break;
    for (double x = slice.x_min_m + r_max + (row % 2 == 1 ? 0.5 * spacing : 0.0);
         x + r_max <= slice.chamber_radius_m; x += spacing) {
      model.dem.add_particle({x, y}, draw_radius(), model.bed_material);
    }
  }
  model.dem.set_time_step(model.dem.recommended_time_step_s(bed.dem.time_step_safety));

  // Settle: raised gravity first (the particles drop into the lattice's pockets), then the
  // real gravity, each until the bed is at rest on the tools: the settling ratio reached
  // and the walls carrying the bed's weight (within 2 %).  The lattice's collapse takes far
  // more steps than the ratio alone suggests (it dips below the target while the bed is
  // still falling onto the sheet), hence both criteria.
  double mass_kg_per_m = 0.0;
  for (const double m : model.dem.particles().mass_kg_per_m) mass_kg_per_m += m;
  const auto carried_fraction = [&](const double gravity_factor) {
    double carried = 0.0;
    for (const dem::Wall& wall : model.dem.walls()) {
      if (wall.active) carried -= wall.force_N_per_m.y;
    }
    return carried / (mass_kg_per_m * gravity * gravity_factor);
  };
  // Progress: the raised-gravity settling, then the ramp, then the real gravity, each a
  // third (an estimate: each ends when the bed is at rest).
  const auto settle = [&](const double gravity_factor, const long max_steps, const int phase) {
    model.dem.set_gravity({0.0, -gravity * gravity_factor});
    for (long done = 0; done < max_steps; done += 200) {
      dem::stop_if_interrupted(interrupted, "during the bed generation");
      dem::report_progress(
          progress, (phase + static_cast<double>(done) / static_cast<double>(max_steps)) / 3.0,
          phase == 0 ? "bed generation: lattice settling under raised gravity"
                     : "bed generation: lattice settling under gravity");
      model.dem.step(200);
      model.settling_steps += 200;
      if (done > 1000 && model.dem.settling_ratio() < bed.lattice.settle_ratio &&
          (gravity <= 0.0 || std::abs(carried_fraction(gravity_factor) - 1.0) < 0.02))
        return true;
    }
    return false;
  };
  if (gravity > 0.0 && bed.lattice.gravity_factor > 1.0) {
    settle(bed.lattice.gravity_factor, bed.lattice.max_steps, 0);
    // Back to the real gravity gradually: the contacts hold the raised weight, and
    // dropping it at once releases that elastic energy and throws the bed off the sheet
    // (it then carries a few per cent of the weight, the rest of the bed in the air).
    constexpr int n_ramp = 20;
    constexpr long ramp_steps = 100;
    for (int k = 1; k < n_ramp; ++k) {
      dem::stop_if_interrupted(interrupted, "during the bed generation");
      dem::report_progress(progress, (1.0 + static_cast<double>(k) / n_ramp) / 3.0,
                           "bed generation: lattice, gravity back to normal");
      const double factor = std::pow(bed.lattice.gravity_factor, 1.0 - double(k) / n_ramp);
      model.dem.set_gravity({0.0, -gravity * factor});
      model.dem.step(ramp_steps);
      model.settling_steps += ramp_steps;
    }
  }
  model.bed_settled = settle(1.0, bed.lattice.max_steps, 2);
  dem::report_progress(progress, 1.0, "bed generation: settled");
}

}  // namespace

BedState generate_bed_state(const CoupledSpec& spec, const dem::ProgressCallback& progress,
                            const dem::InterruptCheck& interrupted) {
  auto box = generation_box(spec);
  const SliceGeometry slice = slice_geometry(spec);
  if (spec.bed.generation == BedParameters::Generation::under_compaction) {
    generate_under_compaction(*box, spec, slice, progress, interrupted);
  } else {
    generate_lattice(*box, spec, slice, progress, interrupted);
  }
  measure_porosity(*box, slice);

  BedState bed;
  const dem::ParticleStore& p = box->dem.particles();
  bed.top_m = slice.sheet_top_m;
  bed.particles.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    bed.particles[k] = ParticleRecord{p.position_m[k], p.velocity_m_per_s[k], p.spin_rad_per_s[k],
                                      p.radius_m[k], p.id[k]};
    bed.top_m = std::max(bed.top_m, p.position_m[k].y + p.radius_m[k]);
  }
  bed.porosity = box->porosity;
  bed.porosity_spread = box->porosity_spread;
  bed.settling_steps = box->settling_steps;
  bed.settled = box->bed_settled;
  bed.report = box->bed_report;
  return bed;
}

std::unique_ptr<ProcessModel> model_from_bed(const CoupledSpec& spec, const BedState& bed) {
  auto model = rebuild_process_model(spec, bed.particles, bed.top_m);
  model->porosity = bed.porosity;
  model->porosity_spread = bed.porosity_spread;
  model->settling_steps = bed.settling_steps;
  model->bed_settled = bed.settled;
  model->bed_report = bed.report;
  return model;
}

std::unique_ptr<ProcessModel> build_process_model(const CoupledSpec& spec,
                                                  const dem::ProgressCallback& progress,
                                                  const dem::InterruptCheck& interrupted) {
  return model_from_bed(spec, generate_bed_state(spec, progress, interrupted));
}

std::unique_ptr<ProcessModel> rebuild_process_model(const CoupledSpec& spec,
                                                    const std::vector<ParticleRecord>& particles,
                                                    const double punch_start_y_m) {
  auto model = assemble(spec);
  for (const ParticleRecord& p : particles) {
    model->dem.add_particle(p.position_m, p.radius_m, model->bed_material, p.velocity_m_per_s,
                            p.spin_rad_per_s);
  }
  dem::ParticleStore& store = model->dem.edit_particles();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    store.id[k] = particles[k].id;
    store.index_of_id[particles[k].id] = static_cast<std::uint32_t>(k);
  }
  model->dem.set_time_step(model->dem.recommended_time_step_s(spec.bed.dem.time_step_safety));
  add_punch(*model, spec, punch_start_y_m);
  add_sheet(*model, spec);
  return model;
}

void across_section(const SliceSection section, const std::span<const Vec2> half,
                    std::vector<Vec2>& whole) {
  whole.clear();
  if (section == SliceSection::full) {
    for (std::size_t k = half.size(); k-- > 1;) whole.push_back(mirror_through_axis(half[k]));
  }
  whole.insert(whole.end(), half.begin(), half.end());
}

std::size_t sheet_wall_segment(const ProcessModel& model, const int element, const int side) {
  HGMF_ASSERT(side == +1 || (side == -1 && model.section == SliceSection::full));
  const auto e = static_cast<std::size_t>(element);
  return side > 0 ? model.sheet_axis_vertex + e : model.sheet_axis_vertex - 1 - e;
}

void update_sheet_wall(ProcessModel& model, const bool with_velocities) {
  model.sheet->face_polyline(+1, model.face);
  if (!with_velocities) {
    std::fill(model.face.velocity_m_per_s.begin(), model.face.velocity_m_per_s.end(), Vec2{});
  }
  across_section(model.section, model.face.position_m, model.face_across_axis.position_m);
  across_section(model.section, model.face.velocity_m_per_s,
                 model.face_across_axis.velocity_m_per_s);
  model.dem.set_wall_vertices(model.sheet_wall, model.face_across_axis.position_m,
                              model.face_across_axis.velocity_m_per_s);
}

namespace {

/// The bed's ring load on one node of the sheet [N].
Vec2 bed_load_on_node(const ProcessModel& model, const int node) {
  const dem::Wall& wall = model.dem.wall(model.sheet_wall);
  const std::size_t plus = model.sheet_axis_vertex + static_cast<std::size_t>(node);
  // The full section: the mean of the two mirror points (ring_loads.hpp).  At the pole
  // (node 0) both are the axis vertex, which carries both sides' shares; its ring load
  // is zero (r = 0) either way.
  const Vec2 force =
      model.section == SliceSection::full
          ? mirror_mean(
                wall.vertex_force_N_per_m[plus],
                wall.vertex_force_N_per_m[model.sheet_axis_vertex - static_cast<std::size_t>(node)])
          : wall.vertex_force_N_per_m[plus];
  return ring_force_N(force, wall.vertices_m[plus].x);
}

}  // namespace

Vec2 apply_bed_loads(ProcessModel& model) {
  Vec2 total{};
  for (int node = 0; node < model.sheet->n_nodes(); ++node) {
    const Vec2 load = bed_load_on_node(model, node);
    model.sheet->set_nodal_force(node, load);
    total += load;
  }
  return total;
}

std::size_t beads_below_m(const ProcessModel& model, const double y_m) {
  const auto& positions = model.dem.particles().position_m;
  return static_cast<std::size_t>(
      std::count_if(positions.begin(), positions.end(), [y_m](const Vec2 x) { return x.y < y_m; }));
}

double bed_weight_N(const ProcessModel& model, const double gravity_m_per_s2) {
  double weight = 0.0;
  const dem::ParticleStore& particles = model.dem.particles();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    weight += slice_ring_force_N({0.0, particles.mass_kg_per_m[k] * gravity_m_per_s2},
                                 particles.position_m[k].x, model.section)
                  .y;
  }
  return weight;
}

ForceBalance measure_forces(const ProcessModel& model) {
  const auto ring_y = [&](const dem::WallId id) {
    const dem::Wall& wall = model.dem.wall(id);
    return total_ring_force_N(wall.vertex_force_N_per_m, wall.vertices_m, model.section).y;
  };
  ForceBalance balance;
  balance.punch_N = ring_y(model.punch_wall);
  balance.bed_on_sheet_N = -ring_y(model.sheet_wall);
  balance.slice_punch_N_per_m = model.dem.wall(model.punch_wall).force_N_per_m.y;
  balance.slice_sheet_N_per_m = -model.dem.wall(model.sheet_wall).force_N_per_m.y;
  for (const dem::WallId chamber : model.chamber_walls) {
    balance.chamber_N -= ring_y(chamber);
    balance.slice_chamber_N_per_m -= model.dem.wall(chamber).force_N_per_m.y;
  }
  const dem::ParticleStore& particles = model.dem.particles();
  double net_y = 0.0;
  double weight = 0.0;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    net_y += particles.force_N_per_m[k].y;
    weight -= particles.mass_kg_per_m[k] * model.dem.settings().gravity_m_per_s2.y;
  }
  balance.slice_bed_carried_N_per_m = -net_y - weight;
  balance.die_N = -model.sheet->tool_reaction_N(model.die_tool).y;
  balance.holder_N = -model.sheet->tool_reaction_N(model.holder_tool).y;
  // A node that a tool pushes on (contact or friction) is backed by it.
  for (int node = 0; node < model.sheet->n_nodes(); ++node) {
    const double down_N = -bed_load_on_node(model, node).y;
    const Vec2 contact = model.sheet->node_contact_force_N(node);
    (contact.x != 0.0 || contact.y != 0.0 ? balance.bed_on_backed_sheet_N
                                          : balance.bed_on_free_sheet_N) += down_N;
  }
  return balance;
}

}  // namespace hgmf::coupling
