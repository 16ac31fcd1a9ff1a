#include "coupling/part_limit.hpp"

#include <cmath>

namespace hgmf::coupling {

std::string strain_path_name(const double strain_ratio) {
  if (strain_ratio >= 0.75) return "equibiaxial stretching";
  if (strain_ratio >= 0.25) return "biaxial stretching";
  if (strain_ratio > -0.25) return "near plane strain";
  if (strain_ratio > -0.75) return "drawing";
  return "uniaxial tension or deeper drawing";
}

PartLimit part_limit(const RunRecord& record, const CoupledSpec& spec) {
  PartLimit limit;
  if (record.fracture.predicted) {
    limit.forming_height_m = record.fracture.forming_height_m;
    limit.limited_by = "fracture";
    limit.lower_bound = false;
    limit.zone = record.fracture.zone;
    limit.initial_radius_m = record.fracture.initial_radius_m;
    // A major strain of zero cannot reach an FLC (its limits are positive): guarded anyway.
    limit.strain_ratio = record.fracture.major_strain > 0.0
                             ? record.fracture.minor_strain / record.fracture.major_strain
                             : 0.0;
    limit.strain_path = strain_path_name(limit.strain_ratio);
    return limit;
  }
  limit.forming_height_m = record.history.empty() ? 0.0 : record.history.back().forming_height_m;
  limit.limited_by = record.stop_reason;
  // The blank drawn out of the holder is the part's limit, not a bound: deeper, it would
  // have no flange and the bed no seal.  The flange is what failed, at the rim.
  if (limit.limited_by == "drawn_out") {
    limit.lower_bound = false;
    limit.zone = "flange";
    limit.initial_radius_m = 0.5 * spec.tooling.blank_diameter_m;
    limit.strain_path = "drawn out of the holder";
    return limit;
  }
  // A target at the cone's depth is the die's own end: the part is fully formed.
  if (limit.limited_by == "forming_height" &&
      spec.process.limits.target_forming_height_m >= spec.tooling.cone_depth_m)
    limit.limited_by = "cone_depth";
  return limit;
}

}  // namespace hgmf::coupling
