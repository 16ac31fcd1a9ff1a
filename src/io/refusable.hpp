#pragma once
// A command's parameters together with the refusal that command gives the case, if any.
// resolve_case builds every command's parameters; a bed that only one command makes (a
// sector too narrow for the compression cylinder, say) must not stop the others, so the
// refusal is kept here and thrown by the command that needs the parameters.  hgmf check
// reports every refusal.
#include <optional>
#include <utility>

#include "core/errors.hpp"

namespace hgmf::io {

template <class Params>
struct Refusable {
  Params params{};  ///< built even when refused: hgmf check's estimates read them
  std::optional<InputError> refusal;

  /// The parameters for the command that runs them; throws the stored refusal (the
  /// InputError naming the file, the line and the keys) where the command refuses the case.
  [[nodiscard]] const Params& runnable() const {
    if (refusal) throw *refusal;
    return params;
  }
};

}  // namespace hgmf::io
