#pragma once
// When a coupled run stops (the four rules): the target forming height, the first
// crossing of the FLC (predicted fracture), the maximum stroke, the maximum punch force.
// A pure function of the run's current figures, checked after every recorded increment.
#include <optional>
#include <string_view>

namespace hgmf::coupling {

/// No defaults (process.*, io/coupled_from_case.hpp).
struct StopLimits {
  double target_forming_height_m{};
  double max_stroke_m{};
  double max_punch_force_N{};
  bool stop_at_fracture{};
};

enum class StopReason { forming_height, fracture, max_stroke, max_punch_force };

/// "target forming height reached", ...
[[nodiscard]] std::string_view stop_reason_text(StopReason reason) noexcept;
/// "forming_height", "fracture", "max_stroke", "max_punch_force" (summary.json).
[[nodiscard]] std::string_view stop_reason_key(StopReason reason) noexcept;

struct RunFigures {
  double forming_height_m = 0.0;
  double stroke_m = 0.0;
  double punch_force_N = 0.0;
  double max_flc_ratio = 0.0;
};

/// The first rule that fires, in the order fracture, forming height, punch force, stroke
/// (fracture first: a part that tears at the target height has torn); nullopt: go on.
[[nodiscard]] std::optional<StopReason> check_stop(const StopLimits& limits,
                                                   const RunFigures& figures) noexcept;

}  // namespace hgmf::coupling
