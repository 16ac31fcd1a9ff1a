#pragma once
// The flange of the current sheet against the wrinkling model (fe/flange_wrinkling.hpp,
// fe/wrinkle_restraint.hpp; docs/wrinkling.md): which elements lie on the die face in the
// holder clearance, whether they wrinkle, how high the waves stand, and the restraint the
// waves add, as nodal caps for the sheet solver's drawing restraint.  Evaluated at every
// record point of the run.
#include <vector>

#include "fe/conical_tooling.hpp"
#include "fe/flange_wrinkling.hpp"
#include "fe/sheet_solver.hpp"

namespace hgmf::coupling {

/// What the run does with the flange's wrinkling.
enum class FlangeWrinklingModel {
  restraint,  ///< evaluate it and add its restraint to the draw
  indicator,  ///< evaluate and report it only
  off,        ///< neither
};

struct FlangeAnalysisInput {
  const fe::SheetSolver* sheet = nullptr;
  fe::ConicalToolingParameters tooling;
  double temperature_C = 0.0;
  /// The strain rate at which the flow curve's slope is taken [1/s] (a representative
  /// forming rate: the press's punch speed over the die opening radius).
  double strain_rate_per_s = 0.0;
};

/// The flange at one record point.
struct FlangeAnalysis {
  fe::FlangeWrinkling wrinkling;  ///< over the flange's elements (ordered outwards)
  int first_flange_element = 0;   ///< sheet element index of the flange's first element
  /// Per sheet element: peak-to-peak wrinkle height [m] (0 off the flange).
  std::vector<double> height_m;
  /// Per sheet node: the restraint's cap [N, ring].
  std::vector<double> restraint_cap_N;
  double restraint_bending_N = 0.0;   ///< sum over the flange, ring force [N]
  double restraint_friction_N = 0.0;  ///< sum over the flange, ring force [N]
};

/// The flange: the elements whose both nodes lie outside the die's flat-face edge and on the
/// die face (no lower than one initial thickness below it).
[[nodiscard]] FlangeAnalysis analyse_flange(const FlangeAnalysisInput& input);

}  // namespace hgmf::coupling
