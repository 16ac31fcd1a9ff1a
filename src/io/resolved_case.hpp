#pragma once
// A case resolved into the modules' parameter structs: every struct that a command builds
// from the case, each built by io's *_from_case builders and checked by its module's one
// validate(), once, when the case is loaded (io::load_case).  `hgmf check` therefore runs
// every check that any command runs, and the commands take their structs from here.
#include <optional>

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
  /// bed.geometry = "sector": hgmf compress's sector bed, and the estimates of the sector
  /// beds in the run's chamber and the compression cylinder (hgmf check).
  std::optional<dem::SectorCompressionParams> sector_compression;
  /// bed.geometry = "sector": hgmf pressure-test's sector bed.
  std::optional<dem::SectorPressureTransferParams> sector_pressure_test;
  SectorBedEstimate sector_chamber_estimate{};
  SectorBedEstimate sector_compression_estimate{};
  SectorBedEstimate sector_pressure_test_estimate{};
};

}  // namespace hgmf::io
