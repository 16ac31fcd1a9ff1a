#include "io/coupled_from_case.hpp"

#include "io/parameter_keys.hpp"
#include "io/sector_bed_from_case.hpp"

namespace hgmf::io {

coupling::CoupledSpec make_coupled_spec(const LoadedCase& loaded, const BedPieces& pieces,
                                        const material::SheetMaterial& material,
                                        const fe::ConicalToolingParameters& tooling) {
  const CaseSpec& spec = loaded.spec;
  coupling::CoupledSpec coupled;
  coupled.tooling = tooling;

  coupled.sheet.material = material;
  coupled.sheet.n_elements = static_cast<int>(spec.sheet.n_elements);
  fe::SheetSolverSettings& solver = coupled.sheet.solver;
  solver.initial_thickness_m = spec.sheet.thickness_m;
  solver.temperature_C = spec.process.temperature_C;
  solver.n_thickness_points = static_cast<int>(spec.sheet.n_thickness_points);
  solver.through_thickness_stress = spec.sheet.through_thickness_stress == "face_pressures";
  // Physical per simulated time (docs/coupling.md): the flow law sees the press's rates.
  solver.time_scale =
      spec.process.simulated_punch_speed_m_per_s / spec.process.press_punch_speed_m_per_s;
  with_case_keys<fe::SheetSolverField>(loaded, [&] { fe::validate(solver); });

  coupling::BedParameters& bed = coupled.bed;
  const BedSpec& b = spec.bed;
  bed.height_m = b.height_m;
  bed.particle = pieces.particle;
  bed.chamber_wall = pieces.chamber_wall;
  bed.sheet_friction = b.sheet_friction;
  bed.dem = pieces.dem;
  bed.bed_generation = make_bed_generation_params(loaded, BedScenario::coupled, b.n_layers);
  bed.generation = b.generation == "lattice"
                       ? coupling::BedParameters::Generation::lattice
                       : coupling::BedParameters::Generation::under_compaction;
  bed.section = b.slice == "full" ? coupling::SliceSection::full : coupling::SliceSection::half;
  bed.max_particles = static_cast<std::size_t>(b.max_particles);
  if (b.geometry == "sector") {
    coupled.bed_geometry = coupling::BedGeometry::sector;
    coupled.sector = make_run_sector_parameters(loaded);
  }

  coupling::ProcessParameters& process = coupled.process;
  process.temperature_C = spec.process.temperature_C;
  process.press_punch_speed_m_per_s = spec.process.press_punch_speed_m_per_s;
  process.simulated_punch_speed_m_per_s = spec.process.simulated_punch_speed_m_per_s;
  process.limits.target_forming_height_m = spec.process.target_forming_height_m;
  process.limits.max_stroke_m = spec.process.max_stroke_m;
  process.limits.max_punch_force_N = spec.process.max_punch_force_N;
  process.limits.stop_at_fracture = spec.process.stop_at_fracture;
  process.limits.stop_at_draw_out = spec.process.stop_at_draw_out;
  process.limits.holder_inner_radius_m = tooling.holder_inner_radius_m;

  coupling::CouplingParameters& c = coupled.coupling;
  c.scheme = spec.coupling.scheme == "staggered" ? coupling::CouplingScheme::staggered
                                                 : coupling::CouplingScheme::concurrent;
  c.stroke_increment_m = spec.coupling.stroke_increment_m;
  c.settle_ratio = spec.coupling.settle_ratio;
  c.max_settle_steps = static_cast<long>(spec.coupling.max_settle_steps);
  c.fe_equilibrium_tolerance = spec.coupling.fe_equilibrium_tolerance;
  c.max_fe_steps = static_cast<long>(spec.coupling.max_fe_steps);
  c.record_interval_m = spec.coupling.record_interval_m;
  c.stage_interval_m = spec.coupling.stage_interval_m;
  c.checkpoint_interval_s = spec.coupling.checkpoint_interval_s;
  c.sheet_damping_fraction = spec.coupling.sheet_damping_fraction;
  c.flange_wrinkling = spec.tools.flange_wrinkling == "off"
                           ? coupling::FlangeWrinklingModel::off
                           : (spec.tools.flange_wrinkling == "indicator"
                                  ? coupling::FlangeWrinklingModel::indicator
                                  : coupling::FlangeWrinklingModel::restraint);
  coupled.n_threads = 0;
  // A sector the run's chamber cannot hold is hgmf run's refusal alone (resolve_case keeps
  // it): the other commands still need the rest of the case checked.
  const bool sector_refused = run_sector_refusal(loaded).has_value();
  with_case_keys<coupling::CoupledField>(loaded, [&] {
    if (sector_refused) {
      coupling::validate_except_sector_bed(coupled);
    } else {
      coupling::validate(coupled);
    }
  });
  return coupled;
}

}  // namespace hgmf::io
