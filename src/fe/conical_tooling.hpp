#pragma once
// The rigid tooling of the default conical part (spec section 4): the die (flat face at
// z = 0, entrance fillet R_D tangent to the face and to the 15 degree cone wall, the cone
// down to its depth) and the blank holder (flat face at z = gap for r >= its inner radius,
// with a round on its inner edge).  Axis r, z up; the sheet's lower face lies on the die
// face at the start.
#include "fe/rigid_profile.hpp"

namespace hgmf::fe {

/// Parameters of the tooling, SI, defaults of spec section 4 (source values unless noted).
struct ConicalToolingParameters {
  double die_opening_diameter_m = 0.080;  ///< d0, where the fillet meets the cone (source)
  double die_fillet_radius_m = 0.005;     ///< R_D (source)
  double cone_half_angle_deg = 15.0;      ///< generatrix to axis (source)
  double cone_depth_m = 0.070;            ///< below the die face (assumed)
  double holder_gap_m = 1.15e-3;          ///< die face to holder face, 1.15 t0 (source)
  double holder_inner_radius_m = 0.045;   ///< chamber radius, d0/2 + R_D (assumed)
  double holder_round_radius_m = 1.5e-3;  ///< round on the holder's inner edge (assumed)
  double blank_diameter_m = 0.125;        ///< D0 (source)
  double sheet_thickness_m = 1.0e-3;      ///< t0 (source)
  double friction_coefficient = 0.08;     ///< sheet-tool Coulomb friction (source)
  double outer_extent_m = 0.10;           ///< how far the die and holder faces reach out
};

/// Derived points of the die (spec section 4: 44.83 mm, -3.71 mm for the defaults).
struct DieGeometry {
  double flat_face_start_radius_m = 0.0;  ///< d0/2 + R_D cos(alpha): where the face begins
  Vec2 fillet_centre_m;                   ///< (d0/2 + R_D cos(alpha), -R_D)
  Vec2 fillet_cone_tangent_point_m;       ///< (d0/2, -R_D (1 - sin(alpha)))
  Vec2 cone_bottom_m;                     ///< where the cone wall reaches the cone depth
};

/// Throws hgmf::InputError when the tooling is not a valid set-up: non-positive sizes, a
/// cone angle outside (0, 90) degrees, a blank that does not reach the die's flat face, a
/// holder gap thinner than the sheet, a cone shallower than the fillet.
void validate(const ConicalToolingParameters& parameters);

[[nodiscard]] DieGeometry die_geometry(const ConicalToolingParameters& parameters) noexcept;

/// The die as a profile walked from the outer face inwards and down the cone (material on
/// the left: below the face, outside the cone).
[[nodiscard]] RigidProfile die_profile(const ConicalToolingParameters& parameters);

/// The blank holder walked down its inner edge, round the corner and out along its face
/// (material on the left: above the face, outside the inner edge).
[[nodiscard]] RigidProfile holder_profile(const ConicalToolingParameters& parameters);

}  // namespace hgmf::fe
