#pragma once
// A case resolved into the modules' parameter structs: every struct that a command builds
// from the case, each built by io's *_from_case builders and checked by its module's one
// validate(), once, when the case is loaded (io::load_case).  `hgmf check` therefore runs
// every check that any command runs, and the commands take their structs from here.  A
// sector bed that one command's cylinder cannot hold is that command's refusal, kept here
// (io/refusable.hpp) and thrown by that command alone; hgmf check reports each.
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"

#include "coupling/process_model.hpp"
#include "dem/scenarios/calibration.hpp"
#include "dem/scenarios/confined_compression.hpp"
#include "dem/scenarios/pressure_transfer.hpp"
#include "dem/scenarios/sector_compression.hpp"
#include "dem/scenarios/sector_pressure_transfer.hpp"
#include "fe/conical_tooling.hpp"
#include "fe/scenarios/bulge.hpp"
#include "flc/forming_limit_curve.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "io/refusable.hpp"
#include "io/sector_bed_estimate.hpp"
#include "material/sheet_material.hpp"

namespace hgmf::io {

struct ResolvedCase {
  material::SheetMaterial sheet_material{};  ///< checked at process.temperature
  fe::ConicalToolingParameters tooling{};
  flc::MkOptions mk_options{};
  /// flc.method = "table": the user's FLCs, read (and checked) once.
  std::optional<flc::FormingLimitCurveSet> flc_table;
  coupling::CoupledSpec coupled{};  ///< `hgmf run` (n_threads 0: the command sets it)
  coupling::BedEstimate bed_estimate{};
  fe::BulgeParameters bulge{};
  dem::ConfinedCompressionParams compression{};
  dem::CalibrationParams calibration{};
  dem::PressureTransferParams pressure_test{};
  /// bed.geometry = "sector": why hgmf run and hgmf sweep refuse the sector in the run's
  /// chamber, or none (app::require_runnable_sector_bed throws it).
  std::optional<InputError> run_sector_refusal;
  /// bed.geometry = "sector": hgmf compress's (and calibrate's) sector bed, or its refusal
  /// where compression.cylinder_diameter cannot hold the sector.
  std::optional<Refusable<dem::SectorCompressionParams>> sector_compression;
  /// bed.geometry = "sector": hgmf pressure-test's sector bed, or its refusal where
  /// pressure_test.cylinder_diameter cannot hold the sector.
  std::optional<Refusable<dem::SectorPressureTransferParams>> sector_pressure_test;
  /// The estimates of the sector beds in the run's chamber and the two cylinders (hgmf
  /// check), refused or not.
  SectorBedEstimate sector_chamber_estimate{};
  SectorBedEstimate sector_compression_estimate{};
  SectorBedEstimate sector_pressure_test_estimate{};
};

/// A command's refusal of a case that resolved: the commands, as hgmf check names them
/// ("compress / calibrate"), and the InputError they throw.
struct CommandRefusal {
  std::string commands;
  InputError error;
};

/// The refusals the resolved case keeps (a sector too narrow for a command's chamber or
/// cylinder, mirror planes the run's bed does not have), in the order run / sweep, compress /
/// calibrate, pressure-test; empty where every command takes the case.
[[nodiscard]] std::vector<CommandRefusal> command_refusals(const ResolvedCase& resolved);

}  // namespace hgmf::io
