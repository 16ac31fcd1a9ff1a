#pragma once
// The case (spec sections 2-5) as the coupled run's plain spec struct.
#include "coupling/process_model.hpp"
#include "io/case_spec.hpp"

namespace hgmf::io {

/// Maps every key the coupled run uses; the material via make_sheet_material.  Throws
/// hgmf::InputError for settings the coupled run does not take (coupling::validate).
[[nodiscard]] coupling::CoupledSpec make_coupled_spec(const CaseSpec& spec, int n_threads);

}  // namespace hgmf::io
