#include "coupling/bed_state.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <variant>

#include "core/fnv1a.hpp"
#include "core/version.hpp"
#include "coupling/bed_sources_digest.hpp"
#include "coupling/process_model.hpp"

namespace hgmf::coupling {

namespace {

class InputLines {
 public:
  void add(const std::string_view name, const double value) {
    text_ += fmt::format("{} = {}\n", name, value);
  }
  void add(const std::string_view name, const long long value) {
    text_ += fmt::format("{} = {}\n", name, value);
  }
  void add(const std::string_view name, const std::vector<double>& values) {
    text_ += fmt::format("{} = [{}]\n", name, fmt::join(values, ", "));
  }
  void add_text(const std::string_view name, const std::string_view value) {
    text_ += fmt::format("{} = {}\n", name, value);
  }
  [[nodiscard]] std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

long long integer(const std::size_t value) { return static_cast<long long>(value); }

/// The sphere sector's inputs (sector_model.cpp: sector_bed_with_tools, sector_container,
/// generate_sector_under_compaction, settled_sector_lattice, build_sector_model).  Its bed is
/// generated in the run's own chamber, so the chamber's lower end and the sheet's face enter
/// (their vertices are in the walls' saved state); its stiffnesses are the spheres' [N/m].
/// The multi-layer under-compaction's schedule (dem/layered_generation.hpp), the same for
/// disks and spheres: each line in the order both keys have always listed them.
void add_under_compaction_schedule(InputLines& lines, const dem::BedGenerationParams& g) {
  lines.add("generation.bottom_under_compaction", g.bottom_under_compaction);
  lines.add("generation.platen_speed", g.platen_speed_m_per_s);
  lines.add("generation.platen_final_speed", g.platen_final_speed_m_per_s);
  lines.add("generation.slow_down_diameters", g.slow_down_diameters);
  lines.add("generation.platen_release_speed", g.platen_release_speed_m_per_s);
  lines.add("generation.hold_settled_ratio", g.hold_settled_ratio);
  lines.add("generation.max_hold_periods", g.max_hold_periods);
  lines.add("generation.placement_solid_fraction", g.placement_solid_fraction);
  lines.add("generation.settled_ratio", g.settled_ratio);
  lines.add("generation.max_final_settle_periods", g.max_final_settle_periods);
  lines.add("generation.max_steps_per_stage", integer(g.max_steps_per_stage));
  lines.add("generation.time_step_safety", g.time_step_safety);
  lines.add("generation.local_damping", g.local_damping);
}

std::string sector_bed_inputs(const CoupledSpec& spec) {
  InputLines lines;
  lines.add_text("hgmf sphere bed",
                 fmt::format("format {}, hgmf {}, sources {}", bed_cache_format_version,
                             program_version, bed_sources_digest));
  const SectorBedParameters& sector = spec.sector;
  const bool core = sector.axis == SectorBedParameters::Axis::periodic_core;
  lines.add_text("sector.axis", core ? "periodic_core" : "mirror_quadrant");
  lines.add("sector.angle_rad", sector.angle_rad());
  // The chamber: its wall down to the holder's round and face out past the blank, the
  // core's wall from below the cone, the sheet's flat face over the mesh's nodes.
  const fe::ConicalToolingParameters& tools = spec.tooling;
  lines.add("chamber_radius_m", tools.holder_inner_radius_m);
  lines.add("sheet_thickness_m", tools.sheet_thickness_m);
  lines.add("holder_gap_m", tools.holder_gap_m);
  lines.add("holder_round_radius_m", tools.holder_round_radius_m);
  lines.add("blank_diameter_m", tools.blank_diameter_m);
  if (core) lines.add("cone_depth_m", tools.cone_depth_m);
  lines.add("sheet.n_elements", static_cast<long long>(spec.sheet.n_elements));
  const BedParameters& bed = spec.bed;
  lines.add("height_m", bed.height_m);
  // The materials: the spheres, the walls (the chamber's friction, the sheet's; the punch
  // takes the particles'); Young's modulus and Poisson's ratio enter the Hertz-Mindlin law
  // only.
  const dem::DemSettings& d = bed.dem;
  const bool hertz = std::holds_alternative<dem::HertzMindlinModel>(d.contact_model);
  lines.add_text("dem.contact_model", hertz ? "hertz_mindlin" : "linear");
  lines.add("sphere.normal_stiffness", sector.particle_normal_stiffness_N_per_m);
  lines.add("sphere.shear_stiffness", sector.particle_shear_stiffness_N_per_m);
  lines.add("sphere_wall.normal_stiffness", sector.wall_normal_stiffness_N_per_m);
  lines.add("sphere_wall.shear_stiffness", sector.wall_shear_stiffness_N_per_m);
  lines.add("particle.friction", bed.particle.friction);
  lines.add("particle.density", bed.particle.density_kg_per_m3);
  lines.add("wall.friction", bed.chamber_wall.friction);
  lines.add("sheet.friction", bed.sheet_friction);
  if (hertz) {
    lines.add("particle.youngs_modulus", bed.particle.youngs_modulus_Pa);
    lines.add("particle.poisson_ratio", bed.particle.poisson_ratio);
    lines.add("wall.youngs_modulus", bed.chamber_wall.youngs_modulus_Pa);
    lines.add("wall.poisson_ratio", bed.chamber_wall.poisson_ratio);
  }
  lines.add("dem.dashpot_tension_cutoff", static_cast<long long>(d.damping.dashpot_tension_cutoff));
  lines.add("dem.gravity_y", d.gravity_m_per_s2.y);
  lines.add("dem.time_step_safety", d.time_step_safety);
  const dem::BedGenerationParams& g = bed.bed_generation;
  lines.add("generation.real_diameters_m", g.real_diameters_m);
  lines.add("generation.number_ratio", g.number_ratio);
  lines.add("generation.size_amplification", g.size_amplification);
  lines.add("generation.seed", static_cast<long long>(g.seed));
  if (bed.generation == BedParameters::Generation::lattice) {
    lines.add_text("generation", "lattice");
    lines.add("dem.local_damping", d.damping.local_damping);
    lines.add("dem.normal_damping_ratio", d.damping.normal_damping_ratio);
    lines.add("dem.shear_damping_ratio", d.damping.shear_damping_ratio);
    lines.add("lattice.gravity_factor", bed.lattice.gravity_factor);
    lines.add("lattice.settle_ratio", bed.lattice.settle_ratio);
    lines.add("lattice.max_steps", static_cast<long long>(bed.lattice.max_steps));
  } else {
    lines.add_text("generation", "under_compaction");
    lines.add("generation.target_volume_porosity", sector.target_porosity);
    lines.add("generation.n_layers", integer(g.n_layers));
    add_under_compaction_schedule(lines, g);
  }
  // The porosity's bands, measured after either filling.
  lines.add("generation.n_porosity_bands", integer(g.n_porosity_bands));
  return lines.take();
}

}  // namespace

// What build_process_model's generation reads (process_model.cpp: generation_box,
// generate_under_compaction, generate_lattice, measure_porosity, estimate_bed), field by
// field.  A field added there must be added here; tests/unit/io/test_bed_cache_key.cpp
// fails otherwise (it changes every case key and compares generated beds).
std::string bed_inputs(const CoupledSpec& spec) {
  if (spec.bed_geometry == BedGeometry::sector) return sector_bed_inputs(spec);
  InputLines lines;
  lines.add_text("hgmf bed", fmt::format("format {}, hgmf {}, sources {}", bed_cache_format_version,
                                         program_version, bed_sources_digest));
  // The container.
  lines.add("chamber_radius_m", spec.tooling.holder_inner_radius_m);
  lines.add("floor_y_m", spec.tooling.sheet_thickness_m);
  const BedParameters& bed = spec.bed;
  lines.add_text("section", bed.section == SliceSection::full ? "full" : "half");
  lines.add("height_m", bed.height_m);
  // The materials: the particles, the chamber walls, the floor (the sheet's friction);
  // Young's modulus and Poisson's ratio enter the Hertz-Mindlin law only.
  const dem::DemSettings& d = bed.dem;
  const bool hertz = std::holds_alternative<dem::HertzMindlinModel>(d.contact_model);
  lines.add_text("dem.contact_model", hertz ? "hertz_mindlin" : "linear");
  const dem::Material& p = bed.particle;
  lines.add("particle.normal_stiffness", p.normal_stiffness_N_per_m2);
  lines.add("particle.shear_stiffness", p.shear_stiffness_N_per_m2);
  lines.add("particle.friction", p.friction);
  lines.add("particle.density", p.density_kg_per_m3);
  const dem::WallMaterial& w = bed.chamber_wall;
  lines.add("wall.normal_stiffness", w.normal_stiffness_N_per_m2);
  lines.add("wall.shear_stiffness", w.shear_stiffness_N_per_m2);
  lines.add("wall.friction", w.friction);
  if (hertz) {
    lines.add("particle.youngs_modulus", p.youngs_modulus_Pa);
    lines.add("particle.poisson_ratio", p.poisson_ratio);
    lines.add("wall.youngs_modulus", w.youngs_modulus_Pa);
    lines.add("wall.poisson_ratio", w.poisson_ratio);
  }
  lines.add("floor.friction", bed.sheet_friction);
  // The DEM's settings (the threads aside: results do not depend on them).
  lines.add("dem.dashpot_tension_cutoff", static_cast<long long>(d.damping.dashpot_tension_cutoff));
  lines.add("dem.gravity_x", d.gravity_m_per_s2.x);
  lines.add("dem.gravity_y", d.gravity_m_per_s2.y);
  lines.add("dem.time_step_s", d.time_step_s);
  lines.add("dem.time_step_safety", d.time_step_safety);
  lines.add("dem.neighbour_skin_m", d.neighbour_skin_m);
  lines.add("dem.reorder_for_locality", static_cast<long long>(d.reorder_for_locality));
  // The sizes and their draw.
  const dem::BedGenerationParams& g = bed.bed_generation;
  lines.add("generation.real_diameters_m", g.real_diameters_m);
  lines.add("generation.number_ratio", g.number_ratio);
  lines.add("generation.size_amplification", g.size_amplification);
  lines.add("generation.seed", static_cast<long long>(g.seed));
  if (bed.generation == BedParameters::Generation::lattice) {
    // The lattice settles with the run's damping.
    lines.add_text("generation", "lattice");
    lines.add("dem.local_damping", d.damping.local_damping);
    lines.add("dem.normal_damping_ratio", d.damping.normal_damping_ratio);
    lines.add("dem.shear_damping_ratio", d.damping.shear_damping_ratio);
    lines.add("lattice.gravity_factor", bed.lattice.gravity_factor);
    lines.add("lattice.settle_ratio", bed.lattice.settle_ratio);
    lines.add("lattice.max_steps", static_cast<long long>(bed.lattice.max_steps));
  } else {
    // The under-compaction sets its own damping (local only) and restores the run's after.
    lines.add_text("generation", "under_compaction");
    lines.add("generation.n_layers", integer(g.n_layers));
    lines.add("generation.target_porosity", g.target_porosity);
    add_under_compaction_schedule(lines, g);
    lines.add("generation.n_porosity_bands", integer(g.n_porosity_bands));
  }
  return lines.take();
}

std::string bed_cache_key(const CoupledSpec& spec) {
  return fmt::format("{:016x}", fnv1a(bed_inputs(spec)));
}

}  // namespace hgmf::coupling
