#pragma once
// Hill's (1952) localized necking on the left side of the FLD (path ratio rho <= 0): under
// proportional loading a neck forms along the direction of zero extension (its normal at
// psi = atan(sqrt(-rho)) to the major axis) when the force per unit length across it stops
// rising, d(sigma_n t) = 0.  With a fixed stress ratio sigma_n is proportional to the
// equivalent stress, so the condition is
//     (d sigma_y / d eps_p) / sigma_y = (1 + rho) / kappa,   d eps_p = kappa d eps1,
// kappa = the equivalent strain of the path (1, rho) in the sheet's yield function.  For sigma_y =
// A (eps0 + eps_p)^n it gives eps1 (1 + rho) = eps1 + eps2 = n - (1 + rho) eps0 / kappa =: n_eff,
// i.e. the line eps1 + eps2 = n when eps0 -> 0, whatever r.  The rate is held at the homogeneous
// rate.
#include <vector>

#include "flc/marciniak_kuczynski.hpp"
#include "material/sheet_material.hpp"

namespace hgmf::flc {

/// The limit strains at one path ratio rho in [-1, 0] at the given homogeneous strain rate
/// [1/s]; groove_angle_rad is the neck normal's angle to the major axis.  Works for any flow
/// curve (solves the condition above by bisection on the equivalent plastic strain up to
/// max_eq_strain; localized = false if it is not met there).  Throws hgmf::InputError for
/// rho outside [-1, 0].  At rho = -1 the sheet does not thin and no neck forms
/// (localized = false at max_eq_strain).
[[nodiscard]] FlcPoint hill_localized_necking_point(const material::SheetMaterial& material,
                                                    double temperature_C, double path_ratio,
                                                    double strain_rate_per_s, double max_eq_strain);

/// Hill's line at the non-positive ratios among `path_ratios` (others are skipped).
[[nodiscard]] std::vector<FlcPoint> hill_localized_necking(const material::SheetMaterial& material,
                                                           double temperature_C,
                                                           const std::vector<double>& path_ratios,
                                                           double strain_rate_per_s,
                                                           double max_eq_strain);

}  // namespace hgmf::flc
