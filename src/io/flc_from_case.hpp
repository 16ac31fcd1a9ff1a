#pragma once
// The forming-limit options and curves as the case describes them: Marciniak-Kuczynski
// settings (flc.*), or the user's measured FLC table.
#include <vector>

#include "flc/forming_limit_curve.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "io/case_reader.hpp"

namespace hgmf::io {

/// The M-K options of the case, path ratios evenly spaced from flc.path_ratio_min to max;
/// checked by flc::validate (throws hgmf::InputError naming the key).
[[nodiscard]] flc::MkOptions make_mk_options(const LoadedCase& loaded);

/// The case's FLCs at the given temperatures: M-K computed with the case's (validated)
/// options, or the table of flc.table as resolve_case read it.  `material` validated at
/// these temperatures.
[[nodiscard]] flc::FormingLimitCurveSet make_forming_limit_curves(
    const LoadedCase& loaded, const material::SheetMaterial& material,
    const std::vector<double>& temperatures_C);

}  // namespace hgmf::io
