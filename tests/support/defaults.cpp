// The test-support library: the modules' structs at the default case, built by io's
// builders (io/resolved_case.hpp) from io::default_case(), the one place defaults live.
#include <optional>

#include "io/case_reader.hpp"
#include "support/coupling_defaults.hpp"
#include "support/dem_defaults.hpp"
#include "support/fe_defaults.hpp"
#include "support/flc_defaults.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::testing {
namespace {

/// The default case, loaded and resolved once.
const io::LoadedCase& default_loaded() {
  static const io::LoadedCase loaded = io::load_case(std::nullopt, {});
  return loaded;
}

const io::ResolvedCase& resolved() { return default_loaded().resolved; }

}  // namespace

material::SheetMaterial sheet_material() { return resolved().sheet_material; }

material::PowerFlowLaw power_flow_law() {
  return resolved().sheet_material.flow.power_law_parameters();
}

dem::Material bead_material() { return resolved().coupled.bed.particle; }

dem::WallMaterial chamber_wall_material() { return resolved().coupled.bed.chamber_wall; }

dem::DemSettings dem_settings() { return resolved().coupled.bed.dem; }

dem::BedGenerationParams bed_generation_params() { return resolved().coupled.bed.bed_generation; }

dem::ConfinedCompressionParams compression_params() { return resolved().compression; }

dem::CalibrationParams calibration_params() { return resolved().calibration; }

dem::PressureTransferParams pressure_test_params() { return resolved().pressure_test; }

fe::ConicalToolingParameters tooling() { return resolved().tooling; }

fe::SheetSolverSettings sheet_solver_settings() {
  fe::SheetSolverSettings settings = resolved().coupled.sheet.solver;
  settings.time_scale = fe::SheetSolverSettings{}.time_scale;
  return settings;
}

fe::BulgeParameters bulge_params() { return resolved().bulge; }

flc::MkOptions mk_options() { return resolved().mk_options; }

coupling::CoupledSpec coupled_spec(const std::vector<std::string>& overrides) {
  if (overrides.empty()) return resolved().coupled;
  return io::load_case(std::nullopt, overrides).resolved.coupled;
}

}  // namespace hgmf::testing
