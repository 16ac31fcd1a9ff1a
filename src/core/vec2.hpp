#pragma once
// A 2D vector value type.  Used for positions (m), velocities (m/s) and forces (N or N/m)
// in the r-z plane of the sheet and in the DEM slice.
#include <cmath>

namespace hgmf {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2& operator+=(const Vec2 other) noexcept {
    x += other.x;
    y += other.y;
    return *this;
  }
  constexpr Vec2& operator-=(const Vec2 other) noexcept {
    x -= other.x;
    y -= other.y;
    return *this;
  }
  constexpr Vec2& operator*=(const double s) noexcept {
    x *= s;
    y *= s;
    return *this;
  }
  friend constexpr Vec2 operator+(Vec2 a, const Vec2 b) noexcept { return a += b; }
  friend constexpr Vec2 operator-(Vec2 a, const Vec2 b) noexcept { return a -= b; }
  friend constexpr Vec2 operator-(const Vec2 a) noexcept { return {-a.x, -a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, const double s) noexcept { return a *= s; }
  friend constexpr Vec2 operator*(const double s, Vec2 a) noexcept { return a *= s; }
  friend constexpr Vec2 operator/(const Vec2 a, const double s) noexcept {
    return {a.x / s, a.y / s};
  }
  friend constexpr bool operator==(const Vec2&, const Vec2&) noexcept = default;
};

[[nodiscard]] constexpr double dot(const Vec2 a, const Vec2 b) noexcept {
  return a.x * b.x + a.y * b.y;
}
/// z-component of the 3D cross product of (a, 0) and (b, 0).
[[nodiscard]] constexpr double cross(const Vec2 a, const Vec2 b) noexcept {
  return a.x * b.y - a.y * b.x;
}
/// a rotated by +90 degrees.
[[nodiscard]] constexpr Vec2 perp(const Vec2 a) noexcept { return {-a.y, a.x}; }
[[nodiscard]] constexpr double norm2(const Vec2 a) noexcept { return dot(a, a); }
[[nodiscard]] inline double norm(const Vec2 a) noexcept { return std::sqrt(norm2(a)); }

}  // namespace hgmf
