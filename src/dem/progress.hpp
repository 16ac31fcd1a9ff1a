#pragma once
// Progress reporting and interrupts for long drivers: fraction done in [0, 1] and what is
// being done; a callback polled now and then that asks the driver to stop.  An empty
// function means "no progress display" / "never interrupted".  The DEM knows nothing of
// signals: the caller decides what an interrupt is (the app: SIGINT or SIGTERM).
#include <functional>
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace hgmf::dem {

using ProgressCallback = std::function<void(double fraction_done, std::string_view what)>;

/// Polled by long drivers between chunks of steps; true asks them to stop.
using InterruptCheck = std::function<bool()>;

inline void report_progress(const ProgressCallback& progress, const double fraction_done,
                            const std::string_view what) {
  if (progress) progress(fraction_done, what);
}

/// Throws hgmf::Interrupted naming `where` when the caller asks to stop.
inline void stop_if_interrupted(const InterruptCheck& interrupted, const std::string_view where) {
  if (interrupted && interrupted()) throw Interrupted(std::string(where));
}

}  // namespace hgmf::dem
