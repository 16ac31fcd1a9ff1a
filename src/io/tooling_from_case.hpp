#pragma once
// The rigid tooling of the conical part (spec section 4) as the case describes it.
#include "fe/conical_tooling.hpp"
#include "io/case_spec.hpp"

namespace hgmf::io {

/// Die, blank holder (gap = tools.holder_gap_ratio x sheet.thickness), blank and friction.
[[nodiscard]] fe::ConicalToolingParameters make_tooling(const CaseSpec& spec);

}  // namespace hgmf::io
