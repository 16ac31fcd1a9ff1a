#include "io/coupled_from_case.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "io/bed_from_case.hpp"
#include "io/sheet_from_case.hpp"
#include "io/tooling_from_case.hpp"

namespace hgmf::io {

coupling::CoupledSpec make_coupled_spec(const CaseSpec& spec, const int n_threads) {
  coupling::CoupledSpec coupled;
  coupled.tooling = make_tooling(spec);
  coupled.tooling.outer_extent_m =
      std::max(coupled.tooling.outer_extent_m, spec.sheet.blank_diameter_m);

  coupled.sheet.material = make_sheet_material(spec);
  coupled.sheet.n_elements = static_cast<int>(spec.sheet.n_elements);
  coupled.sheet.n_thickness_points = static_cast<int>(spec.sheet.n_thickness_points);

  coupling::BedParameters& bed = coupled.bed;
  const BedSpec& b = spec.bed;
  bed.section = b.slice == "full" ? coupling::SliceSection::full : coupling::SliceSection::half;
  bed.height_m = b.height_m;
  bed.diameters_m.clear();
  for (const double d : b.real_diameters_m) bed.diameters_m.push_back(d * b.size_amplification);
  bed.number_ratio = b.number_ratio;
  bed.particle = make_bed_material(spec);
  bed.contact_model = make_contact_model(spec);
  bed.damping = make_damping(spec);
  bed.wall_normal_stiffness_N_per_m2 = b.wall_normal_stiffness_N_per_m2;
  bed.wall_shear_stiffness_N_per_m2 = b.wall_shear_stiffness_N_per_m2;
  bed.chamber_wall_friction = b.chamber_wall_friction;
  bed.sheet_friction = b.sheet_friction;
  bed.gravity_m_per_s2 = b.gravity_m_per_s2;
  bed.seed = static_cast<std::uint64_t>(b.seed);
  bed.time_step_safety = b.time_step_safety;
  bed.generation = b.generation == "lattice"
                       ? coupling::BedParameters::Generation::lattice
                       : coupling::BedParameters::Generation::under_compaction;
  bed.n_layers = static_cast<std::size_t>(b.n_layers);
  bed.bottom_under_compaction = b.under_compaction;
  bed.target_porosity = b.target_porosity;

  coupling::ProcessParameters& process = coupled.process;
  process.temperature_C = spec.process.temperature_C;
  process.press_punch_speed_m_per_s = spec.process.press_punch_speed_m_per_s;
  process.simulated_punch_speed_m_per_s = spec.process.simulated_punch_speed_m_per_s;
  process.limits.target_forming_height_m = spec.process.target_forming_height_m;
  process.limits.max_stroke_m = spec.process.max_stroke_m;
  process.limits.max_punch_force_N = spec.process.max_punch_force_N;
  process.limits.stop_at_fracture = spec.process.stop_at_fracture;

  coupling::CouplingParameters& c = coupled.coupling;
  c.scheme = spec.coupling.scheme == "staggered" ? coupling::CouplingScheme::staggered
                                                 : coupling::CouplingScheme::concurrent;
  c.stroke_increment_m = spec.coupling.stroke_increment_m;
  c.settle_ratio = spec.coupling.settle_ratio;
  c.fe_equilibrium_tolerance = spec.coupling.fe_equilibrium_tolerance;
  c.record_interval_m = spec.coupling.record_interval_m;
  c.stage_interval_m = spec.coupling.stage_interval_m;
  c.checkpoint_interval_s = spec.coupling.checkpoint_interval_s;
  c.sheet_damping_fraction = spec.coupling.sheet_damping_fraction;
  c.flange_wrinkling = spec.tools.flange_wrinkling == "off"
                           ? coupling::FlangeWrinklingModel::off
                           : (spec.tools.flange_wrinkling == "indicator"
                                  ? coupling::FlangeWrinklingModel::indicator
                                  : coupling::FlangeWrinklingModel::restraint);
  coupled.n_threads = n_threads;
  coupling::validate(coupled);
  return coupled;
}

}  // namespace hgmf::io
