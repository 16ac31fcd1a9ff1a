#pragma once
// The forming-limit module's options at the default case (flc.*), for the tests; built from
// io::default_case() in tests/support/defaults.cpp, so that this header includes no io.
#include "flc/marciniak_kuczynski.hpp"

namespace hgmf::testing {

/// The M-K options of the default case (21 path ratios from -1 to 1).
[[nodiscard]] flc::MkOptions mk_options();

}  // namespace hgmf::testing
