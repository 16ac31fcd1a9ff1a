#include "coupling/fracture_zone.hpp"

#include <cmath>

namespace hgmf::coupling {

std::string_view zone_name(const PartZone zone) noexcept {
  switch (zone) {
    case PartZone::bottom:
      return "bottom";
    case PartZone::bottom_fillet:
      return "bottom-fillet";
    case PartZone::cone:
      return "cone";
    case PartZone::die_fillet:
      return "die-fillet";
    case PartZone::flange:
      return "flange";
  }
  return "bottom";
}

ZoneGeometry zone_geometry(const fe::ConicalToolingParameters& tooling) {
  const fe::DieGeometry die = fe::die_geometry(tooling);
  ZoneGeometry geometry;
  geometry.face_start_radius_m = die.flat_face_start_radius_m;
  geometry.fillet_centre_m = die.fillet_centre_m;
  geometry.fillet_radius_m = tooling.die_fillet_radius_m;
  geometry.fillet_cone_tangent_point_m = die.fillet_cone_tangent_point_m;
  geometry.cone_half_angle_rad = tooling.cone_half_angle_rad;
  geometry.contact_distance_m = tooling.sheet_thickness_m;
  geometry.flat_slope_rad = 10.0 * std::acos(-1.0) / 180.0;
  return geometry;
}

PartZone classify_zone(const ZoneGeometry& geometry, const Vec2 mid_point_m,
                       const double slope_rad) noexcept {
  if (mid_point_m.x >= geometry.face_start_radius_m &&
      mid_point_m.y >= -geometry.contact_distance_m) {
    return PartZone::flange;
  }
  // On the fillet: within the contact distance of its arc, which runs from straight above
  // the centre (where the face begins) round to the cone's tangent point.
  const Vec2 from_centre = mid_point_m - geometry.fillet_centre_m;
  const Vec2 to_tangent = geometry.fillet_cone_tangent_point_m - geometry.fillet_centre_m;
  const double angle = std::atan2(from_centre.y, from_centre.x);
  const double arc_end = std::atan2(to_tangent.y, to_tangent.x);
  if (std::abs(norm(from_centre) - geometry.fillet_radius_m) <= geometry.contact_distance_m &&
      angle >= 0.5 * std::acos(-1.0) && angle <= arc_end) {
    return PartZone::die_fillet;
  }
  // On the cone wall: the line through the tangent point along (-sin a, -cos a) (down and
  // inwards), n = (cos a, -sin a) its normal, below the tangent point.
  const Vec2 tangent_point = geometry.fillet_cone_tangent_point_m;
  const double a = geometry.cone_half_angle_rad;
  const Vec2 normal{std::cos(a), -std::sin(a)};
  const double distance = std::abs(dot(mid_point_m - tangent_point, normal));
  if (mid_point_m.y <= tangent_point.y && distance <= geometry.contact_distance_m) {
    return PartZone::cone;
  }
  return std::abs(slope_rad) <= geometry.flat_slope_rad ? PartZone::bottom
                                                        : PartZone::bottom_fillet;
}

}  // namespace hgmf::coupling
