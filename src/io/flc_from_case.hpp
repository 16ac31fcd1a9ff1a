#pragma once
// The forming-limit options and curves as the case describes them: Marciniak-Kuczynski
// settings (flc.*), or the user's measured FLC table.
#include <vector>

#include "flc/forming_limit_curve.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "io/case_spec.hpp"

namespace hgmf::io {

/// The M-K options of the case; path ratios evenly spaced from flc.path_ratio_min to max.
[[nodiscard]] flc::MkOptions make_mk_options(const CaseSpec& spec);

/// The case's FLCs at the given temperatures: M-K (computed) or the table of flc.table.
[[nodiscard]] flc::FormingLimitCurveSet make_forming_limit_curves(
    const CaseSpec& spec, const material::SheetMaterial& material,
    const std::vector<double>& temperatures_C);

}  // namespace hgmf::io
