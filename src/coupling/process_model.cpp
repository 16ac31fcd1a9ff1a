#include "coupling/process_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/check.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/thread_count.hpp"
#include "coupling/model_assembly.hpp"
#include "coupling/ring_loads.hpp"
#include "dem/bed_generation.hpp"
#include "dem/random.hpp"
#include "dem/spheres/sphere_bed_generation.hpp"
#include "fe/sheet_mesh.hpp"

namespace hgmf::coupling {

namespace {

double largest(const std::vector<double>& values) {
  return *std::max_element(values.begin(), values.end());
}

}  // namespace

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

namespace {

/// `wall` with its disks on `side` (a one-sided wall, wall.hpp).
dem::Wall one_sided(dem::Wall wall, const dem::ProfileSide side) {
  wall.particle_side = side;
  return wall;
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
  auto bed = std::make_unique<SliceBed>(settings);
  const SliceGeometry slice = slice_geometry(spec);
  model->chamber_radius_m = slice.chamber_radius_m;
  bed->chamber_radius_m = slice.chamber_radius_m;
  bed->section = spec.bed.section;
  bed->bed_material = bed->dem.add_material(spec.bed.particle);

  // The axis: a frictionless symmetry wall in the half section; the full section has the
  // chamber wall's mirror image instead.
  // Every wall of the slice is one-sided (wall.hpp, particle_side): a disk pushed past one
  // is pushed back, never on through.
  if (bed->section == SliceSection::half) {
    // Upwards at x = 0, the disks at x > 0: on its right.
    bed->axis_wall = bed->dem.add_wall(
        one_sided(dem::make_segment_wall({0.0, slice.bottom_m}, {0.0, slice.wall_top_m},
                                         wall_material(spec.bed, 0.0)),
                  dem::ProfileSide::right));
  }
  // From the chamber's top down its inner face, round the holder's edge and out under the
  // holder: the disks on its right; its mirror image runs down at x = -R, the disks on its
  // left.
  std::vector<Vec2> chamber = chamber_polyline(spec, slice);
  const dem::WallMaterial& chamber_material = spec.bed.chamber_wall;
  bed->chamber_walls.push_back(bed->dem.add_wall(
      one_sided(dem::make_polyline_wall(chamber, chamber_material), dem::ProfileSide::right)));
  if (bed->section == SliceSection::full) {
    std::transform(chamber.begin(), chamber.end(), chamber.begin(), mirror_through_axis);
    bed->chamber_walls.push_back(bed->dem.add_wall(
        one_sided(dem::make_polyline_wall(chamber, chamber_material), dem::ProfileSide::left)));
  }

  // The sheet's upper face at the start: flat at z = t0 over the mesh's nodes.
  const fe::SheetMesh mesh =
      fe::flat_sheet_mesh(0.5 * spec.tooling.blank_diameter_m, spec.sheet.n_elements,
                          0.5 * spec.tooling.sheet_thickness_m);
  std::vector<Vec2> face;
  for (int node = 0; node < mesh.n_nodes(); ++node) {
    face.push_back({mesh.r_m[static_cast<std::size_t>(node)], spec.tooling.sheet_thickness_m});
  }
  bed->sheet_axis_vertex =
      bed->section == SliceSection::full ? static_cast<std::size_t>(mesh.n_nodes() - 1) : 0;
  std::vector<Vec2> face_across;
  across_section(bed->section, face, face_across);
  dem::Wall sheet_wall =
      dem::make_polyline_wall(face_across, wall_material(spec.bed, spec.bed.sheet_friction));
  sheet_wall.drive = dem::WallDrive::external;
  sheet_wall.particle_side = dem::ProfileSide::left;  // x increasing, the disks above
  bed->sheet_wall = bed->dem.add_wall(std::move(sheet_wall));
  model->bed = std::move(bed);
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
  auto model = std::make_unique<ProcessModel>();
  auto box = std::make_unique<SliceBed>(settings);
  const SliceGeometry slice = slice_geometry(spec);
  model->chamber_radius_m = slice.chamber_radius_m;
  box->chamber_radius_m = slice.chamber_radius_m;
  box->section = spec.bed.section;
  box->bed_material = box->dem.add_material(spec.bed.particle);
  const double radius = slice.chamber_radius_m;
  const double floor = slice.sheet_top_m;
  const double top = slice.wall_top_m;
  // One-sided, as the run's walls (assemble): the disks to the right of the axis wall
  // (upwards) and of the chamber wall (downwards at x = R), to the left of its mirror image
  // (downwards at x = -R) and of the floor (x increasing).
  if (box->section == SliceSection::half) {
    box->axis_wall = box->dem.add_wall(
        one_sided(dem::make_segment_wall({0.0, floor}, {0.0, top}, wall_material(spec.bed, 0.0)),
                  dem::ProfileSide::right));
  }
  box->chamber_walls.push_back(box->dem.add_wall(
      one_sided(dem::make_segment_wall({radius, top}, {radius, floor}, spec.bed.chamber_wall),
                dem::ProfileSide::right)));
  if (box->section == SliceSection::full) {
    box->chamber_walls.push_back(box->dem.add_wall(
        one_sided(dem::make_segment_wall({-radius, top}, {-radius, floor}, spec.bed.chamber_wall),
                  dem::ProfileSide::left)));
  }
  const double past = largest(spec.bed.diameters_m());
  const double x_left = box->section == SliceSection::full ? -radius - past : 0.0;
  box->sheet_wall = box->dem.add_wall(
      one_sided(dem::make_segment_wall({x_left, floor}, {radius + past, floor},
                                       wall_material(spec.bed, spec.bed.sheet_friction)),
                dem::ProfileSide::left));
  model->bed = std::move(box);
  return model;
}

}  // namespace

void add_sheet(ProcessModel& model, const CoupledSpec& spec) {
  const fe::SheetMesh mesh =
      fe::flat_sheet_mesh(0.5 * spec.tooling.blank_diameter_m, spec.sheet.n_elements,
                          0.5 * spec.tooling.sheet_thickness_m);
  fe::SheetSolverSettings fe_settings = spec.sheet.solver;
  // The element loop on the run's threads, as the DEM (the same results for any count).
  fe_settings.n_threads = resolved_thread_count(spec.n_threads);
  // stable_time_step_s = safety x critical; 2 % margin over the DEM step.
  fe_settings.mass_scaling_target_step_s =
      1.02 * model.bed->time_step_s() / fe_settings.stable_step_safety;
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

namespace {

void add_punch(ProcessModel& model, const CoupledSpec& spec, const double punch_y_m) {
  model.punch_start_y_m = punch_y_m;
  SliceBed& bed = model.slice_bed();
  // A vertex on the axis in the full section too: the linear split of a contact force
  // between the vertices keeps its ring radius |x| only within a segment on one side.
  const std::vector<Vec2> half{{0.0, punch_y_m}, {model.chamber_radius_m, punch_y_m}};
  std::vector<Vec2> punch;
  across_section(bed.section, half, punch);
  dem::Wall wall =
      dem::make_polyline_wall(punch, wall_material(spec.bed, spec.bed.particle.friction));
  wall.drive = dem::WallDrive::velocity;
  wall.particle_side = dem::ProfileSide::right;  // x increasing, the disks below
  bed.punch_wall = bed.dem.add_wall(std::move(wall));
}

/// Porosity of the bed between the sheet top and the highest particle, in total and in
/// five height bands (their standard deviation is the spread over height).
void measure_porosity(ProcessModel& model, const SliceGeometry& slice) {
  const double width_m = model.slice_bed().slice_width_m();
  const auto& particles = model.slice_bed().dem.particles();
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
  model.porosity = 1.0 - total_solid / (width_m * (top - slice.sheet_top_m));
  double mean = 0.0;
  std::vector<double> band_porosity(n_bands);
  for (int b = 0; b < n_bands; ++b) {
    band_porosity[static_cast<std::size_t>(b)] =
        1.0 - solid[static_cast<std::size_t>(b)] / (width_m * band);
    mean += band_porosity[static_cast<std::size_t>(b)] / n_bands;
  }
  double variance = 0.0;
  for (const double p : band_porosity) variance += (p - mean) * (p - mean) / n_bands;
  model.porosity_spread = std::sqrt(variance);
}

}  // namespace

SliceBed& ProcessModel::slice_bed() {
  SliceBed* bed_slice = slice();
  if (bed_slice == nullptr) throw std::logic_error("ProcessModel::slice_bed: not a slice bed");
  return *bed_slice;
}

const SliceBed& ProcessModel::slice_bed() const {
  const SliceBed* bed_slice = slice();
  if (bed_slice == nullptr) throw std::logic_error("ProcessModel::slice_bed: not a slice bed");
  return *bed_slice;
}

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
  const bool spheres = spec.bed_geometry == BedGeometry::sector;
  if (spheres && bed.generation == BedParameters::Generation::under_compaction) {
    count = sector_under_compaction_spheres(spec);
  } else if (spheres) {
    // The lattice's sites, counted where their bound (the sector's bed volume over a
    // spacing cubed: one site per cube at most) is small enough to count.
    const double spacing = lattice_shape(bed).spacing_m;
    const double radius = spec.tooling.holder_inner_radius_m;
    const double bound = 0.5 * spec.sector.angle_rad() * radius * radius * bed.height_m /
                         (spacing * spacing * spacing);
    count = bound <= 1e8 ? static_cast<double>(sector_lattice_sites(spec)) : bound;
  } else if (bed.generation == BedParameters::Generation::under_compaction) {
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
  estimate.memory_bytes =
      count * (spheres ? dem::estimated_bytes_per_sphere() : dem::estimated_bytes_per_particle());
  return estimate;
}

namespace {

void validate_checks(const CoupledSpec& spec, const bool sector_bed_checked) {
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
  // A sector the chamber cannot hold has no count (its core may pass the wall).
  const bool sector = spec.bed_geometry == BedGeometry::sector;
  if (!sector || sector_bed_checked) {
    const BedEstimate estimate = estimate_bed(spec);
    require(static_cast<double>(estimate.n_particles) <= static_cast<double>(bed.max_particles),
            {Field::particle_sizes, Field::bed_height, Field::chamber, Field::slice,
             Field::max_particles},
            fmt::format("the bed would hold about {:.4g} particles (about {:.3g} GB of memory), "
                        "more than the limit of {}",
                        static_cast<double>(estimate.n_particles), estimate.memory_bytes * 1e-9,
                        bed.max_particles));
  }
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
  if (sector && sector_bed_checked) validate_sector(spec);
}

}  // namespace

void validate(const CoupledSpec& spec) { validate_checks(spec, true); }

void validate_except_sector_bed(const CoupledSpec& spec) { validate_checks(spec, false); }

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
  dem::DemSystem& system = model.slice_bed().dem;
  const dem::BedReport report =
      dem::generate_bed(system, model.slice_bed().bed_material, params, progress, interrupted);
  model.settling_steps += static_cast<long>(report.n_steps);
  model.bed_report = report;
  system.set_time_step(system.recommended_time_step_s(spec.bed.dem.time_step_safety));
}

/// A triangular lattice of the largest diameter settled under raised, then normal gravity.
void generate_lattice(ProcessModel& model, const CoupledSpec& spec, const SliceGeometry& slice,
                      const dem::ProgressCallback& progress,
                      const dem::InterruptCheck& interrupted) {
  const BedParameters& bed = spec.bed;
  dem::DemSystem& system = model.slice_bed().dem;
  const dem::MaterialIndex bed_material = model.slice_bed().bed_material;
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
      system.add_particle({x, y}, draw_radius(), bed_material);
    }
  }
  system.set_time_step(system.recommended_time_step_s(bed.dem.time_step_safety));

  // Settle: raised gravity first (the particles drop into the lattice's pockets), then the
  // real gravity, each until the bed is at rest on the tools: the settling ratio reached
  // and the walls carrying the bed's weight (within 2 %).  The lattice's collapse takes far
  // more steps than the ratio alone suggests (it dips below the target while the bed is
  // still falling onto the sheet), hence both criteria.
  double mass_kg_per_m = 0.0;
  for (const double m : system.particles().mass_kg_per_m) mass_kg_per_m += m;
  const auto carried_fraction = [&](const double gravity_factor) {
    double carried = 0.0;
    for (const dem::Wall& wall : system.walls()) {
      if (wall.active) carried -= wall.force_N_per_m.y;
    }
    return carried / (mass_kg_per_m * gravity * gravity_factor);
  };
  // Progress: the raised-gravity settling, then the ramp, then the real gravity, each a
  // third (an estimate: each ends when the bed is at rest).
  const auto settle = [&](const double gravity_factor, const long max_steps, const int phase) {
    system.set_gravity({0.0, -gravity * gravity_factor});
    for (long done = 0; done < max_steps; done += 200) {
      dem::stop_if_interrupted(interrupted, "during the bed generation");
      dem::report_progress(
          progress, (phase + static_cast<double>(done) / static_cast<double>(max_steps)) / 3.0,
          phase == 0 ? "bed generation: lattice settling under raised gravity"
                     : "bed generation: lattice settling under gravity");
      system.step(200);
      model.settling_steps += 200;
      if (done > 1000 && system.settling_ratio() < bed.lattice.settle_ratio &&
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
      system.set_gravity({0.0, -gravity * factor});
      system.step(ramp_steps);
      model.settling_steps += ramp_steps;
    }
  }
  model.bed_settled = settle(1.0, bed.lattice.max_steps, 2);
  dem::report_progress(progress, 1.0, "bed generation: settled");
}

}  // namespace

