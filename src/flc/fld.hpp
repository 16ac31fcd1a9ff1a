#pragma once
// The forming limit diagram of `hgmf fld`: M-K curves and Hill's left-side line at a set of
// temperatures, and fld.csv (format in docs/flc.md).
#include <string>
#include <vector>

#include "flc/forming_limit_curve.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "material/sheet_material.hpp"

namespace hgmf::flc {

/// One curve of the diagram.
struct FldCurve {
  double temperature_C;
  std::string method;  ///< "mk" (Marciniak-Kuczynski), "hill" (Hill 1952), "table" (user)
  std::vector<FlcPoint> points;
};

/// For each temperature the M-K curve (method "mk") and, if `with_hill_line`, Hill's
/// localized-necking line at the non-positive path ratios (method "hill"), in the order
/// mk(T1), hill(T1), mk(T2), ...  All (temperature, path ratio) pairs run in parallel
/// (OpenMP, dynamic schedule); results do not depend on the thread count.  Expects
/// validated options (flc::validate) and a material validated at these temperatures
/// (material::validate).
[[nodiscard]] std::vector<FldCurve> compute_fld(const material::SheetMaterial& material,
                                                const std::vector<double>& temperatures_C,
                                                const MkOptions& options,
                                                bool with_hill_line = true);

/// The curves of a user table as FLD curves (method "table"; path ratio minor/major,
/// groove angle NaN).
[[nodiscard]] std::vector<FldCurve> fld_curves_from_table(const FormingLimitCurveSet& table);

/// The FLCs of one method (default "mk") as a FormingLimitCurveSet for the coupled run.
[[nodiscard]] FormingLimitCurveSet forming_limit_curves(const std::vector<FldCurve>& curves,
                                                        const std::string& method = "mk");

}  // namespace hgmf::flc
