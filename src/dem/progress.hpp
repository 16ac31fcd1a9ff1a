#pragma once
// Progress reporting for long drivers: fraction done in [0, 1] and what is being done.
// An empty function means "no progress display".
#include <functional>
#include <string_view>

namespace hgmf::dem {

using ProgressCallback = std::function<void(double fraction_done, std::string_view what)>;

inline void report_progress(const ProgressCallback& progress, const double fraction_done,
                            const std::string_view what) {
  if (progress) progress(fraction_done, what);
}

}  // namespace hgmf::dem
