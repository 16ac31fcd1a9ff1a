#pragma once
// The round chamber's geometry about its axis, the y axis (the 2D slice's vertical axis): a
// point's meridian coordinates (rho, y), rho = sqrt(x^2 + z^2), its azimuth
// phi = atan2(z, x), and the turns about the axis that the sector's periodic faces apply.
// Pure functions of value types.
#include <cmath>

#include "core/vec2.hpp"
#include "core/vec3.hpp"

namespace hgmf::dem {

/// A point's meridian half-plane: its coordinates in it and the azimuth's cosine and sine.
struct MeridianPoint {
  Vec2 meridian_m{};  ///< (rho, y)
  double cos_phi = 1.0;
  double sin_phi = 0.0;
};

/// On the axis (rho = 0) the azimuth is undefined; phi = 0 is taken, so every result stays
/// finite (a contact there is exact for a profile that crosses the axis, as a flat face
/// does: its closest point is then on the axis too, with a normal along y).
[[nodiscard]] inline MeridianPoint meridian_point(const Vec3 point_m) noexcept {
  const double rho = std::sqrt(point_m.x * point_m.x + point_m.z * point_m.z);
  if (!(rho > 0.0)) return {{0.0, point_m.y}, 1.0, 0.0};
  return {{rho, point_m.y}, point_m.x / rho, point_m.z / rho};
}

/// A meridian-plane vector (radial, axial) turned to the azimuth of `at`:
/// (v_rho cos phi, v_y, v_rho sin phi).
[[nodiscard]] constexpr Vec3 from_meridian(const MeridianPoint& at, const Vec2 v) noexcept {
  return {v.x * at.cos_phi, v.y, v.x * at.sin_phi};
}

/// A vector's components in the cylindrical frame at an azimuth.
struct CylindricalForce {
  double radial_N = 0.0;  ///< along e_rho = (cos phi, 0, sin phi)
  double axial_N = 0.0;   ///< along y
  double hoop_N = 0.0;    ///< along e_phi = (-sin phi, 0, cos phi)

  constexpr CylindricalForce& operator+=(const CylindricalForce& other) noexcept {
    radial_N += other.radial_N;
    axial_N += other.axial_N;
    hoop_N += other.hoop_N;
    return *this;
  }
};
[[nodiscard]] constexpr CylindricalForce cylindrical_components(const MeridianPoint& at,
                                                                const Vec3 f_N) noexcept {
  return {f_N.x * at.cos_phi + f_N.z * at.sin_phi, f_N.y, -f_N.x * at.sin_phi + f_N.z * at.cos_phi};
}
[[nodiscard]] constexpr CylindricalForce operator*(const double s,
                                                   const CylindricalForce& f) noexcept {
  return {s * f.radial_N, s * f.axial_N, s * f.hoop_N};
}

/// A turn about the y axis by an angle a, given by its cosine and sine: phi -> phi + a.
struct AxialTurn {
  double cos_a = 1.0;
  double sin_a = 0.0;

  [[nodiscard]] static AxialTurn by(const double angle_rad) noexcept {
    return {std::cos(angle_rad), std::sin(angle_rad)};
  }
  [[nodiscard]] constexpr AxialTurn inverse() const noexcept { return {cos_a, -sin_a}; }
  /// Turns a position, a velocity or an angular velocity (a proper rotation turns an axial
  /// vector as it turns a polar one).
  [[nodiscard]] constexpr Vec3 operator()(const Vec3 v) const noexcept {
    return {cos_a * v.x - sin_a * v.z, v.y, sin_a * v.x + cos_a * v.z};
  }
};

}  // namespace hgmf::dem
