#pragma once
// Checks of the FE module's input parameters: a bad value is an hgmf::InputError naming
// the parameter.
#include <string>

#include "core/errors.hpp"

namespace hgmf::fe {

inline void require_positive(const double value, const char* key) {
  if (!(value > 0.0))
    throw InputError({}, 0, key, "must be positive, got " + std::to_string(value));
}

}  // namespace hgmf::fe
