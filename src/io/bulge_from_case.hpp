#pragma once
// `hgmf bulge` (FE only) as the case describes it: bulge.*, with the sheet and the tooling.
#include "fe/scenarios/bulge.hpp"
#include "io/case_reader.hpp"

namespace hgmf::io {

/// The bulge scenario on the (validated) sheet material and tooling; checked by
/// fe::validate.  Throws hgmf::InputError naming the key.
[[nodiscard]] fe::BulgeParameters make_bulge_params(const LoadedCase& loaded,
                                                    const material::SheetMaterial& material,
                                                    const fe::ConicalToolingParameters& tooling);

}  // namespace hgmf::io
