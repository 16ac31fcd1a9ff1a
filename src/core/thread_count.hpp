#pragma once
// The number of threads a stage runs on: the count the user asked for, or with 0 (the
// settings' "all cores") every thread OpenMP offers.  One rule for the DEM engines and the
// sheet's element loop, so that a run's stages agree on it.
#include <omp.h>

namespace hgmf {

[[nodiscard]] inline int resolved_thread_count(const int requested) noexcept {
  return requested > 0 ? requested : omp_get_max_threads();
}

}  // namespace hgmf
