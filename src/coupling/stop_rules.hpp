#pragma once
// When a coupled run stops: the target forming height, the first crossing of the FLC
// (predicted fracture), the blank drawn out of the holder, the maximum stroke, the maximum
// punch force.  A pure function of the run's current figures, checked after every recorded
// increment.
#include <limits>
#include <optional>
#include <string_view>

namespace hgmf::coupling {

/// No defaults (process.*, io/coupled_from_case.hpp).
struct StopLimits {
  double target_forming_height_m{};
  double max_stroke_m{};
  double max_punch_force_N{};
  bool stop_at_fracture{};
  /// Stop when the blank's rim has been drawn in past the holder's inner edge: the flange
  /// has left the holder, nothing holds the blank any more, and the bed is no longer sealed
  /// (the beads reach the die face under the rim).  A failure of the process, not a target.
  bool stop_at_draw_out{};
  /// The holder's inner edge: the chamber wall's radius (tools.chamber_diameter / 2) [m].
  double holder_inner_radius_m{};
};

enum class StopReason { forming_height, fracture, drawn_out, max_stroke, max_punch_force };

/// "target forming height reached", ...
[[nodiscard]] std::string_view stop_reason_text(StopReason reason) noexcept;
/// "forming_height", "fracture", "drawn_out", "max_stroke", "max_punch_force" (summary.json).
[[nodiscard]] std::string_view stop_reason_key(StopReason reason) noexcept;

struct RunFigures {
  double forming_height_m = 0.0;
  double stroke_m = 0.0;
  double punch_force_N = 0.0;
  double max_flc_ratio = 0.0;
  /// The current radius of the blank's rim (its outermost node) [m].
  double rim_radius_m = std::numeric_limits<double>::infinity();
};

/// The first rule that fires, in the order fracture, draw-out, forming height, punch force,
/// stroke (a failure before a target: a part that tears, or loses its flange, at the target
/// height has failed); nullopt: go on.
[[nodiscard]] std::optional<StopReason> check_stop(const StopLimits& limits,
                                                   const RunFigures& figures) noexcept;

}  // namespace hgmf::coupling
