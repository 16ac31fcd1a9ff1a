#include "io/resolved_case.hpp"

#include "io/bed_from_case.hpp"
#include "io/bulge_from_case.hpp"
#include "io/case_reader.hpp"
#include "io/coupled_from_case.hpp"
#include "io/flc_from_case.hpp"
#include "io/sector_bed_from_case.hpp"
#include "io/sheet_from_case.hpp"
#include "io/tooling_from_case.hpp"

namespace hgmf::io {

ResolvedCase resolve_case(const LoadedCase& loaded) {
  ResolvedCase resolved;
  resolved.sheet_material = make_sheet_material(loaded);
  resolved.tooling = make_tooling(loaded);
  resolved.mk_options = make_mk_options(loaded);
  if (loaded.spec.flc.method == "table")
    resolved.flc_table = flc::read_flc_table_csv(loaded.spec.flc.table_file);
  const BedPieces pieces = make_bed_pieces(loaded);
  resolved.coupled = make_coupled_spec(loaded, pieces, resolved.sheet_material, resolved.tooling);
  // Each command refuses only the sector it makes: the refusals are kept, not thrown.
  resolved.run_sector_refusal = run_sector_refusal(loaded);
  // A sector the chamber cannot hold has no count (the estimate stays 0).
  if (!resolved.run_sector_refusal)
    resolved.bed_estimate = coupling::estimate_bed(resolved.coupled);
  resolved.bulge = make_bulge_params(loaded, resolved.sheet_material, resolved.tooling);
  resolved.compression = make_compression_params(loaded, pieces);
  resolved.calibration = make_calibration_params(loaded, resolved.compression);
  resolved.pressure_test = make_pressure_test_params(loaded, pieces);
  if (loaded.spec.bed.geometry == "sector") {
    resolved.sector_compression = make_sector_compression_params(loaded, resolved.compression);
    // The run's own count (coupling::estimate_bed), so that hgmf check says what hgmf run
    // makes and refuses.
    resolved.sector_chamber_estimate.n_spheres =
        static_cast<double>(resolved.bed_estimate.n_particles);
    resolved.sector_chamber_estimate.memory_bytes = resolved.bed_estimate.memory_bytes;
    const dem::SectorBedParams& bed = resolved.sector_compression->params.bed;
    resolved.sector_compression_estimate.n_spheres = static_cast<double>(bed.bed.n_particles);
    resolved.sector_compression_estimate.memory_bytes =
        static_cast<double>(bed.bed.n_particles) * dem::estimated_bytes_per_sphere();
    resolved.sector_pressure_test =
        make_sector_pressure_test_params(loaded, resolved.pressure_test);
    const std::size_t n_pressure = resolved.sector_pressure_test->params.bed.bed.n_particles;
    resolved.sector_pressure_test_estimate.n_spheres = static_cast<double>(n_pressure);
    resolved.sector_pressure_test_estimate.memory_bytes =
        static_cast<double>(n_pressure) * dem::estimated_bytes_per_sphere();
  }
  return resolved;
}

std::vector<CommandRefusal> command_refusals(const ResolvedCase& resolved) {
  std::vector<CommandRefusal> refusals;
  if (resolved.run_sector_refusal)
    refusals.push_back({"run / sweep", *resolved.run_sector_refusal});
  if (resolved.sector_compression && resolved.sector_compression->refusal)
    refusals.push_back({"compress / calibrate", *resolved.sector_compression->refusal});
  if (resolved.sector_pressure_test && resolved.sector_pressure_test->refusal)
    refusals.push_back({"pressure-test", *resolved.sector_pressure_test->refusal});
  return refusals;
}

}  // namespace hgmf::io