BedState generate_bed_state(const CoupledSpec& spec, const dem::ProgressCallback& progress,
                            const dem::InterruptCheck& interrupted) {
  if (spec.bed_geometry == BedGeometry::sector)
    return generate_sector_bed_state(spec, progress, interrupted);
  auto box = generation_box(spec);
  const SliceGeometry slice = slice_geometry(spec);
  if (spec.bed.generation == BedParameters::Generation::under_compaction) {
    generate_under_compaction(*box, spec, slice, progress, interrupted);
  } else {
    generate_lattice(*box, spec, slice, progress, interrupted);
  }
  measure_porosity(*box, slice);

  BedState bed;
  const dem::ParticleStore& p = box->slice_bed().dem.particles();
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
  if ((spec.bed_geometry == BedGeometry::sector) != bed.spheres.has_value())
    throw InputError("the bed is of the other geometry (a slice's for a sector, or the reverse)");
  auto model = bed.spheres ? sector_model_for_state(spec, *bed.spheres, bed.top_m, bed.top_m, 0.0)
                           : rebuild_process_model(spec, bed.particles, bed.top_m);
  model->porosity = bed.porosity;
  model->porosity_spread = bed.porosity_spread;
  model->settling_steps = bed.settling_steps;
  model->bed_settled = bed.settled;
  model->bed_report = bed.report;
  // Measured on the state itself, so that a bed read from the cache reports what the
  // generated one did.
  if (bed.spheres) {
    model->bulk_porosity_by_inset = sector_bulk_porosity_by_inset(
        spec, static_cast<const SectorBed&>(*model->bed).spheres.spheres());
  }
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
  SliceBed& bed = model->slice_bed();
  for (const ParticleRecord& p : particles) {
    bed.dem.add_particle(p.position_m, p.radius_m, bed.bed_material, p.velocity_m_per_s,
                         p.spin_rad_per_s);
  }
  dem::ParticleStore& store = bed.dem.edit_particles();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    store.id[k] = particles[k].id;
    store.index_of_id[particles[k].id] = static_cast<std::uint32_t>(k);
  }
  bed.dem.set_time_step(bed.dem.recommended_time_step_s(spec.bed.dem.time_step_safety));
  add_punch(*model, spec, punch_start_y_m);
  add_sheet(*model, spec);
  return model;
}

