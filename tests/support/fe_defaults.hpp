#pragma once
// The FE module's structs at the default case (io/case_schema.cpp), for the tests; built
// from io::default_case() in tests/support/defaults.cpp, so that this header includes no io.
#include "fe/conical_tooling.hpp"
#include "fe/scenarios/bulge.hpp"
#include "fe/sheet_solver.hpp"

namespace hgmf::testing {

/// The conical part's tooling (tools.*, sheet.thickness, sheet.blank_diameter).
[[nodiscard]] fe::ConicalToolingParameters tooling();
/// The sheet solver at the default case's thickness, temperature and thickness points; the
/// numerical knobs at their own defaults (time scale 1).
[[nodiscard]] fe::SheetSolverSettings sheet_solver_settings();
/// `hgmf bulge` of the default case.
[[nodiscard]] fe::BulgeParameters bulge_params();

}  // namespace hgmf::testing
