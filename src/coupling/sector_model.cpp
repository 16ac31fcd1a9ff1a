// The coupled model with a sector of spheres for its bed (sector_bed.hpp): the tools as
// surfaces of revolution of the planar slice's profiles (model_assembly.hpp), the bed filled
// by the under-compaction (dem/spheres/sphere_bed_generation.hpp) or a seeded lattice settled
// under gravity, the punch placed on it, then the FE sheet.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "coupling/model_assembly.hpp"
#include "dem/random.hpp"
#include "dem/spheres/periodic_sector.hpp"
#include "dem/spheres/sphere_bed_generation.hpp"
#include "dem/spheres/sphere_bulk_porosity.hpp"
#include "fe/sheet_mesh.hpp"

namespace hgmf::coupling {

namespace {

double largest(const std::vector<double>& values) {
  return *std::max_element(values.begin(), values.end());
}

dem::SphereWallMaterial sphere_wall_material(const CoupledSpec& spec, const double friction) {
  const SectorBedParameters& sector = spec.sector;
  return {sector.wall_normal_stiffness_N_per_m, sector.wall_shear_stiffness_N_per_m, friction,
          spec.bed.chamber_wall.youngs_modulus_Pa, spec.bed.chamber_wall.poisson_ratio};
}

/// The sector's axis: the frictionless core's radius (periodic faces), or 0 (mirror planes).
double core_radius_m(const CoupledSpec& spec) {
  if (spec.sector.axis == SectorBedParameters::Axis::mirror_quadrant) return 0.0;
  return dem::sector_core_radius_m(dem::make_periodic_sector(spec.sector.angle_rad()),
                                   largest(spec.bed.diameters_m()));
}

/// The lattice's sites, ring by ring outwards from the axis (or the core) and layer by layer
/// up to the bed height: rings one spacing (the largest diameter plus 0.1 %) apart, on each
/// ring as many sites as keep neighbours (and the images across the faces, or the mirror
/// planes) a spacing apart, evenly in azimuth; layers a spacing apart, the rings of
/// alternate layers half a spacing further out (no columns).  Calls site(position) for each.
template <typename Site>
void for_each_lattice_site(const CoupledSpec& spec, Site&& site) {
  const SliceGeometry geometry = slice_geometry(spec);
  const double theta = spec.sector.angle_rad();
  const double spacing = largest(spec.bed.diameters_m()) * 1.001;
  const double r_max = 0.5 * spacing / 1.001;
  const double core = core_radius_m(spec);
  for (int layer = 0;; ++layer) {
    const double y = geometry.sheet_top_m + r_max + layer * spacing;
    if (y + r_max > geometry.bed_top_m) break;
    const double first_ring = core + (layer % 2 == 1 ? 1.0 : 0.5) * spacing;
    for (double rho = first_ring; rho + r_max <= geometry.chamber_radius_m; rho += spacing) {
      // Neighbours' chord 2 rho sin(Theta / 2n) >= spacing, and half of it to a face.
      const double half_angle = std::asin(std::min(1.0, 0.5 * spacing / rho));
      const int n = static_cast<int>(std::floor(theta / (2.0 * half_angle)));
      if (n < 1 || 0.5 * theta < half_angle) continue;
      for (int j = 0; j < n; ++j) {
        const double phi = (j + 0.5) * theta / n;
        site(Vec3{rho * std::cos(phi), y, rho * std::sin(phi)});
      }
    }
  }
}

/// Steps the bed under gravity_factor x g until the settling ratio and the walls carrying
/// the weight (within 2 %) say it is at rest, the slice's criteria (process_model.cpp), or
/// max_steps; true when at rest.
bool settle_sector_bed(ProcessModel& model, SectorBed& bed, const CoupledSpec& spec,
                       const double gravity_factor, const dem::ProgressCallback& progress,
                       const double progress_from, const dem::InterruptCheck& interrupted) {
  const LatticeSettling& lattice = spec.bed.lattice;
  const double gravity = spec.bed.gravity_m_per_s2();
  double mass_kg = 0.0;
  for (const double m : bed.spheres.spheres().mass_kg) mass_kg += m;
  const auto carried_fraction = [&]() {
    const SectorWallLoads loads = bed.wall_loads();
    const double carried = -(loads.sheet.axial_N + loads.chamber.axial_N + loads.mirror_planes_N.y);
    return carried / (bed.ring_scale() * mass_kg * gravity * gravity_factor);
  };
  for (long done = 0; done < lattice.max_steps; done += 200) {
    dem::stop_if_interrupted(interrupted, "during the bed generation");
    dem::report_progress(
        progress,
        progress_from + 0.5 * static_cast<double>(done) / static_cast<double>(lattice.max_steps),
        "bed generation: sphere lattice settling under gravity");
    bed.step(200);
    model.settling_steps += 200;
    if (done > 1000 && bed.settling_ratio() < lattice.settle_ratio &&
        (gravity <= 0.0 || std::abs(carried_fraction() - 1.0) < 0.02))
      return true;
  }
  return false;
}

/// The sector's bed with its tools (no spheres, no punch) under gravity_factor x g: the
/// slice's chamber profile turned about the axis, the axis closed by the frictionless core
/// or the two mirror planes, the sheet's face flat at z = t0 over the mesh's nodes until
/// the FE sheet takes over.
std::unique_ptr<SectorBed> sector_bed_with_tools(const CoupledSpec& spec,
                                                 const double gravity_factor) {
  const BedParameters& bed_parameters = spec.bed;
  const SectorBedParameters& sector = spec.sector;
  dem::SphereSettings settings;
  settings.contact_model = bed_parameters.dem.contact_model;
  settings.damping = bed_parameters.dem.damping;
  settings.gravity_m_per_s2 = {0.0, gravity_factor * bed_parameters.dem.gravity_m_per_s2.y, 0.0};
  settings.time_step_safety = bed_parameters.dem.time_step_safety;
  settings.n_threads = spec.n_threads;
  settings.min_spheres_for_threads = sector.min_spheres_for_threads;
  const bool periodic = sector.axis == SectorBedParameters::Axis::periodic_core;
  settings.periodic_sector_rad = periodic ? sector.angle_rad() : 0.0;

  auto bed = std::make_unique<SectorBed>(settings);
  const SliceGeometry geometry = slice_geometry(spec);
  bed->chamber_radius_m = geometry.chamber_radius_m;
  bed->sector_angle_rad = sector.angle_rad();
  bed->core_radius_m = core_radius_m(spec);
  bed->bed_material = bed->spheres.add_material(
      {sector.particle_normal_stiffness_N_per_m, sector.particle_shear_stiffness_N_per_m,
       bed_parameters.particle.friction, bed_parameters.particle.density_kg_per_m3,
       bed_parameters.particle.youngs_modulus_Pa, bed_parameters.particle.poisson_ratio});
  const dem::SphereWallMaterial frictionless = sphere_wall_material(spec, 0.0);
  // The walls are one-sided (revolved_wall.hpp): the chamber's profile runs from its top down
  // the inner face, round the holder's edge and out under the holder, the spheres on its
  // right; the core's runs upwards, the spheres on its right (rho > r_core).
  bed->chamber_walls.push_back(bed->spheres.add_revolved_wall(dem::make_revolved_wall(
      dem::make_polyline_wall(chamber_polyline(spec, geometry), {}),
      sphere_wall_material(spec, bed_parameters.chamber_wall.friction), dem::ProfileSide::right)));
  if (periodic) {
    bed->chamber_walls.push_back(bed->spheres.add_revolved_wall(dem::make_revolved_wall(
        dem::make_segment_wall({bed->core_radius_m, geometry.bottom_m},
                               {bed->core_radius_m, geometry.wall_top_m}, {}),
        frictionless, dem::ProfileSide::right)));
  } else {
    bed->mirror_planes.push_back(
        bed->spheres.add_wall(dem::make_plane_wall({}, {0.0, 0.0, 1.0}, frictionless)));
    bed->mirror_planes.push_back(
        bed->spheres.add_wall(dem::make_plane_wall({}, {1.0, 0.0, 0.0}, frictionless)));
  }
  const fe::SheetMesh mesh =
      fe::flat_sheet_mesh(0.5 * spec.tooling.blank_diameter_m, spec.sheet.n_elements,
                          0.5 * spec.tooling.sheet_thickness_m);
  std::vector<Vec2> face;
  for (int node = 0; node < mesh.n_nodes(); ++node)
    face.push_back({mesh.r_m[static_cast<std::size_t>(node)], spec.tooling.sheet_thickness_m});
  dem::Wall sheet_profile = dem::make_polyline_wall(face, {});
  sheet_profile.drive = dem::WallDrive::external;
  // From the axis outwards, the spheres above: on its left.
  bed->sheet_wall = bed->spheres.add_revolved_wall(dem::make_revolved_wall(
      sheet_profile, sphere_wall_material(spec, bed_parameters.sheet_friction),
      dem::ProfileSide::left));
  return bed;
}

/// The sphere bed generation's container for the sector: the chamber's radius, its floor
/// the sheet's flat face, the bed's height, the axis as the bed closes it.  The bed's own
/// revolved walls (the chamber polyline, the core or mirror planes, the sheet) hold the
/// spheres; the container places them and measures the porosity.
dem::SectorContainer sector_container(const CoupledSpec& spec) {
  const SliceGeometry geometry = slice_geometry(spec);
  dem::SectorContainer container;
  container.radius_m = geometry.chamber_radius_m;
  container.floor_y_m = geometry.sheet_top_m;
  container.height_m = spec.bed.height_m;
  container.sector_angle_rad = spec.sector.angle_rad();
  container.axis = spec.sector.axis == SectorBedParameters::Axis::periodic_core
                       ? dem::SectorAxis::core
                       : dem::SectorAxis::mirror;
  container.core_radius_m = core_radius_m(spec);
  return container;
}

/// The multi-layer under-compaction (Jiang, Konrad and Leroueil 2003) of the sector on the
/// sheet's flat face, as the slice's (process_model.cpp): as many spheres as fill the bed
/// height at the target volume porosity, placed and compacted layer by layer.
void generate_sector_under_compaction(ProcessModel& model, SectorBed& bed, const CoupledSpec& spec,
                                      const dem::ProgressCallback& progress,
                                      const dem::InterruptCheck& interrupted) {
  dem::BedGenerationParams params = spec.bed.bed_generation;
  params.n_particles = static_cast<std::size_t>(sector_under_compaction_spheres(spec));
  params.target_porosity = spec.sector.target_porosity;
  const dem::BedReport report = dem::generate_sphere_bed(
      bed.spheres, bed.bed_material, params, sector_container(spec), progress, interrupted);
  model.settling_steps += static_cast<long>(report.n_steps);
  model.bed_report = report;
  bed.spheres.set_time_step(bed.spheres.recommended_time_step_s(spec.bed.dem.time_step_safety));
}

}  // namespace

double sector_under_compaction_spheres(const CoupledSpec& spec) {
  const std::vector<double> diameters = spec.bed.diameters_m();
  const std::vector<double>& ratio = spec.bed.bed_generation.number_ratio;
  const double ratio_sum = std::accumulate(ratio.begin(), ratio.end(), 0.0);
  double mean_volume_m3 = 0.0;
  for (std::size_t k = 0; k < diameters.size() && k < ratio.size(); ++k) {
    mean_volume_m3 += ratio[k] / ratio_sum * pi / 6.0 * std::pow(diameters[k], 3);
  }
  return (1.0 - spec.sector.target_porosity) * dem::sector_area_m2(sector_container(spec)) *
         spec.bed.height_m / mean_volume_m3;
}

void validate_sector(const CoupledSpec& spec) {
  const SectorBedParameters& sector = spec.sector;
  if (sector.axis == SectorBedParameters::Axis::periodic_core) {
    (void)dem::make_periodic_sector(sector.angle_rad());  // throws for Theta outside (0, pi]
  }
  const double d_max = largest(spec.bed.diameters_m());
  const double core = core_radius_m(spec);
  if (core + 2.0 * d_max > spec.tooling.holder_inner_radius_m) {
    throw InputError(fmt::format(
        "the sector's frictionless core (radius 2 d / Theta = {:.4g} mm) leaves less than two "
        "bead diameters before the chamber wall ({:.4g} mm): widen the sector",
        core * 1e3, spec.tooling.holder_inner_radius_m * 1e3));
  }
  if (spec.bed.generation == BedParameters::Generation::under_compaction &&
      !(spec.sector.target_porosity > 0.0 && spec.sector.target_porosity < 1.0)) {
    throw InputError(fmt::format("the sphere bed's target porosity {} is not in (0, 1)",
                                 spec.sector.target_porosity));
  }
}

std::size_t sector_lattice_sites(const CoupledSpec& spec) {
  std::size_t n = 0;
  for_each_lattice_site(spec, [&n](const Vec3) { ++n; });
  return n;
}

namespace {

/// The lattice, sizes drawn by number ratio (seeded) as in the slice, settled under raised
/// then real gravity; returns the settled bed.
std::unique_ptr<SectorBed> settled_sector_lattice(ProcessModel& model, const CoupledSpec& spec,
                                                  const dem::ProgressCallback& progress,
                                                  const dem::InterruptCheck& interrupted) {
  const BedParameters& bed_parameters = spec.bed;
  const double raised =
      bed_parameters.lattice.gravity_factor > 1.0 && bed_parameters.gravity_m_per_s2() > 0.0
          ? bed_parameters.lattice.gravity_factor
          : 1.0;
  auto filling = sector_bed_with_tools(spec, raised);
  const std::vector<double> diameters = bed_parameters.diameters_m();
  const std::vector<double>& number_ratio = bed_parameters.bed_generation.number_ratio;
  const double ratio_sum = std::accumulate(number_ratio.begin(), number_ratio.end(), 0.0);
  dem::Random random(bed_parameters.bed_generation.seed);
  const auto draw_radius = [&]() {
    double pick = random.uniform() * ratio_sum;
    for (std::size_t k = 0; k < diameters.size(); ++k) {
      if (pick < number_ratio[k]) return 0.5 * diameters[k];
      pick -= number_ratio[k];
    }
    return 0.5 * diameters.back();
  };
  for_each_lattice_site(spec, [&](const Vec3 position) {
    filling->spheres.add_sphere(position, draw_radius(), filling->bed_material);
  });
  if (filling->spheres.spheres().size() == 0) {
    throw InputError("the sphere bed's lattice has no site: the sector is too narrow");
  }
  const double time_step_s =
      filling->spheres.recommended_time_step_s(bed_parameters.dem.time_step_safety);
  filling->spheres.set_time_step(time_step_s);
  // The slice's two phases (process_model.cpp): raised gravity (the spheres drop into the
  // lattice's pockets), then real gravity.  The sphere system's gravity is fixed when it is
  // made, so the settled spheres move to a bed of their own under real gravity (their
  // stored order, velocities and spins; no springs) in one go, without the slice's ramp: a
  // column of beads under the raised weight overlaps by well under a micrometre at these
  // stiffnesses, against beads of millimetres (an estimate, m g x 100 x layers / k).
  bool settled = true;
  if (raised > 1.0) {
    settled = settle_sector_bed(model, *filling, spec, raised, progress, 0.0, interrupted);
  }
  auto bed = raised > 1.0 ? sector_bed_with_tools(spec, 1.0) : std::move(filling);
  if (raised > 1.0) {
    const dem::SphereStore& from = filling->spheres.spheres();
    for (std::size_t k = 0; k < from.size(); ++k) {
      bed->spheres.add_sphere(from.position_m[k], from.radius_m[k], bed->bed_material,
                              from.velocity_m_per_s[k], from.angular_velocity_rad_per_s[k]);
    }
    bed->spheres.set_time_step(time_step_s);
  }
  settled = settle_sector_bed(model, *bed, spec, 1.0, progress, 0.5, interrupted) && settled;
  model.bed_settled = settled;
  dem::report_progress(progress, 1.0, "bed generation: settled");
  return bed;
}

}  // namespace

std::vector<double> sector_bulk_porosity_by_inset(const CoupledSpec& spec,
                                                  const dem::SphereStore& spheres) {
  constexpr std::size_t bulk_insets = 5;
  return dem::bulk_porosity_by_inset(spheres, sector_container(spec), bulk_insets);
}

std::unique_ptr<ProcessModel> build_sector_model(const CoupledSpec& spec,
                                                 const dem::ProgressCallback& progress,
                                                 const dem::InterruptCheck& interrupted) {
  validate_sector(spec);
  const BedParameters& bed_parameters = spec.bed;
  auto model = std::make_unique<ProcessModel>();
  model->chamber_radius_m = slice_geometry(spec).chamber_radius_m;
  std::unique_ptr<SectorBed> bed;
  if (bed_parameters.generation == BedParameters::Generation::under_compaction) {
    bed = sector_bed_with_tools(spec, 1.0);
    generate_sector_under_compaction(*model, *bed, spec, progress, interrupted);
  } else {
    bed = settled_sector_lattice(*model, spec, progress, interrupted);
  }
  // The volume porosity over the bed's height without its top diameter, and its spread over
  // height bands (dem::measure_sphere_bed), for either filling.
  const dem::BedReport measured = dem::measure_sphere_bed(
      bed->spheres, sector_container(spec), bed_parameters.bed_generation.n_porosity_bands);
  model->porosity = measured.porosity;
  model->porosity_spread = measured.porosity_spread;
  // The bulk away from the wall layers, at insets of 0 to 4 largest diameters.
  model->bulk_porosity_by_inset = sector_bulk_porosity_by_inset(spec, bed->spheres.spheres());

  // The punch on the bed's top, then the sheet mass-scaled to the bed's step.
  double top = slice_geometry(spec).sheet_top_m;
  const dem::SphereStore& spheres = bed->spheres.spheres();
  for (std::size_t k = 0; k < spheres.size(); ++k)
    top = std::max(top, spheres.position_m[k].y + spheres.radius_m[k]);
  bed->add_punch(top, sphere_wall_material(spec, bed_parameters.particle.friction));
  model->punch_start_y_m = top;
  model->bed = std::move(bed);
  add_sheet(*model, spec);
  return model;
}

std::unique_ptr<ProcessModel> sector_model_for_state(const CoupledSpec& spec,
                                                     const dem::SphereSystemState& state,
                                                     const double punch_start_y_m,
                                                     const double punch_y_m,
                                                     const double punch_speed_m_per_s) {
  validate_sector(spec);
  auto model = std::make_unique<ProcessModel>();
  model->chamber_radius_m = slice_geometry(spec).chamber_radius_m;
  auto bed = sector_bed_with_tools(spec, 1.0);
  if (spec.bed.generation == BedParameters::Generation::under_compaction) {
    // The generation's platen stays in the system as a plane wall parked out of reach
    // (dem::generate_sphere_bed): the same wall here, which the state puts back where it
    // was; it touches no sphere, so its material does not enter the run.
    (void)bed->spheres.add_wall(
        dem::make_plane_wall({0.0, 1e3, 0.0}, {0.0, -1.0, 0.0}, sphere_wall_material(spec, 0.0)));
  }
  bed->add_punch(punch_start_y_m, sphere_wall_material(spec, spec.bed.particle.friction));
  model->punch_start_y_m = punch_start_y_m;
  // The sheet's mass scaling follows the bed's step, as in build_sector_model.
  bed->spheres.set_time_step(state.time_step_s);
  model->bed = std::move(bed);
  add_sheet(*model, spec);
  auto& sector = static_cast<SectorBed&>(*model->bed);
  sector.spheres.restore_state(state);
  sector.restore_punch(punch_y_m, punch_speed_m_per_s);
  return model;
}

}  // namespace hgmf::coupling

namespace hgmf::coupling {

BedState generate_sector_bed_state(const CoupledSpec& spec, const dem::ProgressCallback& progress,
                                   const dem::InterruptCheck& interrupted) {
  std::unique_ptr<ProcessModel> model = build_sector_model(spec, progress, interrupted);
  auto& sector = static_cast<SectorBed&>(*model->bed);
  // The state is taken right after a list rebuild (dem::SphereSystem::capture_state); the
  // run then starts from it whether the bed was generated now or read from the cache.
  sector.spheres.rebuild_lists();
  BedState bed;
  bed.spheres = sector.spheres.capture_state();
  bed.top_m = model->punch_start_y_m;
  bed.porosity = model->porosity;
  bed.porosity_spread = model->porosity_spread;
  bed.settling_steps = model->settling_steps;
  bed.settled = model->bed_settled;
  bed.report = model->bed_report;
  return bed;
}

}  // namespace hgmf::coupling