void update_sheet_wall(ProcessModel& model, const bool with_velocities) {
  model.sheet->face_polyline(+1, model.face);
  if (!with_velocities) {
    std::fill(model.face.velocity_m_per_s.begin(), model.face.velocity_m_per_s.end(), Vec2{});
  }
  model.bed->set_sheet_face(model.face.position_m, model.face.velocity_m_per_s);
}

Vec2 apply_bed_loads(ProcessModel& model) {
  model.bed->sheet_ring_loads(model.ring_loads_N);
  Vec2 total{};
  for (int node = 0; node < model.sheet->n_nodes(); ++node) {
    const Vec2 load = model.ring_loads_N[static_cast<std::size_t>(node)];
    model.sheet->set_nodal_force(node, load);
    total += load;
  }
  return total;
}

std::size_t beads_below_m(const ProcessModel& model, const double y_m) {
  return model.bed->beads_below(y_m);
}

double bed_weight_N(const ProcessModel& model, const double gravity_m_per_s2) {
  return model.bed->weight_N(gravity_m_per_s2);
}

ForceBalance measure_forces(ProcessModel& model) {
  ForceBalance balance;
  model.bed->measure_bed_forces(balance);
  balance.die_N = -model.sheet->tool_reaction_N(model.die_tool).y;
  balance.holder_N = -model.sheet->tool_reaction_N(model.holder_tool).y;
  // A node that a tool pushes on (contact or friction) is backed by it.
  model.bed->sheet_ring_loads(model.ring_loads_N);
  for (int node = 0; node < model.sheet->n_nodes(); ++node) {
    const double down_N = -model.ring_loads_N[static_cast<std::size_t>(node)].y;
    const Vec2 contact = model.sheet->node_contact_force_N(node);
    (contact.x != 0.0 || contact.y != 0.0 ? balance.bed_on_backed_sheet_N
                                          : balance.bed_on_free_sheet_N) += down_N;
  }
  return balance;
}

}  // namespace hgmf::coupling
