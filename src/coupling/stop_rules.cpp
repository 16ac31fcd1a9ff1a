#include "coupling/stop_rules.hpp"

namespace hgmf::coupling {

std::string_view stop_reason_text(const StopReason reason) noexcept {
  switch (reason) {
    case StopReason::forming_height:
      return "target forming height reached";
    case StopReason::fracture:
      return "predicted fracture (an element reached the FLC)";
    case StopReason::drawn_out:
      return "the blank is drawn out of the holder (its rim has passed the holder's inner edge: "
             "the flange is gone and the bed is no longer sealed)";
    case StopReason::max_stroke:
      return "maximum stroke reached";
    case StopReason::max_punch_force:
      return "maximum punch force reached";
  }
  return "";
}

std::string_view stop_reason_key(const StopReason reason) noexcept {
  switch (reason) {
    case StopReason::forming_height:
      return "forming_height";
    case StopReason::fracture:
      return "fracture";
    case StopReason::drawn_out:
      return "drawn_out";
    case StopReason::max_stroke:
      return "max_stroke";
    case StopReason::max_punch_force:
      return "max_punch_force";
  }
  return "";
}

std::optional<StopReason> check_stop(const StopLimits& limits, const RunFigures& figures) noexcept {
  if (limits.stop_at_fracture && figures.max_flc_ratio >= 1.0) return StopReason::fracture;
  if (limits.stop_at_draw_out && figures.rim_radius_m < limits.holder_inner_radius_m) {
    return StopReason::drawn_out;
  }
  if (figures.forming_height_m >= limits.target_forming_height_m) {
    return StopReason::forming_height;
  }
  if (figures.punch_force_N >= limits.max_punch_force_N) return StopReason::max_punch_force;
  if (figures.stroke_m >= limits.max_stroke_m) return StopReason::max_stroke;
  return std::nullopt;
}

}  // namespace hgmf::coupling
