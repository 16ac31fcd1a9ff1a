#pragma once
// The part's forming limit from a finished run (hgmf run --to-fracture, docs/forming_limit.md):
// the forming height at which it tears and where and how, or, when it did not tear, how far
// it got and what stopped it (then the limit height is only a lower bound).
#include <string>

#include "coupling/coupled_run.hpp"
#include "coupling/process_model.hpp"

namespace hgmf::coupling {

struct PartLimit {
  /// H at the predicted fracture, or the last H reached when none was predicted [m].
  double forming_height_m = 0.0;
  /// "fracture"; "drawn_out" (the blank left the holder: a limit too, with zone "flange");
  /// or what stopped a run without either: "cone_depth" (the part is as deep as the die),
  /// "forming_height" (a target above the cone's tip), "max_punch_force", "max_stroke";
  /// empty for a run that has not stopped.
  std::string limited_by;
  bool lower_bound = true;  ///< no fracture, not drawn out: the limit lies above forming_height_m
  std::string zone;         ///< where it tore (fracture_zone.hpp); empty without fracture
  double initial_radius_m = 0.0;  ///< the torn element's radius on the flat blank
  /// minor / major true strain of the torn element when it reached the FLC.
  double strain_ratio = 0.0;
  std::string strain_path;  ///< "equibiaxial stretching", "plane strain", ... (strain_path_name)
};

/// The strain path a ratio minor / major lies closest to: "equibiaxial stretching" (>= 0.75),
/// "biaxial stretching" (>= 0.25), "near plane strain" (> -0.25), "drawing" (> -0.75),
/// "uniaxial tension or deeper drawing".
[[nodiscard]] std::string strain_path_name(double strain_ratio);

[[nodiscard]] PartLimit part_limit(const RunRecord& record, const CoupledSpec& spec);

}  // namespace hgmf::coupling
